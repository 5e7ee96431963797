"""Property-based: random parameters never crash, never give NaN, and stay within
the bounds each type declares for its parameters."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from terrains import TERRAIN_TYPES, TerrainConfig, resolve_params

CFG = TerrainConfig(tile_size_m=4.0, border_m=0.0)
SETTINGS = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])

pos = lambda lo, hi: st.floats(lo, hi, allow_nan=False, allow_infinity=False)


def run(name, d, seed, over):
    """The strategies below draw valid parameters only, so every example builds a tile and checks it
    (invalid ones: test_invalid_parameters_are_refused_naming_the_type)."""
    TerrainConfig(tile_size_m=4.0, border_m=0.0, params={name: over}).validate()
    p = resolve_params(name, over, CFG)
    g = TERRAIN_TYPES[name].fn(d, np.random.default_rng(seed), p)
    n = int(round(4.0 / 0.1))
    assert g.heightmap.shape == (n + 1, n + 1)
    assert np.all(np.isfinite(g.heightmap)) and np.all(np.isfinite(g.boxes))
    lo, hi = g.bounds
    assert lo <= hi
    assert g.heightmap.min() >= lo - 1e-9 and g.heightmap.max() <= hi + 1e-9
    if len(g.boxes):
        tops = g.boxes[:, 2] + g.boxes[:, 5]
        assert tops.min() >= lo - 1e-9 and tops.max() <= hi + 1e-9
        assert np.all(g.boxes[:, 3:] >= 0)
        assert np.all(g.boxes[:, 0] - g.boxes[:, 3] >= -1e-9)
        assert np.all(g.boxes[:, 0] + g.boxes[:, 3] <= 4.0 + 1e-9)
    return g, p


common = dict(d=pos(0, 1), seed=st.integers(0, 2**31))


@SETTINGS
@given(**common, amp=pos(0, 0.5), freq=pos(0.5, 30), oct=st.integers(1, 5), gain=pos(0, 1),
       lac=pos(1, 3))
def test_fractal(d, seed, amp, freq, oct, gain, lac):
    g, _ = run("fractal", d, seed, dict(amplitude_m=amp, frequency=freq, octaves=oct, gain=gain, lacunarity=lac))
    assert np.abs(g.heightmap).max() <= amp * d + 1e-12


@SETTINGS
@given(**common, h=pos(0, 0.3), step=pos(0.001, 0.05), cell=pos(0.1, 1.0))
def test_random_uniform(d, seed, h, step, cell):
    run("random_uniform", d, seed, dict(height_min_m=0.0, height_max_m=h, height_step_m=step, cell_m=cell))


@SETTINGS
@given(**common, kind=st.sampled_from(["pyramid_stairs", "pyramid_stairs_inverted"]),
       hmin=pos(0, 0.2), extra=pos(0, 0.2), w=pos(0.05, 0.8), plat=pos(0, 2.0))  # plat + 2 w < the 4 m tile
def test_stairs(d, seed, kind, hmin, extra, w, plat):
    run(kind, d, seed, dict(step_height_min_m=hmin, step_height_max_m=hmin + extra, step_width_m=w,
                            platform_size_m=plat))


@SETTINGS
@given(**common, kind=st.sampled_from(["pyramid_slope", "pyramid_slope_inverted"]),
       smax=pos(0, 1.0), plat=pos(0, 3.8))  # smaller than the 4 m tile, snapped to its 0.1 m grid
def test_slopes(d, seed, kind, smax, plat):
    run(kind, d, seed, dict(slope_min=0.0, slope_max=smax, platform_size_m=plat))


@SETTINGS
@given(**common, nb=st.integers(0, 40), smin=pos(0.05, 1.0), extra=pos(0, 1.0), hmax=pos(0.02, 0.5))
def test_blocks(d, seed, nb, smin, extra, hmax):
    run("discrete_blocks", d, seed, dict(num_blocks=nb, block_size_min_m=smin, block_size_max_m=smin + extra,
                                         block_height_min_m=0.02, block_height_max_m=hmax))


@pytest.mark.parametrize("name,over", [
    ("pyramid_stairs", {"step_height_min_m": -0.05}),
    ("pyramid_stairs", {"step_height_min_m": 0.2, "step_height_max_m": 0.1}),
    ("discrete_blocks", {"block_size_min_m": 1.0, "block_size_max_m": 0.5}),
    ("discrete_blocks", {"block_height_min_m": 0.1, "block_height_max_m": 0.05}),
])
def test_invalid_parameters_are_refused_naming_the_type(name, over):
    with pytest.raises(ValueError, match=rf"params\.{name}"):
        TerrainConfig(tile_size_m=4.0, border_m=0.0, params={name: over}).validate()
