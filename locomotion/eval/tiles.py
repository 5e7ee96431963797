"""The small worlds evaluation scenarios build: a terrain preset as the typed schema, and grids of one terrain
type at one difficulty with the training terrain's tile geometry."""

from __future__ import annotations

import dataclasses

from omegaconf import OmegaConf

from locomotion.envcfg import CONF_DIR, TerrainSchema, to_typed
from locomotion.learn.ppo import TrainCfg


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
