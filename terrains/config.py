"""Plain-dataclass configuration for the terrain package.

Only stdlib here (plus a lazy import of the type registry inside ``validate``)
so the config can be imported anywhere without pulling numpy/mujoco.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

MIN_CELL_M = 1e-3  # the finest heightfield spacing and box grid (1 mm)
KINDS = ("plane", "grid")


def _default_proportions() -> dict[str, float]:
    # legged_gym-style mixture: smooth/rough slopes, stairs up/down, obstacles.
    return {
        "pyramid_slope": 0.1,
        "pyramid_slope_inverted": 0.1,
        "random_uniform": 0.1,
        "fractal": 0.1,
        "pyramid_stairs": 0.2,
        "pyramid_stairs_inverted": 0.2,
        "discrete_blocks": 0.2,
    }


@dataclass
class TerrainConfig:
    """Terrain description.

    kind:               "plane" (infinite flat plane, no heightfield) or "grid"
                        (curriculum grid of tiles).
    num_rows:           difficulty levels (tiles along world x).
    num_cols:           tiles per level (along world y); columns are assigned
                        to terrain types by ``proportions``.
    tile_size_m:        side of one square tile (metres). Must be a multiple of
                        ``horizontal_scale_m`` and (halved) of ``box_resolution_m``.
    border_m:           flat border around the whole grid.
    horizontal_scale_m: heightfield vertex spacing.
    box_resolution_m:   grid on which box (stairs/blocks) edges are snapped; it
                        is also the resolution of the box-top lookup raster used
                        by ``TerrainGrid.height_at`` (exact, O(1) per point).
    spawn_patch_m:      side of the flat square spawn patch at each tile centre.
    proportions:        terrain type name -> relative proportion (>= 0; 0 leaves the type out, which is
                        how a preset merged over another drops one of its types).
    params:             terrain type name -> dict of parameter overrides (see
                        ``terrains.types.TERRAIN_TYPES[name].defaults``).
    seed:               master seed; the grid is a pure function of the config.
    curriculum:         True: row i has difficulty lerp(difficulty_range, i/(num_rows-1));
                        False: every tile gets a random difficulty in difficulty_range.
    difficulty_range:   [min, max] difficulty, both within [0, 1].
    hfield_base_m:      thickness of the MuJoCo heightfield base box below its lowest point.
    max_memory_gb:      refuse to build grids whose estimated arrays exceed this.
    """

    kind: str = "grid"
    num_rows: int = 10
    num_cols: int = 20
    tile_size_m: float = 8.0
    border_m: float = 4.0
    horizontal_scale_m: float = 0.1
    box_resolution_m: float = 0.05
    spawn_patch_m: float = 1.0
    proportions: dict[str, float] = field(default_factory=_default_proportions)
    params: dict[str, dict[str, Any]] = field(default_factory=dict)
    seed: int = 0
    curriculum: bool = True
    difficulty_range: list[float] = field(default_factory=lambda: [0.0, 1.0])
    hfield_base_m: float = 1.0
    max_memory_gb: float = 2.0

    # ------------------------------------------------------------------ io
    @classmethod
    def field_names(cls) -> list[str]:
        return [f.name for f in dataclasses.fields(cls)]

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "TerrainConfig":
        """Build from a plain mapping (e.g. a YAML file or an OmegaConf container)."""
        d = dict(d)
        unknown = sorted(set(d) - set(cls.field_names()))
        if unknown:
            raise ValueError(f"terrain config: unknown key(s) {unknown}; allowed: {cls.field_names()}")
        if "proportions" in d and d["proportions"] is not None:
            d["proportions"] = {str(k): v for k, v in dict(d["proportions"]).items()}
        if "params" in d and d["params"] is not None:
            d["params"] = {str(k): dict(v or {}) for k, v in dict(d["params"]).items()}
        if "difficulty_range" in d and d["difficulty_range"] is not None:
            d["difficulty_range"] = list(d["difficulty_range"])
        return cls(**d)

    @classmethod
    def from_yaml(cls, path: str) -> "TerrainConfig":
        import yaml  # optional dependency, only for the CLI / tests

        with open(path) as f:
            return cls.from_dict(yaml.safe_load(f) or {})

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    # ------------------------------------------------------------ derived
    @property
    def cells_per_tile(self) -> int:
        return int(round(self.tile_size_m / self.horizontal_scale_m))

    @property
    def border_cells(self) -> int:
        return int(round(self.border_m / self.horizontal_scale_m))

    def estimate_bytes(self) -> int:
        """Rough upper bound of the memory the built grid needs (before allocating)."""
        if self.kind == "plane":
            return 0
        ex = self.num_rows * self.tile_size_m + 2 * self.border_m
        ey = self.num_cols * self.tile_size_m + 2 * self.border_m
        nv = (ex / self.horizontal_scale_m + 1) * (ey / self.horizontal_scale_m + 1)
        nb = (ex / self.box_resolution_m) * (ey / self.box_resolution_m)
        # float64 heightmap + a few temporaries, float32 box-top raster.
        return int(nv * 8 * 3 + nb * 4)

    # ----------------------------------------------------------- validate
    def validate(self) -> "TerrainConfig":
        """Raise ``ValueError`` (one line, naming the key) on a bad config.

        Runs before anything is allocated or built.
        """
        from terrains.types import terrain_type, validate_type_params

        def bad(key: str, msg: str):
            raise ValueError(f"terrain config: {key}: {msg}")

        if self.kind not in KINDS:
            bad("kind", f"got {self.kind!r}; allowed: {list(KINDS)}")
        for key in ("num_rows", "num_cols"):
            v = getattr(self, key)
            if not isinstance(v, int) or isinstance(v, bool) or v < 1:
                bad(key, f"got {v!r}; must be an integer >= 1")
        for key in ("tile_size_m", "horizontal_scale_m", "box_resolution_m"):
            v = getattr(self, key)
            if not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
                bad(key, f"got {v!r}; must be a finite number > 0")
        for key in ("horizontal_scale_m", "box_resolution_m"):  # finer cells would not fit in any memory
            if getattr(self, key) < MIN_CELL_M:
                bad(key, f"got {getattr(self, key)!r}; must be >= {MIN_CELL_M} m")
        for key in ("border_m", "spawn_patch_m", "hfield_base_m"):
            v = getattr(self, key)
            if not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                bad(key, f"got {v!r}; must be a finite number >= 0")
        if self.hfield_base_m <= 0:
            bad("hfield_base_m", f"got {self.hfield_base_m!r}; must be > 0")
        if not isinstance(self.seed, int) or isinstance(self.seed, bool) or self.seed < 0:
            bad("seed", f"got {self.seed!r}; must be an integer >= 0")
        if not isinstance(self.curriculum, bool):
            bad("curriculum", f"got {self.curriculum!r}; must be true or false")
        if not (isinstance(self.max_memory_gb, (int, float)) and self.max_memory_gb > 0):
            bad("max_memory_gb", f"got {self.max_memory_gb!r}; must be > 0")

        def multiple(a: float, b: float) -> bool:
            q = a / b
            return abs(q - round(q)) < 1e-6

        if not multiple(self.tile_size_m, self.horizontal_scale_m):
            bad("tile_size_m", f"{self.tile_size_m} must be a multiple of horizontal_scale_m={self.horizontal_scale_m}")
        if not multiple(self.border_m, self.horizontal_scale_m):
            bad("border_m", f"{self.border_m} must be a multiple of horizontal_scale_m={self.horizontal_scale_m}")
        if not multiple(self.tile_size_m / 2, self.box_resolution_m):
            bad("box_resolution_m", f"{self.box_resolution_m} must divide tile_size_m/2={self.tile_size_m / 2}")
        if not multiple(self.border_m, self.box_resolution_m):
            bad("box_resolution_m", f"{self.box_resolution_m} must divide border_m={self.border_m}")
        if self.cells_per_tile < 4:
            bad("horizontal_scale_m", f"{self.horizontal_scale_m} gives < 4 cells per tile")
        if self.spawn_patch_m > self.tile_size_m / 2:
            bad("spawn_patch_m", f"{self.spawn_patch_m} must be <= tile_size_m/2={self.tile_size_m / 2}")

        dr = self.difficulty_range
        if (
            not isinstance(dr, (list, tuple))
            or len(dr) != 2
            or not all(isinstance(v, (int, float)) and 0.0 <= v <= 1.0 for v in dr)
            or dr[0] > dr[1]
        ):
            bad("difficulty_range", f"got {dr!r}; must be [min, max] with 0 <= min <= max <= 1")

        def check_type(key: str, name: str) -> None:
            try:
                terrain_type(name)
            except KeyError as e:
                bad(key, str(e.args[0]))

        for name in self.proportions if isinstance(self.proportions, dict) else ():  # a plane's too: a typo
            check_type(f"proportions.{name}", name)
        if self.kind == "grid":
            if not isinstance(self.proportions, dict) or not self.proportions:
                bad("proportions", "must be a non-empty mapping type->proportion")
            for name, p in self.proportions.items():
                if not isinstance(p, (int, float)) or not math.isfinite(p) or p < 0:
                    bad(f"proportions.{name}", f"got {p!r}; proportions must be >= 0 (0 leaves the type out)")
            if sum(self.proportions.values()) <= 0:
                bad("proportions", "all zero; give at least one type a proportion > 0")
        if not isinstance(self.params, dict):
            bad("params", "must be a mapping type -> {param: value}")
        for name, overrides in self.params.items():
            check_type(f"params.{name}", name)
            validate_type_params(name, overrides or {}, self)

        need = self.estimate_bytes()
        limit = self.max_memory_gb * 1e9
        if need > limit:
            bad(
                "num_rows/num_cols",
                f"grid needs ~{need / 1e9:.2f} GB (> max_memory_gb={self.max_memory_gb}); "
                "reduce num_rows, num_cols, tile_size_m or increase horizontal_scale_m",
            )
        return self
