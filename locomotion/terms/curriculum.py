"""Terrain curriculum (legged_gym's game-inspired rule) over a terrains.TerrainGrid.

Each env owns a tile (level = row, type = column). At reset it moves up a level if it
walked more than half a tile, down if it covered less than half the distance its command
asked for; envs that pass the top level go to a random level, so the hardest tiles stay
in the mix. On the tile types in demote_on_fall_only (gaps: a robot that stops at a pit it cannot
cross is safe, and demoting it moves it away from the pits it must learn) only an episode that ended
in a termination moves an env down. With random_tile_at_reset, every reset draws a fresh random tile instead
(seed 001 section 4.4).

Curriculum terms (`curriculum.terms`) are a config's own schedules, with every term's protocol (registry.py):
a class built once with (env, **params) whose `reset(env_ids)` runs when episodes end, before the envs
restart (it reads how the episode went: env.state, env.terminated), with an optional per-step `update(env)`;
`__call__(env)` (or a function `f(env, **params)`) is its level, logged as `Curriculum/<name>` (the mean)
whenever episodes end.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import torch

from locomotion.errors import check_fraction, check_positive
from locomotion.terms import registry
from locomotion.terms.manager import TermManager

TERMS: dict = {}  # the package's own curriculum is the terrain's (TerrainCurriculum); a config names its own


@dataclass
class CurriculumTermCfg:
    func: str = ""  # empty: the term's name; a TERMS name or a dotted path (terms/registry.py)
    params: dict[str, Any] = field(default_factory=dict)


@dataclass
class CurriculumCfg:
    """Env-side terrain settings (the terrain itself is `terrain`)."""

    max_init_level: int = 4  # envs start on a random level in [0, max_init_level]
    move_up_fraction: float = 0.5  # of a tile walked: up a level
    move_down_fraction: float = 0.5  # of the commanded distance not reached: down a level
    random_tile_at_reset: bool = False  # seed 001: a fresh random tile every episode, no curriculum
    spawn_jitter_m: float = 0.3  # uniform xy offset around the tile origin, inside its flat patch
    out_of_terrain_margin_m: float = 1.0  # the out_of_terrain termination fires this close to the edge
    demote_on_fall_only: list[str] = field(default_factory=list)  # tile types: halting short is no demotion
    terms: dict[str, CurriculumTermCfg] = field(default_factory=dict)  # a config's own curriculum terms


def validate(cu: CurriculumCfg, key: str = "curriculum") -> None:
    check_positive(f"{key}.max_init_level", cu.max_init_level, allow_zero=True)
    check_positive(f"{key}.move_up_fraction", cu.move_up_fraction)
    check_fraction(f"{key}.move_up_fraction", cu.move_up_fraction)
    check_fraction(f"{key}.move_down_fraction", cu.move_down_fraction)
    check_positive(f"{key}.spawn_jitter_m", cu.spawn_jitter_m, allow_zero=True)
    check_positive(f"{key}.out_of_terrain_margin_m", cu.out_of_terrain_margin_m, allow_zero=True)
    for name in cu.demote_on_fall_only:
        registry.check_terrain_type(f"{key}.demote_on_fall_only", name)
    registry.check_terms(f"{key}.terms", cu.terms, TERMS)


class CurriculumManager(TermManager):
    """Resets the curriculum terms for the episodes that end and logs each term's mean level."""

    def __init__(self, terms_cfg: dict[str, CurriculumTermCfg], env):
        super().__init__(TERMS, "curriculum.terms")
        self.terms = [(name, *self.build_term(env, name, c)) for name, c in terms_cfg.items()]

    def log(self, env) -> dict:
        return {f"Curriculum/{name}": float(func(env, **params).float().mean()) for name, func, params in self.terms}


class TerrainCurriculum:
    def __init__(self, grid, cfg: CurriculumCfg, *, num_envs: int, gen: torch.Generator):
        self.grid, self.cfg, self.gen = grid, cfg, gen
        self.num_rows, self.num_cols = grid.num_rows, grid.num_cols
        self.origins_w = torch.as_tensor(grid.origins_w, dtype=torch.float32)  # (R, C, 3)
        self.types = list(grid.tile_types)
        top = min(cfg.max_init_level, self.num_rows - 1)
        self.level = torch.randint(0, top + 1, (num_envs,), generator=gen)
        self.col = torch.arange(num_envs) % self.num_cols
        self.enabled = bool(grid.cfg.curriculum)
        self.fall_only_col = self.columns_of(cfg.demote_on_fall_only)

    def columns_of(self, tile_types) -> torch.Tensor:
        """(C,) bool: the grid's columns whose tile type is one of tile_types."""
        return torch.tensor([t in tile_types for t in self.types], dtype=torch.bool)

    def origin(self, ids: torch.Tensor) -> torch.Tensor:
        """(n, 3) spawn points: the tile's origin plus a small jitter inside its flat patch."""
        o = self.origins_w[self.level[ids], self.col[ids]].clone()
        j = self.cfg.spawn_jitter_m
        o[:, :2] += j * (2 * torch.rand(len(ids), 2, generator=self.gen) - 1)
        return o

    def update(
        self, ids: torch.Tensor, distance_m: torch.Tensor, commanded_distance_m: torch.Tensor, *, fell: torch.Tensor
    ) -> None:
        """Move the envs being reset between levels, from how far they walked this episode; fell (len(ids),):
        the episode ended in a termination (not a time-out)."""
        if len(ids) == 0:
            return
        if self.cfg.random_tile_at_reset:
            self.level[ids] = torch.randint(0, self.num_rows, (len(ids),), generator=self.gen)
            self.col[ids] = torch.randint(0, self.num_cols, (len(ids),), generator=self.gen)
            return
        if not self.enabled:
            return
        up = distance_m > self.cfg.move_up_fraction * self.grid.tile_size_m
        down = (distance_m < self.cfg.move_down_fraction * commanded_distance_m) & ~up
        down &= fell | ~self.fall_only_col[self.col[ids]]
        lvl = self.level[ids] + up.long() - down.long()
        past_top = lvl >= self.num_rows
        lvl[past_top] = torch.randint(0, self.num_rows, (int(past_top.sum()),), generator=self.gen)
        self.level[ids] = lvl.clamp(min=0)

    def mean_level_by_type(self) -> dict:
        out = {}
        for t in dict.fromkeys(self.types):
            cols = [c for c, name in enumerate(self.types) if name == t]
            mask = torch.isin(self.col, torch.tensor(cols))
            if mask.any():
                out[t] = self.level[mask].float().mean().item()
        return out

    def state_dict(self) -> dict:
        return {"level": self.level.clone(), "col": self.col.clone()}

    def load_state_dict(self, s: dict) -> None:
        if s["level"].shape == self.level.shape:
            self.level[:] = s["level"]
            self.col[:] = s["col"]
