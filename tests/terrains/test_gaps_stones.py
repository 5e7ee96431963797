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


def _runs(mask, x):
    """(is_true, start, end) of each run of equal values along the sampled line x."""
    cut = np.nonzero(np.diff(mask.astype(int)))[0]
    lo, hi = np.r_[0, cut + 1], np.r_[cut, len(x) - 1]
    return [(bool(mask[a]), x[a], x[b]) for a, b in zip(lo, hi, strict=True)]


def test_stepping_stones_shrink_and_spread_with_difficulty_and_no_pit_on_a_stone_row_is_wider_than_the_gap():
    cfg = small_cfg("stepping_stones", rows=3)
    grid = TerrainGrid(cfg)
    p = resolve_params("stepping_stones", cfg.params.get("stepping_stones"), cfg)
    L, plat = grid.tile_size_m, p["platform_size_m"] / 2
    sizes = []
    for row in (0, 1, 2):
        d = grid.levels[row]
        s, g = stones_layout(p, d)
        sizes.append((s, g))
        cx, cy = grid.origins_w[row, 0, :2]
        x = np.linspace(cx - L / 2 + 1e-3, cx + L / 2 - 1e-3, 16001)  # 0.5 mm spacing across the tile
        for y_line in (cy, cy + s + g, cy - 2 * (s + g)):  # the spawn line and two other stone rows
            z = grid.height_at(x, np.full_like(x, y_line))
            on = z > -0.5
            assert on[0] and on[-1]  # stones reach the tile's edges: no pit at the seam with the next tile
            runs = _runs(on, x)
            pits = [b - a for is_on, a, b in runs if not is_on]
            assert len(pits) >= 4
            assert max(pits) <= g + 2e-3  # the platform's edge and the tile's edges add no wider pit
            interior = [b - a for is_on, a, b in runs[2:-2] if is_on and abs((a + b) / 2 - cx) > plat + s]
            np.testing.assert_allclose(interior, s, atol=2e-3)
            away = [b - a for is_on, a, b in runs if not is_on and min(abs(a - cx), abs(b - cx)) > plat + 0.01]
            np.testing.assert_allclose(away, g, atol=2e-3)  # pits not at the platform's edge: exactly g
            assert np.all(np.abs(z[on]) <= d * p["stone_height_max_m"] + 1e-9)  # stone tops within +-h
        # the spawn line runs over the middle of a stone row, and the platform is flat ground
        patch = np.abs(x - cx) <= plat
        assert np.all(grid.height_at(x[patch], np.full(patch.sum(), cy)) == 0.0)
    (s_easy, g_easy), _, (s_hard, g_hard) = sizes
    assert s_easy > s_hard and g_easy < g_hard  # harder: smaller stones, wider gaps


@pytest.mark.parametrize("kind,params", [("gaps", dict(gap_min_m=0.1)), ("stepping_stones", {})])
def test_pits_deepen_from_depth_start_fraction_to_depth_m_across_the_rows(kind, params):
    """With depth_start_fraction 0.1 the pits on the easiest row with a pit are shallow (a foot that drops in
    stumbles) and the hardest row's are the full depth_m; the platforms stay at z = 0."""
    cfg = small_cfg(kind, rows=3, params={kind: dict(params, depth_m=1.0, depth_start_fraction=0.1)})
    grid = TerrainGrid(cfg)
    model, data = compile_grid(grid)
    L = grid.tile_size_m
    floors = []
    for row in range(3):
        d = grid.levels[row]
        x = np.linspace(row * L + 0.005, row * L + L / 2, 8001)
        y = np.full_like(x, 0.5 * L + 0.2137)
        z = ray_heights(model, data, x_w=x, y_w=y)[0]  # what the scanner sees: boxes and heightfield together
        floors.append(z.min())
        assert z.min() == pytest.approx(-1.0 * (0.1 + 0.9 * d), abs=1e-3)
        assert z.max() <= (d * 0.05 if kind == "stepping_stones" else 0.0) + 1e-6
    assert floors[0] > -0.11 and floors[2] == pytest.approx(-1.0, abs=1e-3) and floors[0] > floors[1] > floors[2]


@pytest.mark.parametrize("bad", [0.0, 1.5])
def test_a_depth_start_fraction_outside_0_1_is_refused_with_its_key(bad):
    from terrains.types import validate_type_params

    with pytest.raises(ValueError, match=r"params\.gaps\.depth_start_fraction: got .*must be in \(0, 1\]"):
        validate_type_params("gaps", {"depth_start_fraction": bad}, small_cfg("gaps"))
