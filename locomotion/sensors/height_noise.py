"""Noise on the star height scan, as a real robot's elevation map has it (seed 004 section 5, after
Miki et al. 2022): per-sample Gaussian noise, a per-foot height offset drawn once per episode
(a map that is shifted under one foot), outliers, and missing samples replaced by a fill value.

`scale` in [0, 1] multiplies every standard deviation and probability: the student's noise curriculum
ramps it up from 0.
"""

from __future__ import annotations

import torch


class HeightNoise:
    def __init__(
        self,
        num_envs: int,
        num_feet: int,
        gen: torch.Generator,
        *,
        gaussian_std_m: float = 0.02,
        foot_offset_std_m: float = 0.03,
        outlier_prob: float = 0.02,
        outlier_m: float = 0.3,
        missing_prob: float = 0.05,
        fill_m: float = 0.0,
    ):
        self.gen = gen
        self.gaussian_std_m, self.foot_offset_std_m = float(gaussian_std_m), float(foot_offset_std_m)
        self.outlier_prob, self.outlier_m = float(outlier_prob), float(outlier_m)
        self.missing_prob, self.fill_m = float(missing_prob), float(fill_m)
        self.scale = 1.0
        self.unit_offset = torch.randn(num_envs, num_feet, generator=gen)  # N(0, 1), times std * scale

    def reset(self, ids: torch.Tensor) -> None:
        """New per-foot offsets for the envs starting an episode."""
        if len(ids):
            self.unit_offset[ids] = torch.randn(len(ids), self.unit_offset.shape[1], generator=self.gen)

    def apply(self, heights_m: torch.Tensor) -> torch.Tensor:
        """(N, L * P) clean heights (m) -> noisy heights, same shape."""
        n, lp = heights_m.shape
        s, g = float(self.scale), self.gen
        if s <= 0.0:
            return heights_m
        h = heights_m.view(n, self.unit_offset.shape[1], -1)
        h = h + s * self.foot_offset_std_m * self.unit_offset[:, :, None]
        h = h + s * self.gaussian_std_m * torch.randn(h.shape, generator=g)
        outlier = torch.rand(h.shape, generator=g) < s * self.outlier_prob
        h = torch.where(outlier, h + self.outlier_m * (2 * torch.rand(h.shape, generator=g) - 1), h)
        missing = torch.rand(h.shape, generator=g) < s * self.missing_prob
        h = torch.where(missing, torch.full_like(h, self.fill_m), h)
        return h.reshape(n, lp)
