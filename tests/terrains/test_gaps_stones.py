"""Gaps and stepping stones: pit widths, vertical walls, stone sizes and spacing, as the difficulty says."""
import numpy as np
import pytest

from terrains import TerrainGrid, ray_heights
from terrains.types import gaps_layout, resolve_params, stones_layout

from terrain_testutils import compile_grid, small_cfg


def _line_from_edge(grid, row, y_off=0.2137, n=8001):
    L = grid.tile_size_m
    x = np.linspace(row * L + 0.005, row * L + L / 2, n)  # 0.5 mm spacing, the -x edge to the centre
    return x, np.full_like(x, 0.5 * L + y_off)


@pytest.mark.parametrize("source", ["height_at", "mj_ray"])
def test_gaps_are_pits_of_the_drawn_width_with_vertical_walls(source):
    cfg = small_cfg("gaps", rows=3, params={"gaps": dict(gap_min_m=0.1, gap_max_m=0.5, depth_m=1.0)})
    grid = TerrainGrid(cfg)
    model, data = compile_grid(grid)
    p = resolve_params("gaps", cfg.params["gaps"], cfg)
    for row in (1, 2):
        g, rings = gaps_layout(p, grid.levels[row])
        assert g == pytest.approx(0.1 + 0.4 * grid.levels[row], abs=0.025)
        x, y = _line_from_edge(grid, row)
        z = grid.height_at(x, y) if source == "height_at" else ray_heights(model, data, x_w=x, y_w=y)[0]
        assert set(np.round(z, 4)) <= {0.0, -1.0}  # platform or pit floor, nothing between
        pit = z < -0.5
        edges = np.nonzero(np.diff(pit.astype(int)))[0]
        widths = x[edges[1::2]] - x[edges[::2]]
        assert len(widths) == len(rings) - 1  # one pit between each pair of platforms
        np.testing.assert_allclose(widths, g, atol=2e-3)
        assert np.all(np.diff(x)[edges] < 1e-3)  # a wall is one sample wide: vertical
    # the centre platform, where robots spawn, is flat ground
    c = grid.origins_w[1, 0, :2]
    assert np.all(grid.height_at(c[0] + np.linspace(-0.7, 0.7, 50), np.full(50, c[1])) == 0.0)


def test_stepping_stones_shrink_and_spread_with_difficulty_over_a_pit():
    cfg = small_cfg("stepping_stones", rows=3)
    grid = TerrainGrid(cfg)
    p = resolve_params("stepping_stones", cfg.params.get("stepping_stones"), cfg)
    sizes = []
    for row in (0, 2):
        d = grid.levels[row]
        s, g = stones_layout(p, d)
        sizes.append((s, g))
        L = grid.tile_size_m
        # the first stone of the tile's corner: its centre on a stone, its gap in the pit
        x0, y0 = row * L + s / 2, s / 2
        top = grid.height_at(np.array([x0]), np.array([y0]))[0]
        assert abs(top) <= d * p["stone_height_max_m"] + 1e-9
        if g > 0:
            assert grid.height_at(np.array([row * L + s + g / 2]), np.array([y0]))[0] == pytest.approx(-p["depth_m"])
        # stones: pitch s + g along x
        x = np.linspace(row * L + 0.002, row * L + 3 * (s + g), 6000)
        on = grid.height_at(x, np.full_like(x, y0)) > -0.5
        starts = x[1:][np.diff(on.astype(int)) == 1]
        if g > 0:
            np.testing.assert_allclose(np.diff(starts), s + g, atol=2e-3)
    (s_easy, g_easy), (s_hard, g_hard) = sizes
    assert s_easy > s_hard and g_easy < g_hard  # harder: smaller stones, wider gaps
