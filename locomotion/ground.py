"""The ground height under world xy points: the terrain grid's own height query, or 0 on a plane."""

from __future__ import annotations

import torch


def ground_height_m(terrain, xy_w: torch.Tensor) -> torch.Tensor:
    """xy_w (..., 2) world positions (m) -> (...) ground height (m); terrain None is the plane z = 0."""
    if terrain is None:
        return torch.zeros(xy_w.shape[:-1])
    a = xy_w.numpy()
    return torch.from_numpy(terrain.height_at(a[..., 0], a[..., 1])).float()
