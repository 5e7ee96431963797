"""The env's torch ground query (locomotion/ground.py) against the grid's float64 NumPy reference."""

import numpy as np
import pytest
import torch

from locomotion.ground import ground_height_m, ground_normal_w, grid_heights
from terrains import TerrainConfig, TerrainGrid

MIX = {"fractal": 1, "pyramid_stairs": 1, "pyramid_stairs_inverted": 1, "discrete_blocks": 1, "pyramid_slope": 1}


@pytest.fixture(scope="module")
def grid():
    cfg = TerrainConfig(kind="grid", num_rows=3, num_cols=5, tile_size_m=8.0, border_m=2.0, proportions=MIX, seed=3)
    return TerrainGrid(cfg)


def _points(grid, n=20000, seed=0):
    """Random xy over the grid and 1 m beyond its edges, with the box-edge band (1e-4 m) left out."""
    rng = np.random.default_rng(seed)
    lo = np.array([grid.x0, grid.y0]) - 1.0
    xy = rng.uniform(lo, lo + grid.size_m + 2.0, size=(n, 2)).astype(np.float32)
    frac = (xy - np.array([grid.x0, grid.y0])) / grid.box_resolution_m
    off_edge = np.all(np.abs(frac - np.round(frac)) > 1e-4 / grid.box_resolution_m, axis=1)
    return xy[off_edge]


def test_heights_match_the_reference(grid):
    xy = _points(grid)
    ref = grid.height_at(xy[:, 0].astype(float), xy[:, 1].astype(float))
    got = ground_height_m(grid, torch.from_numpy(xy)).numpy()
    assert got.dtype == np.float32
    assert np.abs(got - ref).max() < 1e-4
    assert (ref > 0.05).mean() > 0.1  # the points do cover stairs and blocks, not only flat ground


def test_normals_match_the_reference(grid):
    xy = _points(grid, seed=1)
    ref = grid.normal_at(xy[:, 0].astype(float), xy[:, 1].astype(float))
    got = ground_normal_w(grid, torch.from_numpy(xy)).numpy()
    assert np.abs(got - ref).max() < 1e-4
    assert (ref[:, 2] < 0.99).mean() > 0.05  # some sloped ground among them
    np.testing.assert_allclose(np.linalg.norm(got, axis=1), 1.0, atol=1e-6)


def test_shapes_and_the_plane(grid):
    xy = torch.zeros(7, 4, 52, 2)
    assert ground_height_m(grid, xy).shape == (7, 4, 52)
    assert ground_normal_w(grid, xy).shape == (7, 4, 52, 3)
    assert ground_height_m(None, xy).abs().max() == 0
    assert torch.equal(ground_normal_w(None, xy[:, 0]), torch.tensor([0.0, 0.0, 1.0]).expand(7, 52, 3))
    plane = TerrainGrid(TerrainConfig(kind="plane", num_rows=2, num_cols=2))
    assert grid_heights(plane) is None and ground_height_m(plane, xy).abs().max() == 0
    assert grid_heights(grid) is grid_heights(grid)  # built once per grid


def test_the_plane_the_terrain_and_sim2sims_default_ground_share_one_friction(tiny_env_cfg):
    """constants.GROUND_FRICTION is the ground's (sliding, torsional, rolling) friction wherever one is built."""
    from locomotion.constants import GROUND_FRICTION
    from locomotion.deploy.scene import PhysicsOptions, resolve_physics
    from locomotion.env import LocomotionEnv

    for terrain in (None, "stairs"):
        model = LocomotionEnv(tiny_env_cfg(num_envs=1, terrain=terrain, **{"terrain.num_rows": 1,
                                                                           "terrain.num_cols": 1})).model
        world = model.geom_bodyid == 0
        assert world.sum() >= 1
        np.testing.assert_allclose(model.geom_friction[world], np.tile(GROUND_FRICTION, (int(world.sum()), 1)))
    meta = {"physics": {"timestep_s": 0.005, "decimation": 4, "cone": "pyramidal", "integrator": "implicitfast"}}
    assert resolve_physics(meta, PhysicsOptions())["ground_friction"] == list(GROUND_FRICTION)
    assert resolve_physics(meta, PhysicsOptions(friction=0.4))["ground_friction"] == [0.4, *GROUND_FRICTION[1:]]
