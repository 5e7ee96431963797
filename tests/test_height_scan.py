"""Star and grid height scanners over the terrain's height query."""
import math

import numpy as np
import torch

from locomotion import math as lm
from locomotion.env import LocomotionEnv
from locomotion.envcfg import make_env_cfg
from locomotion.sensors.height_scan import DEFAULT_RINGS, StarScanner, grid_pattern, star_pattern


def test_star_pattern_is_52_points_on_5_rings():
    p = star_pattern()
    assert p.shape == (52, 2)
    r = torch.linalg.norm(p, dim=1)
    radii = sorted({round(x, 4) for x in r.tolist()})
    assert radii == [rad for rad, _ in DEFAULT_RINGS]
    for rad, count in DEFAULT_RINGS:
        assert int((torch.isclose(r, torch.tensor(rad))).sum()) == count
    assert grid_pattern().shape == (17 * 11, 2)


def test_star_is_centred_on_the_foot_and_yaw_aligned():
    s = StarScanner()
    feet = torch.tensor([[[1.0, 2.0, 0.3]]])
    q0 = lm.quat_from_yaw(torch.tensor([0.0]))
    q90 = lm.quat_from_yaw(torch.tensor([math.pi / 2]))
    p0, p90 = s.points_w(feet, q0)[0, 0], s.points_w(feet, q90)[0, 0]
    assert torch.allclose(p0.mean(0), torch.tensor([1.0, 2.0]), atol=1e-6)
    rel0, rel90 = p0 - feet[0, 0, :2], p90 - feet[0, 0, :2]
    assert torch.allclose(rel90, torch.stack([-rel0[:, 1], rel0[:, 0]], 1), atol=1e-6)  # rotated by 90 deg


def test_scan_on_a_plane_is_minus_foot_height_and_sees_a_stair():
    from locomotion.terms.observations import ObsTermCfg
    cfg = make_env_cfg(num_envs=2, **{"sim.num_threads": 1})
    cfg.task.observations.critic.terms["height_scan_feet"] = ObsTermCfg()
    env = LocomotionEnv(cfg)
    obs = env.get_observations()
    sl = env.obs_manager.term_slices("critic")["height_scan_feet"]
    h = obs["critic"][:, sl]
    assert h.shape == (2, 4 * 52)
    foot_z = env.state.foot_pos_w[..., 2].repeat_interleave(52, dim=1)
    assert torch.allclose(h, -foot_z, atol=1e-6)

    cfg = make_env_cfg(terrain="stairs", num_envs=4, **{"sim.num_threads": 1, "terrain.num_rows": 3,
                                                        "terrain.num_cols": 2, "terrain.tile_size_m": 4.0})
    env = LocomotionEnv(cfg)
    s = StarScanner()
    foot = env.state.foot_pos_w
    h = s.scan(env.terrain, foot, env.state.base_quat_w).reshape(4, 4, 52)
    xy = s.points_w(foot, env.state.base_quat_w).numpy()
    # the ground as MuJoCo's own collision geometry has it (rays straight down), not the terrain's height query
    # that the scanner itself calls
    from terrains import ray_heights
    ground, geom = ray_heights(env.model, x_w=xy[..., 0], y_w=xy[..., 1])
    assert (env.model.geom_bodyid[geom] == 0).all()  # every ray hit the terrain, none the robot
    np.testing.assert_allclose(h.numpy(), ground - foot[..., None, 2].numpy(), atol=1e-3)
    assert np.ptp(ground) > 0.05  # the samples straddle a riser: the check sees more than one level
