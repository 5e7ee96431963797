"""Observation encoders inside the actor (seed 004's teacher, section 4.1: "a combination of encoders and
multi-layer perceptrons"): each group named under `algo.actor_encoders` goes through its own MLP to a latent,
and the actor's MLP reads [normalized `policy`, every latent]. The encoders learn with the policy, from the
reward. With `algo.actor_encoders: {privileged: ..., heights: ...}` the actor reads Table 4.3's privileged
state and Table 4.2's heights through encoders, as the seed's teacher does (conf/experiment/teacher_seed004.yaml).

It exports as the `encoders_mlp` kind (learn/io/export_encoders.py): one input, the groups concatenated. A
robot has no privileged state to give it, so outside the training env it runs where those terms can be
computed (docs/teacher_student.md); the seed's student (`distill student_obs=seed004`) is what a robot runs.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import torch
import torch.nn as nn
from rsl_rl.models import MLPModel
from rsl_rl.modules import MLP, EmpiricalNormalization

from locomotion.errors import COUNT, ConfigError, bounded, check_layer_sizes


@dataclass
class ActorEncoderCfg:
    """One observation group's encoder in the actor: an MLP of hidden_dims to latent_dim values."""

    latent_dim: int = bounded(16, COUNT)
    hidden_dims: list[int] = field(default_factory=lambda: [64, 32])


def check_actor_encoders(cfg) -> None:
    """Each encoded group is an observation group of its own; not beside RMA's encoder, SAC or mirroring."""
    if not cfg.algo.actor_encoders:
        return
    groups = list(cfg.task.observations)
    for name, e in cfg.algo.actor_encoders.items():
        key = f"algo.actor_encoders.{name}"
        if name not in groups or name in ("policy", "critic"):
            raise ConfigError(key, f"{name!r} must be an observation group of its own (task.observations: {groups})")
        check_layer_sizes(f"{key}.hidden_dims", e.hidden_dims)
    for key, bad in (
        ("algo.name", cfg.algo.name == "sac"),
        ("algo.env_encoder", cfg.algo.env_encoder is not None),
        ("algo.symmetry.enabled", cfg.algo.symmetry.enabled is True),
    ):
        if bad:
            raise ConfigError(key, "not with algo.actor_encoders (a PPO actor of its own, not mirrored)")


def add_to_actor(actor: dict, encoders) -> list[str]:
    """In place: rsl-rl's actor config (hidden_dims, activation, ...) made an EncodersActor's when any group is
    encoded; the groups it adds to the actor's observation set."""
    if not encoders:
        return []
    plain = {str(g): {"latent_dim": int(e.latent_dim), "hidden_dims": list(e.hidden_dims)} for g, e in encoders.items()}
    actor.update({"class_name": "locomotion.learn.ppo.encoders:EncodersActor", "encoders": plain})
    return list(plain)


class EncodersActor(MLPModel):
    """An MLP actor on [normalized proprioception, e_g(normalized group g) for each encoded group g]."""

    # rsl-rl builds its models as cls(obs, obs_groups, obs_set, output_dim, **cfg): four positionals
    def __init__(  # noqa: PLR0917
        self, obs, obs_groups, obs_set, output_dim, *, encoders: dict, activation: str = "elu", **kwargs
    ):
        missing = [g for g in encoders if g not in obs_groups[obs_set]]
        if missing:
            raise ValueError(f"the {obs_set!r} observation set {obs_groups[obs_set]} lacks {missing}")
        self.encoded = list(encoders)
        self.latent_dims = [int(encoders[g]["latent_dim"]) for g in self.encoded]
        super().__init__(obs, obs_groups, obs_set, output_dim, activation=activation, **kwargs)
        dims = {g: int(obs[g].shape[-1]) for g in self.encoded}
        norm = lambda g: EmpiricalNormalization(dims[g]) if self.obs_normalization else nn.Identity()
        self.encoder_normalizers = nn.ModuleDict({g: norm(g) for g in self.encoded})
        self.encoders = nn.ModuleDict(
            {
                g: MLP(dims[g], d, list(encoders[g]["hidden_dims"]), activation)
                for g, d in zip(self.encoded, self.latent_dims, strict=True)
            }
        )

    def _get_obs_dim(self, obs, obs_groups, obs_set):
        groups = [g for g in obs_groups[obs_set] if g not in self.encoded]
        return groups, sum(int(obs[g].shape[-1]) for g in groups)

    def _get_latent_dim(self) -> int:
        return self.obs_dim + sum(self.latent_dims)

    def encode(self, obs) -> list[torch.Tensor]:
        """Each encoded group's latent, in algo.actor_encoders' order."""
        return [self.encoders[g](self.encoder_normalizers[g](obs[g])) for g in self.encoded]

    def get_latent(self, obs, masks=None, hidden_state=None) -> torch.Tensor:
        proprioception = self.obs_normalizer(torch.cat([obs[g] for g in self.obs_groups], dim=-1))
        return torch.cat([proprioception, *self.encode(obs)], dim=-1)

    def update_normalization(self, obs) -> None:
        super().update_normalization(obs)
        if self.obs_normalization:
            for g in self.encoded:
                self.encoder_normalizers[g].update(obs[g])  # type: ignore[operator]

    def as_jit(self) -> nn.Module:
        raise NotImplementedError("export an encoder actor with locomotion.learn.io.export.export_policy")

    as_onnx = as_jit  # type: ignore[assignment]
