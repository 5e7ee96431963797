"""The base's motion between policy steps, for terms that integrate progress (seed 003's rewards, its death wall)."""

from __future__ import annotations

import torch


class StepDisplacement:
    """The base's xy displacement over the last policy step (m, world frame), zero on an episode's first step.
    Call `displacement` once per step; `reset(ids)` at episode starts."""

    def __init__(self, env):
        self.prev_xy = torch.zeros(env.num_envs, 2)
        self.fresh = torch.ones(env.num_envs, dtype=torch.bool)

    def displacement(self, env) -> torch.Tensor:
        xy = env.state.base_pos_w[:, :2]
        d = torch.where(self.fresh[:, None], torch.zeros_like(xy), xy - self.prev_xy)
        self.prev_xy, self.fresh = xy.clone(), torch.zeros_like(self.fresh)
        return d

    def reset(self, ids: torch.Tensor) -> None:
        self.fresh[ids] = True
