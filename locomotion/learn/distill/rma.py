"""Rapid motor adaptation (seed 000 section 5.2; Kumar et al. 2021) as rsl-rl models and a Distillation loss.

Phase 1 (`train +experiment=rma_flat`): PPO whose actor reads z = e(mu), an MLP encoding of the randomized
physics (the `env_params` observation group), beside its proprioception: pi(a | o, z). The encoder e and the
policy train together from the reward (EnvEncoderActor).

Phase 2 (`adapt policy=<phase-1 checkpoint>`, learn/distill/adapt.py): the adaptation module phi estimates z from the
recent states and actions (the `adaptation` group), z_hat = phi(x_{t-k:t-1}, a_{t-k:t-1}), trained by MSE
against the frozen encoder's z on rollouts of the policy acting with z_hat (AdaptationDistillation, rsl-rl's
Distillation with that loss). The policy's weights are the phase-1 policy's, frozen. phi runs every
`every_k_steps` policy steps while acting (collection, evaluation, the export); the policy holds the last z_hat
in between, as a deployed robot runs phi slower than the policy.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import torch
import torch.nn as nn
from rsl_rl.algorithms import Distillation
from rsl_rl.models import MLPModel
from rsl_rl.modules import MLP, EmpiricalNormalization

from locomotion.errors import COUNT, ConfigError, bounded, check_layer_sizes


@dataclass
class EnvEncoderCfg:
    """Phase 1 (`algo.env_encoder`): the actor reads z = e(mu), mu this observation group, beside `policy`."""

    group: str = "env_params"
    latent_dim: int = bounded(8, COUNT)
    hidden_dims: list[int] = field(default_factory=lambda: [64, 32])


def check_env_encoder(cfg) -> None:
    e = cfg.algo.env_encoder
    check_layer_sizes("algo.env_encoder.hidden_dims", e.hidden_dims)
    groups = list(cfg.task.observations)
    if e.group not in groups or e.group in ("policy", "critic"):
        raise ConfigError(
            "algo.env_encoder.group",
            f"{e.group!r} must be an observation group of its own (task.observations: {groups})",
        )
    for key, bad in (
        ("algo.name", cfg.algo.name == "sac"),
        ("algo.symmetry.enabled", cfg.algo.symmetry.enabled is True),
    ):
        if bad:
            raise ConfigError(key, "not with algo.env_encoder (RMA's phase 1 is PPO, without symmetry augmentation)")


def encoder_actor_cfg(e: EnvEncoderCfg) -> dict:
    """What rsl-rl's actor config gets for phase 1 (beside hidden_dims, activation, normalization)."""
    return {
        "class_name": "locomotion.learn.distill.rma:EnvEncoderActor",
        "latent_group": e.group,
        "latent_dim": int(e.latent_dim),
        "latent_hidden_dims": list(e.hidden_dims),
    }


class _LatentActor(MLPModel):
    """An MLP actor on [normalized proprioception, z]. z comes from one observation group (`latent_group`)
    through `latent_net` (e for EnvEncoderActor, phi for AdaptedActor); the set's other groups are the
    proprioception, normalized as rsl-rl's MLPModel normalizes its input."""

    # rsl-rl builds its models as cls(obs, obs_groups, obs_set, output_dim, **cfg): four positionals
    def __init__(  # noqa: PLR0917
        self,
        obs,
        obs_groups,
        obs_set,
        output_dim,
        *,
        latent_group: str,
        latent_dim: int = 8,
        latent_hidden_dims=(64, 32),
        activation: str = "elu",
        **kwargs,
    ):
        if latent_group not in obs_groups[obs_set]:
            raise ValueError(f"the {obs_set!r} observation set {obs_groups[obs_set]} lacks {latent_group!r}")
        self.latent_group, self.latent_dim = latent_group, int(latent_dim)
        super().__init__(obs, obs_groups, obs_set, output_dim, activation=activation, **kwargs)
        self.latent_input_dim = int(obs[latent_group].shape[-1])
        self.latent_normalizer = (
            EmpiricalNormalization(self.latent_input_dim) if self.obs_normalization else nn.Identity()
        )
        self.latent_net = MLP(self.latent_input_dim, self.latent_dim, list(latent_hidden_dims), activation)

    def _get_obs_dim(self, obs, obs_groups, obs_set):
        groups = [g for g in obs_groups[obs_set] if g != self.latent_group]
        return groups, sum(int(obs[g].shape[-1]) for g in groups)

    def _get_latent_dim(self) -> int:
        return self.obs_dim + self.latent_dim

    def proprioception(self, obs) -> torch.Tensor:
        return self.obs_normalizer(torch.cat([obs[g] for g in self.obs_groups], dim=-1))

    def encode(self, obs) -> torch.Tensor:
        """z from the latent group of obs (every row, now)."""
        return self.latent_net(self.latent_normalizer(obs[self.latent_group]))

    def latent_z(self, obs) -> torch.Tensor:
        return self.encode(obs)

    def get_latent(self, obs, masks=None, hidden_state=None) -> torch.Tensor:
        return torch.cat([self.proprioception(obs), self.latent_z(obs)], dim=-1)

    def act_on_z(self, obs, z: torch.Tensor) -> torch.Tensor:
        """The deterministic action for a given z (phase 1's policy on phi's estimate, or the reverse)."""
        out = self.mlp(torch.cat([self.proprioception(obs), z], dim=-1))
        return out if self.distribution is None else self.distribution.deterministic_output(out)

    def update_normalization(self, obs) -> None:
        super().update_normalization(obs)
        if self.obs_normalization:
            self.latent_normalizer.update(obs[self.latent_group])  # type: ignore[operator]

    def as_jit(self) -> nn.Module:
        raise NotImplementedError("export an RMA policy with locomotion.learn.io.export.export_policy")

    as_onnx = as_jit  # type: ignore[assignment]


class EnvEncoderActor(_LatentActor):
    """Phase 1: pi(a | o, e(mu)), mu the `env_params` group (the randomized physics)."""

    def __init__(self, obs, obs_groups, obs_set, output_dim, *, latent_group: str = "env_params", **kwargs):  # noqa: PLR0917
        super().__init__(obs, obs_groups, obs_set, output_dim, latent_group=latent_group, **kwargs)


class AdaptedActor(_LatentActor):
    """Phase 2: the phase-1 policy (frozen) on z_hat = phi(history), phi re-run every `every_k_steps` steps
    while acting; a forward pass on a batch of stored observations (`holding` off) estimates every row."""

    def __init__(  # noqa: PLR0917
        self,
        obs,
        obs_groups,
        obs_set,
        output_dim,
        *,
        latent_group: str = "adaptation",
        every_k_steps: int = 1,
        **kwargs,
    ):
        super().__init__(obs, obs_groups, obs_set, output_dim, latent_group=latent_group, **kwargs)
        if every_k_steps < 1:
            raise ValueError(f"every_k_steps must be >= 1, got {every_k_steps}")
        self.every_k_steps = int(every_k_steps)
        for module in (self.obs_normalizer, self.mlp, self.distribution):
            if isinstance(module, nn.Module):
                module.requires_grad_(False)
        self.holding = True  # acting: phi every k steps; AdaptationDistillation turns it off to learn
        self.z_held: torch.Tensor | None = None
        self.age: torch.Tensor | None = None  # policy steps since phi last ran, per env

    def policy_state_keys(self) -> list[str]:
        """The state-dict keys that are the phase-1 policy's (copied from it, frozen)."""
        return [k for k in self.state_dict() if not k.startswith(("latent_net.", "latent_normalizer."))]

    def latent_z(self, obs) -> torch.Tensor:
        if not self.holding:
            return self.encode(obs)
        n = int(obs.batch_size[0])
        if self.z_held is None or self.age is None or len(self.z_held) != n:
            self.z_held = torch.zeros(n, self.latent_dim, device=obs.device)
            self.age = torch.full((n,), self.every_k_steps, dtype=torch.long, device=obs.device)
        due = self.age >= self.every_k_steps
        if bool(due.any()):
            self.z_held[due] = self.encode(obs)[due].detach()
            self.age[due] = 0
        self.age += 1
        return self.z_held

    def reset(self, dones=None, hidden_state=None) -> None:
        """An env that starts over runs phi at its next step."""
        if not self.holding or self.age is None:
            return
        if dones is None:  # every env: drop the state, the next step makes it anew (also outside inference mode)
            self.z_held = self.age = None
        else:
            self.age[dones.to(torch.bool).view(-1)] = self.every_k_steps

    def update_normalization(self, obs) -> None:
        """phi's input statistics only: the policy's normalizer is the phase-1 policy's."""
        if self.obs_normalization:
            self.latent_normalizer.update(obs[self.latent_group])  # type: ignore[operator]


class AdaptationDistillation(Distillation):
    """rsl-rl's Distillation with RMA's loss: the student (an AdaptedActor) acts, and phi learns
    MSE(z_hat, z), z the teacher's (the phase-1 EnvEncoderActor) encoding of the true env parameters.
    `action_loss_coef` adds the behaviour loss on the actions (0 in RMA)."""

    student: AdaptedActor
    teacher: EnvEncoderActor

    def __init__(self, student, teacher, storage, *, action_loss_coef: float = 0.0, **kwargs):
        super().__init__(student, teacher, storage, **kwargs)
        self.action_loss_coef = float(action_loss_coef)

    def update(self) -> dict[str, float]:
        self.num_updates += 1
        self.student.holding = False
        # phi's input statistics first: it learns on inputs normalized as it will see them (rsl-rl updates a
        # distillation student's normalizer after the update, and phi's first fit would be to raw inputs)
        self.student.update_normalization(self.storage.observations.flatten(0, 1))
        sums, cnt, loss = {"latent": 0.0, "behavior": 0.0}, 0, 0
        for _ in range(self.num_learning_epochs):
            for batch in self.storage.generator():
                with torch.no_grad():
                    z = self.teacher.encode(batch.observations)
                z_hat = self.student.encode(batch.observations)
                latent = self.loss_fn(z_hat, z)
                step_loss = latent
                if self.action_loss_coef > 0:
                    behavior = self.loss_fn(self.student(batch.observations), batch.privileged_actions)
                    step_loss = step_loss + self.action_loss_coef * behavior
                    sums["behavior"] += behavior.item()
                loss = loss + step_loss
                sums["latent"] += latent.item()
                cnt += 1
                if cnt % self.gradient_length == 0:
                    self.optimizer.zero_grad()
                    loss.backward()  # type: ignore[union-attr]
                    if self.max_grad_norm:
                        nn.utils.clip_grad_norm_(self.student.parameters(), self.max_grad_norm)
                    self.optimizer.step()
                    loss = 0
        self.storage.clear()
        self.student.holding = True
        out = {k: v / max(cnt, 1) for k, v in sums.items()}
        out["latent_rmse"] = out["latent"] ** 0.5
        return out


def copy_policy(student: AdaptedActor, teacher: EnvEncoderActor) -> None:
    """The phase-1 policy's weights (normalizer, MLP, distribution) into the adapted actor; phi stays its own."""
    source = teacher.state_dict()
    keys = student.policy_state_keys()
    missing = [k for k in keys if k not in source]
    if missing:
        raise ValueError(f"the phase-1 policy lacks {missing[:3]}: not an EnvEncoderActor checkpoint?")
    student.load_state_dict({**student.state_dict(), **{k: source[k] for k in keys}})
