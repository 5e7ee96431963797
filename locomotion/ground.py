"""The ground height under world xy points: the terrain grid's height query on torch tensors, or 0 on a plane.

The env asks for ~200k heights per step (the star scan), so a grid is queried here in float32 torch ops
(multi-threaded under torch's intra-op threads) rather than through ``TerrainGrid.height_at``, the float64
NumPy reference it matches: same triangulation, same box raster. Float32 costs nothing on smooth ground (the
grid's coordinates are ~0.2 km, so ~1e-5 m) but a point within ~1e-5 m of a box edge may read the other side.
"""

from __future__ import annotations

import weakref

import numpy as np
import torch

from terrains import TerrainGrid

_QUERIES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


class GridHeights:
    """``TerrainGrid.height_at`` for (..., 2) float32 tensors; build once per grid (``grid_heights``)."""

    def __init__(self, grid):
        self.x0_m, self.y0_m = float(grid.x0), float(grid.y0)
        self.cells_x, self.cells_y = int(grid.nx), int(grid.ny)
        self.inv_cell_m = 1.0 / float(grid.horizontal_scale_m)
        self.vertex_z_m = torch.from_numpy(grid.heightmap.astype(np.float32)).flatten()
        self.box_top_m = None
        if len(grid.boxes):
            self.box_rows, self.box_cols = grid.box_top.shape
            self.inv_box_cell_m = 1.0 / float(grid.box_resolution_m)
            self.box_top_m = torch.from_numpy(np.ascontiguousarray(grid.box_top, np.float32)).flatten()

    @staticmethod
    def _cell(v: torch.Tensor, *, origin_m: float, inv_m: float, cells: int):
        """Index of the cell along one axis (clamped to the grid) and the position inside it in [0, 1]."""
        f = ((v - origin_m) * inv_m).clamp_(0.0, float(cells))
        i = f.long().clamp_(max=cells - 1)
        return i, f - i

    def _surface(self, xy_w: torch.Tensor):
        """Heightfield triangle under each point: (z, d/dx, d/dy, box top or None), like TerrainGrid's."""
        x, y = xy_w[..., 0].float(), xy_w[..., 1].float()
        ix, u = self._cell(x, origin_m=self.x0_m, inv_m=self.inv_cell_m, cells=self.cells_x)
        iy, v = self._cell(y, origin_m=self.y0_m, inv_m=self.inv_cell_m, cells=self.cells_y)
        w = self.cells_x + 1
        k = iy * w + ix
        lower = u >= v  # MuJoCo's diagonal: triangle (00, 10, 11), else (00, 01, 11)
        z00, z11 = self.vertex_z_m.take(k), self.vertex_z_m.take(k + (w + 1))
        zm = self.vertex_z_m.take(k + torch.where(lower, 1, w))
        leg1, leg2 = zm - z00, z11 - zm  # rise along the triangle's legs: x then y (lower), y then x (upper)
        z = z00 + torch.maximum(u, v) * leg1 + torch.minimum(u, v) * leg2
        box = None
        if self.box_top_m is not None:
            bx = ((x - self.x0_m) * self.inv_box_cell_m).long().clamp_(0, self.box_cols - 1)
            by = ((y - self.y0_m) * self.inv_box_cell_m).long().clamp_(0, self.box_rows - 1)
            box = self.box_top_m.take(by * self.box_cols + bx)
        return z, lower, leg1, leg2, box

    def __call__(self, xy_w: torch.Tensor) -> torch.Tensor:
        z, _, _, _, box = self._surface(xy_w)
        return z if box is None else torch.maximum(z, box)

    def normals(self, xy_w: torch.Tensor) -> torch.Tensor:
        """(..., 3) unit surface normals in the world frame; box tops give +z (``TerrainGrid.normal_at``)."""
        z, lower, leg1, leg2, box = self._surface(xy_w)
        inv = self.inv_cell_m
        gx, gy = torch.where(lower, leg1, leg2) * inv, torch.where(lower, leg2, leg1) * inv
        if box is not None:
            on_box = box >= z
            gx, gy = gx.masked_fill(on_box, 0.0), gy.masked_fill(on_box, 0.0)
        n = torch.stack([-gx, -gy, torch.ones_like(gx)], dim=-1)
        return n / n.norm(dim=-1, keepdim=True)


def grid_heights(terrain) -> GridHeights | None:
    """The cached torch query of a TerrainGrid with a heightfield; None for anything else (a plane, a test double)."""
    if not isinstance(terrain, TerrainGrid) or terrain.heightmap is None:
        return None
    q = _QUERIES.get(terrain)
    if q is None:
        q = _QUERIES[terrain] = GridHeights(terrain)
    return q


def ground_height_m(terrain, xy_w: torch.Tensor) -> torch.Tensor:
    """xy_w (..., 2) world positions (m) -> (...) ground height (m); terrain None is the plane z = 0."""
    if terrain is None:
        return torch.zeros(xy_w.shape[:-1])
    q = grid_heights(terrain)
    if q is not None:
        return q(xy_w)
    a = xy_w.numpy()
    return torch.from_numpy(terrain.height_at(a[..., 0], a[..., 1])).float()


def ground_normal_w(terrain, xy_w: torch.Tensor) -> torch.Tensor:
    """xy_w (..., 2) world positions (m) -> (..., 3) unit ground normals in the world frame (+z on a plane)."""
    if terrain is None:
        return torch.tensor([0.0, 0.0, 1.0]).expand(*xy_w.shape[:-1], 3).clone()
    q = grid_heights(terrain)
    if q is not None:
        return q.normals(xy_w)
    a = xy_w.numpy()
    return torch.from_numpy(terrain.normal_at(a[..., 0], a[..., 1])).float()
