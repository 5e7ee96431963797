"""The exportable form of an actor with observation encoders (learn/ppo/encoders.py, seed 004's teacher):

  encoders_mlp   obs [batch, D] -> actions [batch, A]

obs is [proprioception, each encoded group's input in algo.actor_encoders' order] (policy.json names every
term with its group and columns); inside, each encoded group goes through its normalizer and encoder MLP to a
latent, and the actor's MLP reads [normalized proprioception, the latents], as the torch actor does.
learn/io/export.py writes it as TorchScript, ONNX and policy.json like every other kind.
"""

from __future__ import annotations

import copy

import torch
import torch.nn as nn

KIND = "encoders_mlp"


def has_encoders(model) -> bool:
    """True for an EncodersActor (it names the groups it encodes)."""
    return bool(getattr(model, "encoded", None))


def encoded_groups(model) -> list[str]:
    """The groups after the proprioception in the exported input, in their order there."""
    return list(getattr(model, "encoded", None) or [])


class EncodersMlp(nn.Module):
    """An EncodersActor on one concatenated observation, deterministic, on the CPU."""

    def __init__(self, model):
        super().__init__()
        # only these: the model's distribution holds non-leaf tensors from the last update
        self.normalizer = copy.deepcopy(model.obs_normalizer).cpu().eval()
        self.mlp = copy.deepcopy(model.mlp).cpu().eval()
        dist = getattr(model, "distribution", None)
        self.head = dist.as_deterministic_output_module() if dist is not None else nn.Identity()
        self.encoders = nn.ModuleList(
            nn.Sequential(copy.deepcopy(model.encoder_normalizers[g]), copy.deepcopy(model.encoders[g])).cpu().eval()
            for g in model.encoded
        )
        # each encoded group's columns, after the proprioception's obs_dim columns
        sizes = [int(model.encoders[g][0].in_features) for g in model.encoded]
        starts = [int(model.obs_dim) + sum(sizes[:i]) for i in range(len(sizes))]
        self.proprioception_dim = int(model.obs_dim)
        self.starts = starts
        self.stops = [s + n for s, n in zip(starts, sizes, strict=True)]

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        parts = [self.normalizer(obs[:, : self.proprioception_dim])]
        for i, encoder in enumerate(self.encoders):
            parts.append(encoder(obs[:, self.starts[i] : self.stops[i]]))
        return self.head(self.mlp(torch.cat(parts, dim=1)))
