import numpy as np
import pytest

from terrains import TerrainGrid, ray_heights
from terrains.types import _stairs_layout, resolve_params

from terrain_testutils import compile_grid, small_cfg


@pytest.fixture(scope="module", params=["pyramid_stairs", "pyramid_stairs_inverted"])
def stairs(request):
    t = request.param
    cfg = small_cfg(t, rows=3, params={t: dict(step_height_min_m=0.05, step_height_max_m=0.2,
                                              step_width_m=0.3, platform_size_m=1.5)})
    grid = TerrainGrid(cfg)
    model, data = compile_grid(grid)
    return t, cfg, grid, model, data


def _line(grid, row, n=4001):
    """Line from the tile's -x edge to its centre, along y = tile centre + 0.2137 m.

    (Not exactly on a heightfield grid line: MuJoCo's vertical ray misses hfield
    triangles when it runs exactly along a vertex row and reports the hfield's
    bottom (elevation 0) instead -- see docs/terrains.md.)"""
    L = grid.tile_size_m
    x = np.linspace(row * L + 0.01, row * L + L / 2, n)  # 1 mm spacing
    y = np.full_like(x, 0.5 * L + 0.2137)
    return x, y


@pytest.mark.parametrize("row", [1, 2])
@pytest.mark.parametrize("source", ["height_at", "mj_ray"])
def test_riser_heights_and_vertical(stairs, row, source):
    t, cfg, grid, model, data = stairs
    d = grid.levels[row]
    h = 0.05 + (0.2 - 0.05) * d
    p = resolve_params(t, cfg.params[t], cfg)
    w, nsteps = _stairs_layout(p)
    x, y = _line(grid, row)
    if source == "height_at":
        z = grid.height_at(x, y)
    else:
        z, _ = ray_heights(model, data, x_w=x, y_w=y)
    assert np.all(np.isfinite(z))
    sign = 1.0 if t == "pyramid_stairs" else -1.0
    k = np.round(sign * z / h)
    # every sample sits exactly on a step level k*h -> no ramps anywhere
    np.testing.assert_allclose(z, sign * k * h, atol=1e-4)
    assert k.min() == 0 and k.max() == nsteps
    # each riser is exactly one step high and the change happens between two
    # neighbouring samples 1 mm apart (horizontal transition <= 1 cm)
    jumps = np.nonzero(np.diff(z))[0]
    assert len(jumps) == nsteps
    np.testing.assert_allclose(np.abs(np.diff(z)[jumps]), h, atol=1e-4)
    assert np.all(np.diff(x)[jumps] <= 0.01)
    # risers at the expected positions (tread width w from the tile edge)
    L = grid.tile_size_m
    expect = row * L + w * np.arange(1, nsteps + 1)
    np.testing.assert_allclose(x[jumps], expect, atol=2e-3)


def test_stairs_are_boxes_not_heightfield_ramps(stairs):
    t, cfg, grid, model, data = stairs
    # the heightfield alone never carries a step: it is flat (up) or a flat pit
    # hidden below the rings (down); a few dozen boxes per tile.
    per_tile = len(grid.boxes) / (grid.num_rows * grid.num_cols)
    assert 5 <= per_tile <= 60
    z_hf = grid.hfield_height_at(*_line(grid, 2))
    assert np.all(z_hf <= grid.height_at(*_line(grid, 2)) + 1e-9)


def test_spawn_on_top_platform(stairs):
    t, cfg, grid, model, data = stairs
    o = grid.origins_w[2, 0]
    top = grid.height_at(o[0], o[1])
    lo, hi = grid.height_range
    assert top == pytest.approx(hi if t == "pyramid_stairs" else lo, abs=1e-9)
    assert o[2] == pytest.approx(top)
