"""Pure terrain generation (numpy / trimesh / mujoco only -- never imports locomotion).

Public API::

    from terrains import TerrainConfig, TerrainGrid, build_terrain, register_terrain
    cfg = TerrainConfig(kind="grid", num_rows=10, num_cols=8, proportions={"pyramid_stairs": 1.0})
    grid = TerrainGrid(cfg)            # validates, then builds (deterministic from cfg.seed)
    z = grid.height_at(x, y)           # vectorised true surface height
    grid.add_to_spec(spec)             # hfield + box geoms into an mujoco.MjSpec
"""

from terrains.config import TerrainConfig
from terrains.grid import TerrainGrid, allocate_columns, build_terrain, ray_heights
from terrains.types import (
    TERRAIN_TYPES,
    TerrainType,
    TileGeometry,
    register_terrain,
    resolve_params,
)

__all__ = [
    "TERRAIN_TYPES",
    "TerrainConfig",
    "TerrainGrid",
    "TerrainType",
    "TileGeometry",
    "allocate_columns",
    "build_terrain",
    "ray_heights",
    "register_terrain",
    "resolve_params",
]
