"""The DAgger student of seed 004 section 5 on rsl-rl's Distillation.

The student acts, the teacher labels every visited state. A belief encoder (a GRU over the student's
observation stream, or an MLP for the ablation) feeds two heads: the action head, and a decoder that
reconstructs the privileged state and the noise-free heights (the `reconstruction` observation group,
which only the loss reads):

    L = L_action + 0.5 L_privileged + 0.5 L_heights          (seed 004 eq. 5.1; weights are config)

Optionally the executed action is the teacher's with probability beta (DAgger's mixing), beta decaying
by beta_decay per update.
"""

from __future__ import annotations

import torch
import torch.nn as nn
from rsl_rl.algorithms import Distillation
from rsl_rl.models import MLPModel, RNNModel
from rsl_rl.modules import MLP


class _BeliefDecoder(MLPModel):
    """Adds a decoder from the model's latent (RNN output, or normalized input for the MLP) to the
    reconstruction targets; `reconstruct()` decodes the latent of the last forward pass. A mixin placed
    before MLPModel or RNNModel (itself an MLPModel): the MRO is that of a plain mixin."""

    # rsl-rl builds its models as cls(obs, obs_groups, obs_set, output_dim, **cfg): four positionals
    def __init__(  # noqa: PLR0917
        self,
        obs,
        obs_groups,
        obs_set,
        output_dim,
        *,
        reconstruction_group: str = "reconstruction",
        decoder_hidden_dims=(256,),
        activation: str = "elu",
        **kwargs,
    ):
        super().__init__(obs, obs_groups, obs_set, output_dim, activation=activation, **kwargs)
        self.reconstruction_group = reconstruction_group
        self.reconstruction_dim = obs[reconstruction_group].shape[-1]
        self.decoder = MLP(self._get_latent_dim(), self.reconstruction_dim, list(decoder_hidden_dims), activation)
        self.last_latent = None

    def get_latent(self, obs, masks=None, hidden_state=None) -> torch.Tensor:
        self.last_latent = super().get_latent(obs, masks, hidden_state)
        return self.last_latent

    def reconstruct(self) -> torch.Tensor:
        return self.decoder(self.last_latent)


class BeliefStudent(_BeliefDecoder, RNNModel):
    """GRU/LSTM belief encoder, action MLP and reconstruction decoder."""


class BeliefStudentMLP(_BeliefDecoder, MLPModel):
    """The no-recurrence ablation: the same heads on the current observation only."""


class BeliefDistillation(Distillation):
    student: _BeliefDecoder  # a BeliefStudent(MLP)

    def __init__(
        self,
        student,
        teacher,
        storage,
        *,
        privileged_loss_coef: float = 0.5,
        heights_loss_coef: float = 0.5,
        heights_columns=(0, 0),
        reconstruction_group: str = "reconstruction",
        beta: float = 0.0,
        beta_decay: float = 1.0,
        **kwargs,
    ):
        super().__init__(student, teacher, storage, **kwargs)
        self.privileged_loss_coef, self.heights_loss_coef = float(privileged_loss_coef), float(heights_loss_coef)
        self.reconstruction_group = reconstruction_group
        lo, hi = (int(c) for c in heights_columns)
        dim = student.reconstruction_dim
        self.heights_mask = torch.zeros(dim, dtype=torch.bool)
        self.heights_mask[lo:hi] = True
        self.beta, self.beta_decay = float(beta), float(beta_decay)

    def act(self, obs):
        actions = super().act(obs)
        if self.beta > 0.0:  # execute the teacher's action in a beta fraction of the envs
            mix = torch.rand(actions.shape[0], device=actions.device) < self.beta
            teacher_actions = self.transition.privileged_actions
            assert teacher_actions is not None  # super().act() has just set them
            actions = torch.where(mix[:, None], teacher_actions, actions)
            self.transition.actions = actions
        return actions

    def _reconstruction_losses(self, batch):
        target = batch.observations[self.reconstruction_group]
        err = (self.student.reconstruct() - target) ** 2
        heights = err[:, self.heights_mask].mean() if self.heights_mask.any() else err.new_zeros(())
        privileged = err[:, ~self.heights_mask].mean() if (~self.heights_mask).any() else err.new_zeros(())
        return privileged, heights

    def update(self) -> dict[str, float]:
        """rsl-rl's Distillation.update with the reconstruction losses added to the behaviour loss."""
        self.num_updates += 1
        sums = {"behavior": 0.0, "privileged": 0.0, "heights": 0.0}
        loss, cnt = 0, 0
        for _ in range(self.num_learning_epochs):
            self.student.reset(hidden_state=self.last_hidden_states[0])
            self.teacher.reset(hidden_state=self.last_hidden_states[1])
            self.student.detach_hidden_state()
            for batch in self.storage.generator():
                with torch.amp.autocast(
                    device_type=torch.device(self.device).type, enabled=self.use_mixed_precision, dtype=torch.bfloat16
                ):
                    actions = self.student(batch.observations)
                    behavior = self.loss_fn(actions, batch.privileged_actions)
                    privileged, heights = self._reconstruction_losses(batch)
                loss = loss + behavior + self.privileged_loss_coef * privileged + self.heights_loss_coef * heights
                sums["behavior"] += behavior.item()
                sums["privileged"] += privileged.item()
                sums["heights"] += heights.item()
                cnt += 1
                if cnt % self.gradient_length == 0:
                    self.optimizer.zero_grad()
                    loss.backward()
                    if self.max_grad_norm:
                        nn.utils.clip_grad_norm_(self.student.parameters(), self.max_grad_norm)
                    self.optimizer.step()
                    self.student.detach_hidden_state()
                    loss = 0
                assert batch.dones is not None  # the distillation storage always carries them
                dones = batch.dones.view(-1)
                self.student.reset(dones)
                self.teacher.reset(dones)
                self.student.detach_hidden_state(dones)
        self.last_hidden_states = (self.student.get_hidden_state(), self.teacher.get_hidden_state())
        self.student.detach_hidden_state()
        self.student.update_normalization(self.storage.observations.flatten(0, 1))
        self.storage.clear()
        self.beta *= self.beta_decay
        out = {k: v / cnt for k, v in sums.items()}
        out["heights_rmse_m"] = out["heights"] ** 0.5  # the heights are in metres (scale 1)
        out["beta"] = self.beta
        return out
