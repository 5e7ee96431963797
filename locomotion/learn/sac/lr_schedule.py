"""Cosine annealing with warm restarts (SGDR) as a stable-baselines3 learning-rate schedule: seed 003's SAC
(section 4.2) kept the Autonomous Learning Library's cosine-annealing scheduler for the Q networks and the policy.

SB3 calls a schedule with its progress remaining (1 to 0 over one learn() call); a period in env steps needs the
step count instead, so the schedule reads the model's `num_timesteps` (transitions, all envs together) through a
clock bound after the model exists. SAC applies it to the actor, both Q networks and the entropy coefficient.
"""

from __future__ import annotations

import math
from collections.abc import Callable


class CosineWarmRestarts:
    """lr(t) = lr_min + (lr_max - lr_min) (1 + cos(pi (t mod period) / period)) / 2, t in transitions."""

    def __init__(self, lr_max: float, period_steps: int, lr_min: float = 0.0):
        if period_steps < 1:
            raise ValueError(f"period_steps must be >= 1, got {period_steps}")
        self.lr_max, self.period_steps, self.lr_min = float(lr_max), int(period_steps), float(lr_min)
        self.clock: Callable[[], int] = lambda: 0

    def at(self, steps: int) -> float:
        phase = (steps % self.period_steps) / self.period_steps
        return self.lr_min + 0.5 * (self.lr_max - self.lr_min) * (1.0 + math.cos(math.pi * phase))

    def __call__(self, _progress_remaining: float) -> float:
        return self.at(int(self.clock()))
