"""height_at must match what MuJoCo's collision geometry reports (mj_ray)."""

import numpy as np
import pytest

from terrains import TERRAIN_TYPES, TerrainGrid, ray_heights
from terrain_testutils import compile_grid, near_box_edges, small_cfg

N_POINTS = 10_000


@pytest.mark.parametrize("name", sorted(TERRAIN_TYPES))
def test_height_at_matches_mj_ray(name):
    cfg = small_cfg(name, rows=2, cols=1, tile_size_m=4.0, border_m=0.5, seed=7)
    grid = TerrainGrid(cfg)
    model, data = compile_grid(grid)
    rng = np.random.default_rng(1)
    lo = np.array([grid.x0, grid.y0])
    xy = lo + rng.uniform(0, 1, size=(N_POINTS, 2)) * grid.size_m
    x, y = xy[:, 0], xy[:, 1]
    z_mj, geom = ray_heights(model, data, x_w=x, y_w=y)
    z = grid.height_at(x, y)
    keep = ~near_box_edges(grid, x, y, band=0.01)
    assert keep.mean() > 0.8
    assert np.all(np.isfinite(z_mj[keep]))
    err = np.abs(z_mj - z)[keep]
    assert err.max() <= 0.01, f"{name}: max |mj_ray - height_at| = {err.max():.4f} m"
    # in practice the agreement is exact up to float32 hfield storage
    assert np.percentile(err, 99) < 1e-4
    if len(grid.boxes):
        assert np.any(geom > 0), "rays should hit box geoms too"


def test_plane_kind_matches():
    from terrains import TerrainConfig

    grid = TerrainGrid(TerrainConfig(kind="plane", num_rows=2, num_cols=2))
    model, data = compile_grid(grid)
    assert model.ngeom == 1
    x = np.random.default_rng(0).uniform(0, 16, 100)
    z, _ = ray_heights(model, data, x_w=x, y_w=x[::-1])
    np.testing.assert_allclose(z, 0.0, atol=1e-9)
    np.testing.assert_array_equal(grid.height_at(x, x), 0.0)


def test_batch_ray_equals_mj_ray_loop():

    grid = TerrainGrid(small_cfg({"pyramid_stairs": 1, "fractal": 1}, rows=1, tile_size_m=4.0))
    model, data = compile_grid(grid)
    rng = np.random.default_rng(2)
    x, y = rng.uniform(0, 4, 300), rng.uniform(0, 8, 300)
    zb, gb = ray_heights(model, data, x_w=x, y_w=y)
    zl, gl = ray_heights(model, data, x_w=x, y_w=y, geomgroup=np.ones(6, np.uint8))  # forces mj_ray loop
    np.testing.assert_allclose(zb, zl, atol=1e-9)
    np.testing.assert_array_equal(gb, gl)
