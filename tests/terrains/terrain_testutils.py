"""Shared helpers for the terrain tests."""
import mujoco
import numpy as np
import pytest

from terrains import TerrainConfig, TerrainGrid


def small_cfg(types, rows=3, cols=None, **kw):
    if isinstance(types, str):
        types = {types: 1.0}
    cols = cols or len(types)
    base = dict(kind="grid", num_rows=rows, num_cols=cols, tile_size_m=8.0, border_m=1.0,
                proportions=dict(types), seed=123)
    base.update(kw)
    return TerrainConfig(**base)


def compile_grid(grid):
    spec = mujoco.MjSpec()
    grid.add_to_spec(spec)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def near_box_edges(grid, x, y, band=0.01):
    """True where (x, y) is within `band` of any box's vertical side."""
    x = np.asarray(x)
    y = np.asarray(y)
    out = np.zeros(x.shape, bool)
    for cx, cy, _, hx, hy, _ in grid.boxes:
        in_y = np.abs(y - cy) <= hy + band
        in_x = np.abs(x - cx) <= hx + band
        out |= in_y & (np.abs(np.abs(x - cx) - hx) <= band)
        out |= in_x & (np.abs(np.abs(y - cy) - hy) <= band)
    return out
