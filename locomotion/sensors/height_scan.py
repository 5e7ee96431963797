"""Height scanners over the terrain's own height query (no MuJoCo rays: they cost 8x the whole step).

StarScanner: concentric rings around each foot, yaw-aligned with the base, centred on the foot's
horizontal position; heights relative to the foot (seed 004, Miki et al. 2022: 5 rings,
radii 0.08-0.48 m, 6+8+10+12+16 = 52 samples per foot).
GridScanner: a regular grid under the base (legged_gym: 17 x 11 over 1.6 x 1.0 m), relative to the base.
"""

from __future__ import annotations

import math

import torch

from locomotion import math as lm
from locomotion.ground import ground_height_m as _ground

DEFAULT_RINGS = ((0.08, 6), (0.16, 8), (0.26, 10), (0.36, 12), (0.48, 16))


def star_pattern(rings=DEFAULT_RINGS) -> torch.Tensor:
    """(P, 2) xy offsets (m) in the yaw frame: ring k has count_k points at radius_k, staggered."""
    pts = []
    for k, (radius, count) in enumerate(rings):
        phase = (k % 2) * math.pi / count
        for i in range(int(count)):
            a = phase + 2 * math.pi * i / count
            pts.append((radius * math.cos(a), radius * math.sin(a)))
    return torch.tensor(pts, dtype=torch.float32)


def grid_pattern(*, size_x_m=1.6, size_y_m=1.0, nx=17, ny=11) -> torch.Tensor:
    xs = torch.linspace(-size_x_m / 2, size_x_m / 2, nx)
    ys = torch.linspace(-size_y_m / 2, size_y_m / 2, ny)
    gx, gy = torch.meshgrid(xs, ys, indexing="ij")
    return torch.stack([gx.flatten(), gy.flatten()], dim=1)


def _yaw_rotate(offsets: torch.Tensor, yaw: torch.Tensor) -> torch.Tensor:
    """offsets (P, 2), yaw (N,) -> (N, P, 2) rotated into the world."""
    c, s = torch.cos(yaw)[:, None], torch.sin(yaw)[:, None]
    x, y = offsets[:, 0][None], offsets[:, 1][None]
    return torch.stack([c * x - s * y, s * x + c * y], dim=-1)


class StarScanner:
    def __init__(self, rings=DEFAULT_RINGS):
        self.offsets = star_pattern(rings)

    @property
    def points_per_foot(self) -> int:
        return len(self.offsets)

    def points_w(self, foot_pos_w: torch.Tensor, base_quat_w: torch.Tensor) -> torch.Tensor:
        """(N, L, P, 2) world xy of the samples."""
        rot = _yaw_rotate(self.offsets, lm.yaw_from_quat(base_quat_w))  # (N, P, 2)
        return foot_pos_w[:, :, None, :2] + rot[:, None]

    def scan(self, terrain, foot_pos_w: torch.Tensor, base_quat_w: torch.Tensor) -> torch.Tensor:
        """(N, L * P) ground height minus foot height (m): negative below the foot."""
        xy = self.points_w(foot_pos_w, base_quat_w)
        h = _ground(terrain, xy) - foot_pos_w[:, :, None, 2]
        return h.flatten(1)


class GridScanner:
    def __init__(self, *, size_x_m=1.6, size_y_m=1.0, nx=17, ny=11):
        self.offsets = grid_pattern(size_x_m=size_x_m, size_y_m=size_y_m, nx=nx, ny=ny)

    def scan(self, terrain, base_pos_w: torch.Tensor, base_quat_w: torch.Tensor) -> torch.Tensor:
        """(N, nx * ny) ground height minus base height (m)."""
        xy = base_pos_w[:, None, :2] + _yaw_rotate(self.offsets, lm.yaw_from_quat(base_quat_w))
        return _ground(terrain, xy) - base_pos_w[:, None, 2]
