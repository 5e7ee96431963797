import numpy as np
import pytest

from terrains import TERRAIN_TYPES, TerrainConfig, TerrainGrid, resolve_params
from terrain_testutils import small_cfg

CFG = TerrainConfig()


@pytest.mark.parametrize("name,sign", [("pyramid_slope", 1.0), ("pyramid_slope_inverted", -1.0)])
def test_measured_slope(name, sign):
    cfg = small_cfg(name, rows=4, params={name: dict(slope_min=0.05, slope_max=0.45, platform_size_m=2.0)})
    grid = TerrainGrid(cfg)
    L = grid.tile_size_m
    for row in range(4):
        s = 0.05 + 0.4 * grid.levels[row]
        # measure on the incline between the tile edge and the platform, off the diagonals
        x = row * L + np.linspace(0.3, L / 2 - 1.2, 50)
        y = np.full_like(x, L / 2 + 0.137)
        z = grid.height_at(x, y)
        fit = np.polyfit(x, z, 1)[0]
        assert sign * fit == pytest.approx(s, rel=0.03)
        # along +y from the other side too (symmetry)
        z2 = grid.height_at(np.full_like(x, row * L + L / 2 + 0.071), (x - row * L))
        assert sign * np.polyfit(x, z2, 1)[0] == pytest.approx(s, rel=0.03)
        # flat platform in the middle
        o = grid.origins_w[row, 0]
        c = grid.height_at(o[0] + np.linspace(-0.9, 0.9, 9), o[1])
        assert np.ptp(c) < 1e-9
        assert o[2] == pytest.approx(sign * s * (L / 2 - 1.0))


def test_normals_on_slope():
    name = "pyramid_slope"
    cfg = small_cfg(name, rows=2, params={name: dict(slope_min=0.3, slope_max=0.3)})
    grid = TerrainGrid(cfg)
    n = grid.normal_at(np.array([1.0, 2.0]), np.array([4.13, 4.37]))
    np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1.0)
    np.testing.assert_allclose(n[:, 0] / n[:, 2], -0.3, atol=1e-9)  # rising along +x
    np.testing.assert_allclose(n[:, 1], 0.0, atol=1e-9)


def test_block_heights_within_range():
    name = "discrete_blocks"
    over = dict(block_height_min_m=0.04, block_height_max_m=0.3, num_blocks=25,
                block_size_min_m=0.3, block_size_max_m=1.2)
    p = resolve_params(name, over, CFG)
    for d in (0.0, 0.3, 1.0):
        hi = 0.04 + 0.26 * d
        for seed in range(4):
            g = TERRAIN_TYPES[name].fn(d, np.random.default_rng(seed), p)
            tops = g.boxes[:, 2] + g.boxes[:, 5]
            bottoms = g.boxes[:, 2] - g.boxes[:, 5]
            assert len(g.boxes) == 25
            assert np.all(tops >= 0.04 - 1e-12) and np.all(tops <= hi + 1e-12)
            np.testing.assert_allclose(bottoms, 0.0)
            sizes = 2 * g.boxes[:, 3:5]
            assert np.all(sizes >= 0.3 - 0.025 - 1e-9) and np.all(sizes <= 1.2 + 0.025 + 1e-9)
            # boxes stay inside the tile and off the spawn patch
            assert np.all(g.boxes[:, 0] - g.boxes[:, 3] >= -1e-9)
            assert np.all(g.boxes[:, 0] + g.boxes[:, 3] <= 8 + 1e-9)


def test_block_sides_vertical():
    name = "discrete_blocks"
    grid = TerrainGrid(small_cfg(name, rows=2))
    cx, cy, cz, hx, hy, hz = grid.boxes[np.argmax(grid.boxes[:, 5])]
    x = np.linspace(cx - hx - 0.05, cx - hx + 0.05, 101)  # 1 mm steps across the side
    z = grid.height_at(x, np.full_like(x, cy + 0.3 * hy))
    jumps = np.nonzero(np.diff(z) > 1e-9)[0]
    assert len(jumps) >= 1 and np.all(np.diff(x)[jumps] <= 0.01)
    assert z.max() == pytest.approx(cz + hz)
