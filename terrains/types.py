"""Terrain tile types.

Every type is ONE pure function ``fn(difficulty, rng, params) -> TileGeometry``
registered by name with :func:`register_terrain`. ``params`` is a plain dict:
the type's defaults, overridden by ``TerrainConfig.params[name]``, plus the
common keys ``tile_size_m``, ``horizontal_scale_m``, ``box_resolution_m`` and
``spawn_patch_m``.

Tile-local frame: origin at the tile's min (x, y) corner, z = 0 is the nominal
ground level; heightmap vertex ``[iy, ix]`` sits at ``(ix*hs, iy*hs)``.

Long: every built-in terrain type is here, one short function each, so that a reader finds any type (and
its defaults) in one file; a new type is one more function and a register_terrain call.
"""

from __future__ import annotations

import importlib
import math
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

COMMON_KEYS = ("tile_size_m", "horizontal_scale_m", "box_resolution_m", "spawn_patch_m")


@dataclass
class TileGeometry:
    """Geometry of one tile in tile-local coordinates.

    heightmap: (n+1, n+1) float64 vertex heights [iy, ix] (metres), n = tile_size/hs.
    boxes:     (k, 6) float64 rows ``[cx, cy, cz, hx, hy, hz]`` (centre, half-sizes).
               Box edges lie on the ``box_resolution_m`` grid; wherever a box is,
               the heightmap below it is <= the box top, so the true surface is
               ``max(heightfield, box tops)``.
    bounds:    declared (min, max) surface height the type promises for its params.
    """

    heightmap: np.ndarray
    boxes: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    bounds: tuple[float, float] = (0.0, 0.0)


@dataclass
class TerrainType:
    name: str
    fn: Callable[[float, np.random.Generator, dict], TileGeometry]
    defaults: dict[str, Any]
    presets: dict[str, dict[str, Any]]
    check: Callable[[dict], str | None] | None = None


TERRAIN_TYPES: dict[str, TerrainType] = {}


def register_terrain(
    name: str,
    *,
    defaults: dict[str, Any] | None = None,
    presets: dict[str, dict[str, Any]] | None = None,
    check: Callable[[dict], str | None] | None = None,
):
    """Decorator registering a tile function under ``name``.

    ``check(params) -> error message or None`` may add type-specific validation.
    """

    def deco(fn):
        TERRAIN_TYPES[name] = TerrainType(name, fn, dict(defaults or {}), dict(presets or {}), check)
        return fn

    return deco


def terrain_type(name: str) -> TerrainType:
    """A terrain type by its registered name, or by the dotted path of a ``register_terrain`` function
    (``my_pkg.my_terrains.waves`` or ``my_pkg.my_terrains:waves``): importing its module registers it.
    ``KeyError`` (one line) for anything else."""
    if name in TERRAIN_TYPES:
        return TERRAIN_TYPES[name]
    module, _, attr = name.replace(":", ".").rpartition(".")
    known = sorted(TERRAIN_TYPES)
    if not module:
        raise KeyError(
            f"unknown terrain type {name!r}; known: {', '.join(known)}, or a dotted path pkg.module.function"
        )
    try:
        fn = getattr(importlib.import_module(module), attr)
    except (ImportError, AttributeError) as e:
        raise KeyError(f"terrain type {name!r}: cannot import it ({e}); known: {', '.join(known)}") from None
    t = next((t for t in TERRAIN_TYPES.values() if t.fn is fn), None)
    if t is None:
        raise KeyError(f"terrain type {name!r} is not a function decorated with terrains.types.register_terrain")
    return t


# ---------------------------------------------------------------- params
def resolve_params(name: str, overrides: dict[str, Any] | None, cfg=None) -> dict[str, Any]:
    """Defaults <- preset <- overrides <- common keys from ``cfg``."""
    t = terrain_type(name)
    overrides = dict(overrides or {})
    p = dict(t.defaults)
    preset = overrides.pop("preset", None)
    if preset is not None:
        p.update(t.presets[preset])
    p.update(overrides)
    if cfg is not None:
        for k in COMMON_KEYS:
            p[k] = float(getattr(cfg, k))
    return p


MAX_COUNT = 100_000  # blocks, stones, ... per tile


def validate_type_params(name: str, overrides: dict[str, Any], cfg) -> None:
    """One-line ValueError naming ``params.<type>.<key>``."""
    t = terrain_type(name)

    def bad(key, msg):
        raise ValueError(f"terrain config: params.{name}.{key}: {msg}")

    if "preset" in overrides and (not isinstance(overrides["preset"], str) or overrides["preset"] not in t.presets):
        bad("preset", f"unknown preset {overrides['preset']!r}; allowed: {sorted(t.presets)}")
    for k in overrides:
        if k != "preset" and k not in t.defaults:
            bad(k, f"unknown parameter; allowed: {sorted(t.defaults) + (['preset'] if t.presets else [])}")
    p = resolve_params(name, overrides, cfg)
    for k in t.defaults:  # every value a number first: the min/max rule below compares two of them
        v = p[k]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            bad(k, f"got {v!r}; must be a finite number")
        if v < 0:
            bad(k, f"got {v!r}; must be >= 0")
        if isinstance(t.defaults[k], int) and not (float(v).is_integer() and v <= MAX_COUNT):  # a count
            bad(k, f"got {v!r}; must be an integer in [0, {MAX_COUNT}]")
    for k in t.defaults:
        v = p[k]
        if "_min" in k:
            for k_max in (k.replace("_min", "_max", 1), k.replace("_min", "", 1)):
                if k_max in p and k_max != k:
                    if p[k_max] < v:
                        bad(k, f"{v!r} > {k_max}={p[k_max]!r}; min must be <= max")
                    break
    if t.check is not None:
        err = t.check(p)
        if err:
            key, _, msg = err.partition(":")
            bad(key.strip(), msg.strip())


# ---------------------------------------------------------------- helpers
def lerp(lo: float, hi: float, d: float) -> float:
    return lo + (hi - lo) * d


def tile_shape(params) -> int:
    return int(round(params["tile_size_m"] / params["horizontal_scale_m"]))


def centred_coords(params) -> tuple[np.ndarray, np.ndarray]:
    """Vertex coordinates (dx, dy) relative to the tile centre, shape (n+1, n+1)."""
    n = tile_shape(params)
    hs = params["horizontal_scale_m"]
    c = (np.arange(n + 1) * hs) - params["tile_size_m"] / 2
    dx, dy = np.meshgrid(c, c)  # [iy, ix]
    return dx, dy


def spawn_mask(params, margin_m: float = 0.0) -> np.ndarray:
    """Vertices inside the (square) spawn patch (+margin) at the tile centre."""
    dx, dy = centred_coords(params)
    half = params["spawn_patch_m"] / 2 + margin_m + 1e-9
    return (np.abs(dx) <= half) & (np.abs(dy) <= half)


def snap(v, res):
    return np.round(np.asarray(v, dtype=float) / res) * res


def box_rows(*, x0, x1, y0, y1, z0, z1) -> np.ndarray:
    """Boxes from extents (arrays broadcast) -> (k, 6) [cx, cy, cz, hx, hy, hz]."""
    x0, x1, y0, y1, z0, z1 = np.broadcast_arrays(
        *(np.atleast_1d(np.asarray(a, float)) for a in (x0, x1, y0, y1, z0, z1))
    )
    return np.stack([(x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2, (x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2], axis=-1)


def _check_difficulty(d: float) -> float:
    d = float(d)
    if not (0.0 <= d <= 1.0):
        raise ValueError(f"terrain: difficulty {d!r} outside [0, 1]")
    return d


# ================================================================ types
@register_terrain("flat")
def flat(difficulty, rng, params) -> TileGeometry:
    n = tile_shape(params)
    return TileGeometry(np.zeros((n + 1, n + 1)), bounds=(0.0, 0.0))


def _value_noise(dx, dy, *, freq_per_tile, tile, rng) -> np.ndarray:
    """Smooth value noise in [-1, 1]; ``freq_per_tile`` lattice cells per tile side."""
    f = freq_per_tile / tile  # cells per metre
    m = int(math.ceil(freq_per_tile)) + 3
    lat = rng.uniform(-1.0, 1.0, size=(m, m))
    ox, oy = rng.uniform(0.0, 1.0, size=2)
    fx = (dx + tile / 2) * f + ox
    fy = (dy + tile / 2) * f + oy
    ix = np.floor(fx).astype(int)
    iy = np.floor(fy).astype(int)
    tx = fx - ix
    ty = fy - iy
    sx = tx * tx * tx * (tx * (tx * 6 - 15) + 10)  # quintic fade
    sy = ty * ty * ty * (ty * (ty * 6 - 15) + 10)
    ix = np.clip(ix, 0, m - 2)
    iy = np.clip(iy, 0, m - 2)
    a = lat[iy, ix] + sx * (lat[iy, ix + 1] - lat[iy, ix])
    b = lat[iy + 1, ix] + sx * (lat[iy + 1, ix + 1] - lat[iy + 1, ix])
    return a + sy * (b - a)


def _check_fractal(p):
    if int(p["octaves"]) != p["octaves"] or p["octaves"] < 1:
        return f"octaves: got {p['octaves']!r}; must be an integer >= 1"
    if p["frequency"] <= 0:
        return "frequency: must be > 0"
    if p["lacunarity"] < 1:
        return "lacunarity: must be >= 1"
    return None


@register_terrain(
    "fractal",
    defaults=dict(
        octaves=2, amplitude_min_m=0.0, amplitude_m=0.02, frequency=10.0, gain=0.25, lacunarity=2.0, blend_m=0.5
    ),
    # seed001 section 4.4: 2 octaves, 0.02 m amplitude, frequency 10, gain 0.25, lacunarity 2.
    presets={"seed001": dict(octaves=2, amplitude_m=0.02, frequency=10.0, gain=0.25, lacunarity=2.0)},
    check=_check_fractal,
)
def fractal(difficulty, rng, params) -> TileGeometry:
    """Fractal (fBm) value noise.

    h = A(d) * sum_o gain^o * noise(frequency * lacunarity^o) / sum_o gain^o, so
    |h| <= A(d) = lerp(amplitude_min_m, amplitude_m, d). ``frequency`` is in noise
    lattice cells per tile side. The spawn patch is flat; heights blend in over blend_m.
    """
    d = _check_difficulty(difficulty)
    dx, dy = centred_coords(params)
    tile = params["tile_size_m"]
    amp = lerp(params["amplitude_min_m"], params["amplitude_m"], d)
    h = np.zeros_like(dx)
    wsum = 0.0
    for o in range(int(params["octaves"])):
        w = params["gain"] ** o
        h += w * _value_noise(dx, dy, freq_per_tile=params["frequency"] * params["lacunarity"] ** o, tile=tile, rng=rng)
        wsum += w
    h *= amp / max(wsum, 1e-12)
    # Flat spawn patch, smoothly blended (multiplying by a [0,1] mask keeps |h| <= amp).
    half = params["spawn_patch_m"] / 2
    r = np.maximum(np.abs(dx), np.abs(dy)) - half
    blend = max(params["blend_m"], 1e-9)
    t = np.clip(r / blend, 0.0, 1.0)
    h *= t * t * (3 - 2 * t)
    return TileGeometry(h, bounds=(-amp, amp))


def _check_uniform(p):
    if p["height_step_m"] <= 0:
        return "height_step_m: must be > 0"
    if p["cell_m"] < p["horizontal_scale_m"] - 1e-9:
        return f"cell_m: must be >= horizontal_scale_m={p['horizontal_scale_m']}"
    return None


@register_terrain(
    "random_uniform",
    defaults=dict(height_min_m=0.02, height_max_m=0.08, height_step_m=0.005, cell_m=0.2),
    check=_check_uniform,
)
def random_uniform(difficulty, rng, params) -> TileGeometry:
    """Uniform noise in [-h, h] quantised to height_step_m, sampled every cell_m
    and bilinearly interpolated onto the heightfield; h = lerp(height_min_m, height_max_m, d)."""
    d = _check_difficulty(difficulty)
    h = lerp(params["height_min_m"], params["height_max_m"], d)
    step = params["height_step_m"]
    dx, dy = centred_coords(params)
    tile = params["tile_size_m"]
    cell = params["cell_m"]
    m = int(math.ceil(tile / cell)) + 1
    k = int(math.floor(h / step + 1e-9))
    levels = np.arange(-k, k + 1) * step
    coarse = rng.choice(levels, size=(m + 1, m + 1))
    gx = (dx + tile / 2) / cell
    gy = (dy + tile / 2) / cell
    ix = np.clip(np.floor(gx).astype(int), 0, m - 1)
    iy = np.clip(np.floor(gy).astype(int), 0, m - 1)
    tx = gx - ix
    ty = gy - iy
    a = coarse[iy, ix] * (1 - tx) + coarse[iy, ix + 1] * tx
    b = coarse[iy + 1, ix] * (1 - tx) + coarse[iy + 1, ix + 1] * tx
    z = a * (1 - ty) + b * ty
    z[spawn_mask(params)] = 0.0
    return TileGeometry(z, bounds=(-h, h))


def _check_slope(p):
    if p["platform_size_m"] > p["tile_size_m"] - 2 * p["horizontal_scale_m"]:
        return "platform_size_m: must be smaller than the tile"
    return None


def _pyramid_slope(difficulty, params, sign) -> TileGeometry:
    d = _check_difficulty(difficulty)
    s = lerp(params["slope_min"], params["slope_max"], d)
    dx, dy = centred_coords(params)
    half_tile = params["tile_size_m"] / 2
    half_plat = max(params["platform_size_m"], params["spawn_patch_m"]) / 2
    r = np.maximum(np.abs(dx), np.abs(dy))
    z = sign * s * (half_tile - np.maximum(r, half_plat))
    top = s * (half_tile - half_plat)
    return TileGeometry(z, bounds=(min(0.0, sign * top), max(0.0, sign * top)))


_SLOPE_DEFAULTS = dict(slope_min=0.0, slope_max=0.4, platform_size_m=2.0)


@register_terrain("pyramid_slope", defaults=_SLOPE_DEFAULTS, check=_check_slope)
def pyramid_slope(difficulty, rng, params) -> TileGeometry:
    """Square pyramid rising (rise/run = lerp(slope_min, slope_max, d)) to a flat top platform."""
    return _pyramid_slope(difficulty, params, +1.0)


@register_terrain("pyramid_slope_inverted", defaults=_SLOPE_DEFAULTS, check=_check_slope)
def pyramid_slope_inverted(difficulty, rng, params) -> TileGeometry:
    """Inverted pyramid: slopes down to a flat bottom platform."""
    return _pyramid_slope(difficulty, params, -1.0)


_STAIRS_DEFAULTS = dict(step_height_min_m=0.05, step_height_max_m=0.23, step_width_m=0.3, platform_size_m=1.5)


def _check_stairs(p):
    if p["step_width_m"] <= 0:
        return "step_width_m: must be > 0"
    if _stairs_layout(p)[1] < 1:
        return "platform_size_m: no room for a single step; reduce platform_size_m or step_width_m"
    return None


def _stairs_layout(p):
    """(snapped tread width w, number of steps n)."""
    res = p["box_resolution_m"]
    hs = p["horizontal_scale_m"]
    # Treads >= 2 cells so the heightfield ramp under inverted stairs is hidden under the rim box.
    w = max(float(snap(p["step_width_m"], res)), res, math.ceil(2 * hs / res - 1e-9) * res)
    half_tile = p["tile_size_m"] / 2
    half_plat = max(p["platform_size_m"], p["spawn_patch_m"]) / 2
    n = int(math.floor((half_tile - half_plat) / w + 1e-9))
    return w, n


@register_terrain("pyramid_stairs", defaults=_STAIRS_DEFAULTS, check=_check_stairs)
def pyramid_stairs(difficulty, rng, params) -> TileGeometry:
    """Stairs up to a central platform, one stacked square slab (box) per step, so
    risers are exactly vertical. Heightfield underneath is 0.

    Step k (1..n) is the square |dx|,|dy| <= L/2 - k*w with top k*h,
    h = lerp(step_height_min_m, step_height_max_m, d), w = step_width_m snapped to box_resolution_m.
    """
    d = _check_difficulty(difficulty)
    h = lerp(params["step_height_min_m"], params["step_height_max_m"], d)
    w, n = _stairs_layout(params)
    L = params["tile_size_m"]
    k = np.arange(1, n + 1)
    e = L / 2 - k * w
    boxes = box_rows(x0=L / 2 - e, x1=L / 2 + e, y0=L / 2 - e, y1=L / 2 + e, z0=0.0, z1=k * h)
    nn = tile_shape(params)
    return TileGeometry(np.zeros((nn + 1, nn + 1)), boxes, bounds=(0.0, n * h))


def _ring_boxes(c: float, outer: float, inner: float, *, z0: float, z1: float) -> np.ndarray:
    """4 boxes filling the square ring inner < max(|x - c|, |y - c|) <= outer (inner 0: one box)."""
    if inner <= 0:
        return box_rows(x0=c - outer, x1=c + outer, y0=c - outer, y1=c + outer, z0=z0, z1=z1)
    return box_rows(
        x0=[c - outer, c - outer, c - outer, c + inner],
        x1=[c + outer, c + outer, c - inner, c + outer],
        y0=[c - outer, c + inner, c - inner, c - inner],
        y1=[c - inner, c + outer, c + inner, c + inner],
        z0=z0,
        z1=z1,
    )


@register_terrain("pyramid_stairs_inverted", defaults=_STAIRS_DEFAULTS, check=_check_stairs)
def pyramid_stairs_inverted(difficulty, rng, params) -> TileGeometry:
    """Stairs down into a central pit. Ring k (0..n-1) between squares of half-size
    L/2 - (k+1)*w and L/2 - k*w has top -k*h (4 boxes per ring); the pit floor
    (-n*h) is heightfield. The heightfield ramp from the tile edge (0) to the pit
    is hidden under ring 0 (top 0)."""
    d = _check_difficulty(difficulty)
    h = lerp(params["step_height_min_m"], params["step_height_max_m"], d)
    w, n = _stairs_layout(params)
    L = params["tile_size_m"]
    hs = params["horizontal_scale_m"]
    c = L / 2
    bottom = -n * h
    rows = [_ring_boxes(c, c - k * w, c - (k + 1) * w, z0=bottom, z1=-k * h) for k in range(n)]
    boxes = np.concatenate(rows) if rows else np.zeros((0, 6))
    dx, dy = centred_coords(params)
    r = np.maximum(np.abs(dx), np.abs(dy))
    e1 = c - w
    a = math.ceil(e1 / hs - 1e-9) * hs  # first vertex ring at/after the ring-1 outer edge
    z = np.where(r <= a + 1e-9, bottom, 0.0)
    return TileGeometry(z, boxes, bounds=(bottom, 0.0))


def _check_blocks(p):
    if int(p["num_blocks"]) != p["num_blocks"]:
        return "num_blocks: must be an integer"
    if p["block_size_min_m"] <= 0:
        return "block_size_min_m: must be > 0"
    if p["block_size_max_m"] > p["tile_size_m"] / 2:
        return "block_size_max_m: must be <= tile_size_m/2"
    return None


@register_terrain(
    "discrete_blocks",
    defaults=dict(
        num_blocks=20,
        block_size_min_m=0.4,
        block_size_max_m=1.5,
        block_height_min_m=0.05,
        block_height_max_m=0.2,
        spawn_margin_m=0.2,
    ),
    check=_check_blocks,
)
def discrete_blocks(difficulty, rng, params) -> TileGeometry:
    """Random axis-aligned rectangular blocks (boxes, vertical sides) standing on flat
    ground. Heights ~ U(block_height_min_m, lerp(block_height_min_m, block_height_max_m, d)),
    sides ~ U(block_size_min_m, block_size_max_m); none overlaps the spawn patch."""
    d = _check_difficulty(difficulty)
    L = params["tile_size_m"]
    res = params["box_resolution_m"]
    hmin = params["block_height_min_m"]
    hmax = lerp(hmin, params["block_height_max_m"], d)
    nb = int(params["num_blocks"])
    keep = params["spawn_patch_m"] / 2 + params["spawn_margin_m"]
    c = L / 2
    out = []
    tries = 0
    while len(out) < nb and tries < 20 * max(nb, 1):
        tries += 1
        sx, sy = rng.uniform(params["block_size_min_m"], params["block_size_max_m"], size=2)
        sx = max(float(snap(sx, res)), res)
        sy = max(float(snap(sy, res)), res)
        x0 = float(snap(rng.uniform(0.0, L - sx), res))
        y0 = float(snap(rng.uniform(0.0, L - sy), res))
        x1, y1 = min(x0 + sx, L), min(y0 + sy, L)
        # reject blocks touching the spawn keep-out square
        if x0 < c + keep and x1 > c - keep and y0 < c + keep and y1 > c - keep:
            continue
        top = float(rng.uniform(hmin, hmax)) if hmax > hmin else hmin
        out.append((x0, x1, y0, y1, top))
    n = tile_shape(params)
    if out:
        a = np.array(out)
        boxes = box_rows(x0=a[:, 0], x1=a[:, 1], y0=a[:, 2], y1=a[:, 3], z0=0.0, z1=a[:, 4])
    else:
        boxes = np.zeros((0, 6))
    return TileGeometry(np.zeros((n + 1, n + 1)), boxes, bounds=(0.0, hmax))


def _check_depth_start(p):
    if not 0 < p["depth_start_fraction"] <= 1:
        return f"depth_start_fraction: got {p['depth_start_fraction']!r}; must be in (0, 1]"
    return None


def pit_depth_m(p, d: float) -> float:
    """A pit's depth at difficulty d: depth_m, or with depth_start_fraction f < 1 a pit that deepens from f * depth_m
    at d = 0 to depth_m at d = 1, so that on the first rows a foot that drops in stumbles instead of falling."""
    return p["depth_m"] * lerp(p["depth_start_fraction"], 1.0, d)


def _check_gaps(p):
    if p["ring_width_m"] <= 0 or p["depth_m"] <= 0:
        return "ring_width_m: ring_width_m and depth_m must be > 0"
    return _check_depth_start(p)


def gaps_layout(p, d: float) -> tuple[float, list[tuple[float, float]]]:
    """(gap width g, platform rings as (inner, outer) half-sizes from the tile centre). The centre platform is
    (0, platform half-size); then a gap of g and a ring_width_m platform, repeated; the last ring reaches the
    tile edge. Widths snap to box_resolution_m."""
    res, c = p["box_resolution_m"], p["tile_size_m"] / 2
    g = max(float(snap(lerp(p["gap_min_m"], p["gap_max_m"], d), res)), 0.0)
    w = max(float(snap(p["ring_width_m"], res)), res)
    plat = min(float(snap(max(p["platform_size_m"], p["spawn_patch_m"]) / 2, res)), c)
    rings = [(0.0, plat)]
    while rings[-1][1] + g < c - 1e-9:
        inner = rings[-1][1] + g
        outer = inner + w if inner + w + g + res < c else c  # no sliver of ground before the edge
        rings.append((inner, min(outer, c)))
    return g, rings


@register_terrain(
    "gaps",
    defaults=dict(
        gap_min_m=0.05, gap_max_m=0.5, ring_width_m=1.0, depth_m=1.0, depth_start_fraction=1.0, platform_size_m=1.5
    ),
    check=_check_gaps,
)
def gaps(difficulty, rng, params) -> TileGeometry:
    """Platforms at z = 0 separated by pits (legged_gym's gap terrain, repeated): a centre platform, then square
    rings of ring_width_m, each beyond a gap of width g = lerp(gap_min_m, gap_max_m, d) and depth pit_depth_m(d); the
    last ring reaches the tile edge. Platforms are boxes (vertical pit walls); the pit floor is heightfield."""
    d = _check_difficulty(difficulty)
    g, rings = gaps_layout(params, d)
    c, depth = params["tile_size_m"] / 2, pit_depth_m(params, d)
    boxes = np.concatenate([_ring_boxes(c, outer, inner, z0=-depth, z1=0.0) for inner, outer in rings])
    dx, dy = centred_coords(params)
    r = np.maximum(np.abs(dx), np.abs(dy))
    z = np.full(dx.shape, -depth)
    if g > 0 and len(rings) > 1:  # the heightfield rises to 0 under the outermost ring (hidden by it)
        hs = params["horizontal_scale_m"]
        z[r >= math.ceil(rings[-1][0] / hs - 1e-9) * hs + hs - 1e-9] = 0.0
    else:
        z[:] = 0.0
    return TileGeometry(z, boxes, bounds=(-depth if g > 0 and len(rings) > 1 else 0.0, 0.0))


def _check_stones(p):
    if p["stone_size_min_m"] <= 0 or p["depth_m"] <= 0:
        return "stone_size_min_m: stone_size_min_m and depth_m must be > 0"
    if p["stone_size_max_m"] > p["tile_size_m"] / 2:
        return "stone_size_max_m: must be <= tile_size_m/2"
    return _check_depth_start(p)


def stones_layout(p, d: float) -> tuple[float, float]:
    """(stone side s, gap between stones g) at difficulty d: smaller stones further apart as d grows."""
    res = p["box_resolution_m"]
    s = max(float(snap(lerp(p["stone_size_max_m"], p["stone_size_min_m"], d), res)), res)
    g = max(float(snap(lerp(p["stone_gap_min_m"], p["stone_gap_max_m"], d), res)), 0.0)
    return s, g


def _stone_intervals(c: float, L: float, *, s: float, g: float, res: float) -> tuple[np.ndarray, np.ndarray]:
    """One axis of the stones' lattice: (starts, ends) of stones of side s, gaps g, one stone across the centre
    line c (edges on the box_resolution grid) and the outermost stones reaching the tile's edges 0 and L, so no pit
    on a line through the stones is wider than g (a lattice from the tile's corner left pits of up to a pitch at
    the platform and at the tile's edge)."""
    pitch = s + g
    first = c - float(snap(s / 2, res))
    k = np.arange(-math.ceil(first / pitch) - 1, math.ceil((L - first) / pitch) + 1)
    x0, x1 = np.clip(first + k * pitch, 0.0, L), np.clip(first + k * pitch + s, 0.0, L)
    keep = x1 - x0 > 1e-9
    x0, x1 = x0[keep], x1[keep]
    x0[0], x1[-1] = 0.0, L
    return x0, x1


@register_terrain(
    "stepping_stones",
    defaults=dict(
        stone_size_min_m=0.25,
        stone_size_max_m=0.8,
        stone_gap_min_m=0.05,
        stone_gap_max_m=0.3,
        stone_height_max_m=0.05,
        depth_m=1.0,
        depth_start_fraction=1.0,
        platform_size_m=1.5,
    ),
    check=_check_stones,
)
def stepping_stones(difficulty, rng, params) -> TileGeometry:
    """Square stones of side s on a lattice of pitch s + g over a pit of depth pit_depth_m(d) (legged_gym's stepping
    stones): s = lerp(stone_size_max_m, stone_size_min_m, d), g = lerp(stone_gap_min_m, stone_gap_max_m, d);
    each stone's top is U(-h, h) with h = d * stone_height_max_m; a flat centre platform at z = 0. The lattice
    is centred on the tile (``_stone_intervals``): a robot walking out from the platform meets pits of at most g."""
    d = _check_difficulty(difficulty)
    s, g = stones_layout(params, d)
    L, depth = params["tile_size_m"], pit_depth_m(params, d)
    res = params["box_resolution_m"]
    c = L / 2
    plat = min(float(snap(max(params["platform_size_m"], params["spawn_patch_m"]) / 2, res)), c)
    h = d * params["stone_height_max_m"]
    rows = [_ring_boxes(c, plat, 0.0, z0=-depth, z1=0.0)]
    a0, a1 = _stone_intervals(c, L, s=s, g=g, res=res)
    ix, iy = (i.ravel() for i in np.meshgrid(np.arange(len(a0)), np.arange(len(a0))))
    x0, x1, y0, y1 = a0[ix], a1[ix], a0[iy], a1[iy]
    lo, hi = c - plat - 1e-9, c + plat + 1e-9
    inside_platform = (x0 >= lo) & (x1 <= hi) & (y0 >= lo) & (y1 <= hi)
    x0, x1, y0, y1 = x0[~inside_platform], x1[~inside_platform], y0[~inside_platform], y1[~inside_platform]
    top = rng.uniform(-h, h, size=len(x0)) if h > 0 else np.zeros(len(x0))
    top[(x1 > lo) & (x0 < hi) & (y1 > lo) & (y0 < hi)] = 0.0  # stones reaching into the platform: flush with it
    rows.append(box_rows(x0=x0, x1=x1, y0=y0, y1=y1, z0=-depth, z1=top))
    n = tile_shape(params)
    return TileGeometry(np.full((n + 1, n + 1), -depth), np.concatenate(rows), bounds=(-depth, h))
