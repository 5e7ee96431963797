"""The deterministic policy of an `algo=sac` run in plain torch: what evaluate, replay, export and play load
(a trained SAC policy needs no stable-baselines3). It is SB3's actor at its mean, tanh(mu(latent(obs))),
behind the observation standardizer SAC trained with and in front of the action map below."""

from typing import Any, cast

import torch
from torch import nn

# algo.activation for SAC: a torch module class (stable-baselines3 takes the class)
SAC_ACTIVATIONS: dict[str, type[nn.Module]] = {
    "relu": nn.ReLU,
    "elu": nn.ELU,
    "selu": nn.SELU,
    "lrelu": nn.LeakyReLU,
    "tanh": nn.Tanh,
    "sigmoid": nn.Sigmoid,
    "softplus": nn.Softplus,
    "gelu": nn.GELU,
    "swish": nn.SiLU,
    "mish": nn.Mish,
}


class ActionMap(nn.Module):
    """A tanh action a in [-1, 1]^A to the env's action: bound * a action units around the default pose
    (0 is the default pose), clipped to the env's box (the joint range, in action units)."""

    scale: torch.Tensor
    low: torch.Tensor
    high: torch.Tensor

    def __init__(self, low: torch.Tensor, high: torch.Tensor, bound: float):
        super().__init__()
        self.register_buffer("scale", torch.full_like(low, float(bound)))
        self.register_buffer("low", low.clone().float())
        self.register_buffer("high", high.clone().float())

    def forward(self, a: torch.Tensor) -> torch.Tensor:
        return torch.minimum(torch.maximum(self.scale * a, self.low), self.high)


class ObsStandardizer(nn.Module):
    """(obs - mean) / sqrt(var + eps), clipped: SB3's VecNormalize observation transform, frozen."""

    mean: torch.Tensor
    var: torch.Tensor

    def __init__(self, dim: int, clip: float, eps: float = 1e-8):
        super().__init__()
        self.register_buffer("mean", torch.zeros(dim))
        self.register_buffer("var", torch.ones(dim))
        self.clip, self.eps = float(clip), float(eps)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return torch.clamp((obs - self.mean) / torch.sqrt(self.var + self.eps), -self.clip, self.clip)


class SacPolicy(nn.Module):
    """obs (the 'policy' group, a tensor or the env's TensorDict) -> env actions. `obs_normalizer` and `mlp`
    are the two parts learn/io/export.py writes out (no `distribution`: the output is already deterministic)."""

    def __init__(  # noqa: PLR0917
        self,
        obs_dim: int,
        hidden_dims: list[int],
        activation: str,
        action_map: ActionMap,
        obs_clip: float | None,
    ):
        super().__init__()
        self.obs_normalizer = ObsStandardizer(obs_dim, obs_clip) if obs_clip is not None else nn.Identity()
        layers: list[nn.Module] = []
        last = obs_dim
        for h in hidden_dims:
            layers += [nn.Linear(last, h), SAC_ACTIVATIONS[activation]()]
            last = h
        self.mlp = nn.Sequential(*layers, nn.Linear(last, action_map.scale.numel()), nn.Tanh(), action_map)

    @property
    def action_map(self) -> ActionMap:
        return cast(ActionMap, self.mlp[-1])

    def forward(self, obs) -> torch.Tensor:
        x = obs if isinstance(obs, torch.Tensor) else obs["policy"]
        return self.mlp(self.obs_normalizer(x))

    @torch.no_grad()
    def copy_from(self, actor: Any, obs_mean=None, obs_var=None) -> "SacPolicy":
        """Take SB3's actor weights (its latent_pi Linear layers, then mu) and the standardizer's statistics."""
        ours = [m for m in self.mlp if isinstance(m, nn.Linear)]
        theirs: list[Any] = [m for m in actor.latent_pi if isinstance(m, nn.Linear)] + [actor.mu]
        if len(ours) != len(theirs):
            raise ValueError(f"actor has {len(theirs)} linear layers, this policy {len(ours)}")
        for a, b in zip(ours, theirs, strict=True):
            a.weight.copy_(b.weight)
            a.bias.copy_(b.bias)
        norm = self.obs_normalizer
        if isinstance(norm, ObsStandardizer):
            norm.mean.copy_(torch.as_tensor(obs_mean, dtype=torch.float32))
            norm.var.copy_(torch.as_tensor(obs_var, dtype=torch.float32))
        return self
