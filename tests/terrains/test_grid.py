import numpy as np
import pytest
import trimesh

from terrains import TerrainConfig, TerrainGrid, allocate_columns
from terrain_testutils import small_cfg

MIX = {"flat": 1, "fractal": 1, "random_uniform": 1, "pyramid_stairs": 1,
       "pyramid_stairs_inverted": 1, "discrete_blocks": 1, "pyramid_slope": 1,
       "pyramid_slope_inverted": 1}


@pytest.fixture(scope="module")
def mixed():
    return TerrainGrid(small_cfg(MIX, rows=3, cols=8, border_m=2.0, seed=5))


def test_deterministic_from_seed(mixed):
    again = TerrainGrid(small_cfg(MIX, rows=3, cols=8, border_m=2.0, seed=5))
    np.testing.assert_array_equal(mixed.heightmap, again.heightmap)
    np.testing.assert_array_equal(mixed.boxes, again.boxes)
    np.testing.assert_array_equal(mixed.origins_w, again.origins_w)
    other = TerrainGrid(small_cfg(MIX, rows=3, cols=8, border_m=2.0, seed=6))
    assert not np.array_equal(mixed.heightmap, other.heightmap) or not np.array_equal(mixed.boxes, other.boxes)


def test_layout(mixed):
    g = mixed
    assert g.origins_w.shape == (3, 8, 3)
    assert g.tile_types == list(MIX)
    np.testing.assert_allclose(g.levels, [0.0, 0.5, 1.0])
    np.testing.assert_allclose(g.size_m, [3 * 8 + 4, 8 * 8 + 4])
    assert g.heightmap.shape == (int(round(g.size_m[1] / 0.1)) + 1, int(round(g.size_m[0] / 0.1)) + 1)
    # flat border
    xb = np.linspace(g.x0, g.x0 + g.size_m[0], 200)
    np.testing.assert_array_equal(g.height_at(xb, np.full_like(xb, -1.0)), 0.0)
    np.testing.assert_array_equal(g.height_at(np.full_like(xb, -1.5), np.linspace(-2, 66, 200)), 0.0)


def test_origins_on_flat_patches(mixed):
    g = mixed
    d = np.linspace(-0.4, 0.4, 17)
    dx, dy = np.meshgrid(d, d)
    for r in range(g.num_rows):
        for c in range(g.num_cols):
            o = g.origins_w[r, c]
            z = g.height_at(o[0] + dx, o[1] + dy)
            assert np.ptp(z) < 1e-9, (r, c, g.tile_types[c])
            assert z[0, 0] == pytest.approx(o[2])
            n = g.normal_at(o[0] + dx, o[1] + dy)
            np.testing.assert_allclose(n[..., 2], 1.0)


def test_vectorised_shapes(mixed):
    x = np.random.default_rng(0).uniform(0, 24, size=(7, 5, 3))
    y = np.random.default_rng(1).uniform(0, 64, size=(7, 5, 3))
    z = mixed.height_at(x, y)
    assert z.shape == (7, 5, 3) and np.all(np.isfinite(z))
    assert mixed.height_at(1.0, 2.0).shape == ()
    n = mixed.normal_at(x, y)
    assert n.shape == (7, 5, 3, 3)
    np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1.0)
    # broadcasting
    assert mixed.height_at(x[..., :1], 3.0).shape == (7, 5, 1)


def test_allocate_columns():
    assert allocate_columns({"a": 1, "b": 1}, 4) == ["a", "a", "b", "b"]
    cols = allocate_columns({"a": 0.5, "b": 0.3, "c": 0.2}, 10)
    assert cols.count("a") == 5 and cols.count("b") == 3 and cols.count("c") == 2
    assert len(allocate_columns({"a": 0.1, "b": 0.2, "c": 0.7}, 3)) == 3
    # a zero proportion leaves its type out, even where the remainder has columns to hand out
    assert allocate_columns({"a": 1, "b": 0, "c": 1}, 3) == ["a", "a", "c"]


def test_zero_proportion_type_is_absent_from_the_grid():
    g = TerrainGrid(small_cfg({"pyramid_slope": 1.0, "fractal": 0.0}, rows=2, cols=3))
    assert set(g.tile_types) == {"pyramid_slope"}


def test_random_difficulty_without_curriculum():
    g = TerrainGrid(small_cfg({"pyramid_slope": 1.0}, rows=3, cols=2, curriculum=False,
                              difficulty_range=[0.2, 0.6]))
    assert g.difficulties.shape == (3, 2)
    assert np.all((g.difficulties >= 0.2) & (g.difficulties <= 0.6))


def test_trimesh_and_export(mixed, tmp_path):
    m = mixed.to_trimesh()
    assert isinstance(m, trimesh.Trimesh)
    H, W = mixed.heightmap.shape
    assert len(m.faces) == 2 * (H - 1) * (W - 1) + 12 * len(mixed.boxes)
    lo, hi = mixed.height_range
    assert m.bounds[0][2] == pytest.approx(lo) and m.bounds[1][2] == pytest.approx(hi)
    # box meshes are closed with outward normals
    one = trimesh.Trimesh(m.vertices[-8:], m.faces[-12:] - (len(m.vertices) - 8), process=False)
    assert one.is_watertight and one.volume > 0
    small = TerrainGrid(small_cfg("pyramid_stairs", rows=1, tile_size_m=4.0, border_m=0.0))
    for ext in ("obj", "stl", "glb"):
        p = small.export(str(tmp_path / f"t.{ext}"))
        assert (tmp_path / f"t.{ext}").stat().st_size > 1000
        assert p.endswith(ext)


def test_geom_flags():
    import mujoco

    g = TerrainGrid(small_cfg("discrete_blocks", rows=1, tile_size_m=4.0))
    spec = mujoco.MjSpec()
    info = g.add_to_spec(spec, contype=2, conaffinity=4, friction=(0.8, 0.01, 0.001))
    m = spec.compile()
    assert m.ngeom == g.num_geoms == 1 + len(g.boxes) == len(info["geoms"])
    assert all(n.startswith("terrain") for n in info["geoms"])
    assert np.all(m.geom_contype == 2) and np.all(m.geom_conaffinity == 4)
    np.testing.assert_allclose(m.geom_friction[:, 0], 0.8)
    assert m.nhfield == 1
    # hfield size: radii = half extents, elevation = height range of the heightmap
    np.testing.assert_allclose(m.hfield_size[0][:2], g.size_m / 2)


def test_plane_kind():
    g = TerrainGrid(TerrainConfig(kind="plane", num_rows=2, num_cols=3))
    assert g.heightmap is None and len(g.boxes) == 0
    assert g.origins_w.shape == (2, 3, 3)
    np.testing.assert_array_equal(g.origins_w[..., 2], 0.0)
    assert g.height_at(np.zeros((4, 2)), 1.0).shape == (4, 2)
    np.testing.assert_array_equal(g.normal_at(1.0, 2.0), [0, 0, 1])
    assert len(g.to_trimesh().faces) == 2
