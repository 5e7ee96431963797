"""The small worlds evaluation scenarios build: a terrain preset as the typed schema, grids of one terrain
type at one difficulty with the training terrain's tile geometry, and headings whose path crosses the terrain."""

from __future__ import annotations

import dataclasses
import math

import torch
from omegaconf import OmegaConf

from locomotion.envcfg import CONF_DIR, TerrainSchema, to_typed
from locomotion.ground import ground_height_m
from locomotion.learn.ppo.ppo import TrainCfg


def terrain_preset(name: str) -> TerrainSchema:
    """conf/terrain/<name>.yaml as the typed schema."""
    node = OmegaConf.merge(OmegaConf.structured(TerrainSchema), OmegaConf.load(CONF_DIR / "terrain" / f"{name}.yaml"))
    return to_typed(node)


def tile_cfg(
    train_cfg: TrainCfg, kind: str, difficulty: float, *, params: dict | None = None, tiles: int = 1, seed: int = 7
) -> TerrainSchema:
    """A tiles x tiles grid of one terrain type at one difficulty, with the training terrain's tile geometry
    (conf/terrain/rough.yaml's when the run trained on a plane)."""
    t = train_cfg.terrain
    if t.kind != "grid" or kind not in t.params:
        t = terrain_preset("rough")
    p = {**(t.params.get(kind) or {}), **(params or {})}
    return dataclasses.replace(
        t,
        kind="grid",
        num_rows=tiles,
        num_cols=tiles,
        border_m=4.0,
        proportions={kind: 1.0},
        params={kind: p},
        seed=seed,
        curriculum=False,
        difficulty_range=[float(difficulty), float(difficulty)],
    )


PATH_HALF_WIDTH_M = 0.15  # a traversal path is this wide either side of its line (a Go1's feet: ~0.13 m)
HEADING_TRIES = 64


def path_meets_blocks(env, start_xy, yaw, *, length_m: float, min_height_m: float) -> torch.Tensor:
    """(m,) whether the path of each robot (length_m from start_xy along yaw, PATH_HALF_WIDTH_M either side)
    crosses ground higher than min_height_m."""
    along = torch.arange(0.3, length_m + 1e-6, 0.02)
    side = torch.tensor([-PATH_HALF_WIDTH_M, 0.0, PATH_HALF_WIDTH_M])
    fwd = torch.stack([torch.cos(yaw), torch.sin(yaw)], 1)
    left = torch.stack([-fwd[:, 1], fwd[:, 0]], 1)
    pts = (
        start_xy[:, None, None]
        + along[None, :, None, None] * fwd[:, None, None]
        + side[None, None, :, None] * left[:, None, None]
    )
    h = ground_height_m(env.terrain, pts.reshape(-1, 2)).reshape(len(yaw), -1)
    return h.max(1).values > min_height_m


def headings_over_blocks(env, start_xy, yaw, *, gen, length_m: float, min_height_m: float):
    """Each robot's heading redrawn (up to HEADING_TRIES times) until its path meets a block: a blocks row
    measures walking over blocks, not between them. (yaw, whether each path meets one)."""
    ok = path_meets_blocks(env, start_xy, yaw, length_m=length_m, min_height_m=min_height_m)
    for _ in range(HEADING_TRIES):
        if bool(ok.all()):
            break
        yaw = torch.where(ok, yaw, (2 * torch.rand(len(yaw), generator=gen) - 1) * math.pi)
        ok = path_meets_blocks(env, start_xy, yaw, length_m=length_m, min_height_m=min_height_m)
    return yaw, ok
