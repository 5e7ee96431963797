"""The seeds' robots: masses from their specifications, standing under zero action, 4 or 6 legs everywhere."""
import pytest
import torch

from locomotion import math as lm
from locomotion.env import LocomotionEnv
from locomotion.envcfg import make_env_cfg

# robot -> (total mass range kg, legs, joints)
ROBOTS = {"go1": ((12.0, 13.5), 4, 12), "go2": ((13.5, 16.5), 4, 12), "a1": ((11.5, 13.5), 4, 12),
          "aliengo": ((19.0, 22.0), 4, 12),
          "anymal_c": ((47.0, 53.0), 4, 12), "spot": ((30.0, 35.0), 4, 12), "hexapod": ((1.5, 2.5), 6, 18)}


def still_env(robot, n=2, **overrides):
    cfg = make_env_cfg(robot=robot, num_envs=n, **{"sim.num_threads": 1, "task.reset.joint_pos_noise_rad": [0, 0],
                                                   "task.reset.joint_vel_noise_rad_s": [0, 0],
                                                   "task.reset.base_lin_vel_noise_m_s": [0, 0],
                                                   "task.reset.base_ang_vel_noise_rad_s": [0, 0], **overrides})
    return LocomotionEnv(cfg)


@pytest.mark.parametrize("robot", list(ROBOTS))
def test_robot_stands_for_5_s_under_zero_action_at_its_nominal_height(robot):
    (lo, hi), legs, joints = ROBOTS[robot]
    env = still_env(robot)
    assert lo <= env.info.total_mass_kg <= hi
    assert env.info.num_legs == legs and env.num_actions == joints
    for _ in range(int(5.0 / env.step_dt)):
        _, _, _, extras = env.step(torch.zeros(2, joints))
        assert not extras["terminated"].any()
    s = env.state
    assert s.foot_contact.all() and not s.penalized_contact.any()
    assert torch.allclose(s.base_pos_w[:, 2], torch.full((2,), env.info.nominal_base_height_m), atol=0.01)
    assert lm.roll_pitch_from_quat(s.base_quat_w).abs().max() < 0.1
    assert s.base_lin_vel_w.norm(dim=1).max() < 0.02  # at rest


def test_hexapod_scanner_gives_6_x_52_heights_and_its_feet_carry_its_weight():
    from locomotion.terms.observations import ObsTermCfg
    cfg = make_env_cfg(robot="hexapod", num_envs=2, **{"sim.num_threads": 1})
    cfg.task.observations.critic.terms["height_scan_feet"] = ObsTermCfg()
    cfg.task.observations.critic.terms["foot_contact_forces"] = ObsTermCfg()
    env = LocomotionEnv(cfg)
    for _ in range(100):
        obs, *_ = env.step(torch.zeros(2, 18))
    sl = env.obs_manager.term_slices("critic")
    assert sl["height_scan_feet"].stop - sl["height_scan_feet"].start == 6 * 52
    f = obs["critic"][:, sl["foot_contact_forces"]].reshape(2, 6, 3)
    assert f[..., 2].sum(1) == pytest.approx([env.info.total_mass_kg * 9.81] * 2, rel=0.05)
    assert env.air_time.air_time_s.shape == (2, 6)


def test_state_indices_belong_to_the_robot_info_passed_even_where_an_address_is_reused(monkeypatch):
    """The cache was keyed by id(info) and kept no reference: a later RobotInfo at a freed one's address got the old
    robot's indices. id() made constant reproduces that reuse for every info, deterministically."""
    import gc

    from locomotion import state
    from locomotion.robot import build_scene, resolve_robot

    def info_of(robot):
        cfg = make_env_cfg(robot=robot, num_envs=1)
        resolve_robot(cfg)
        return build_scene(cfg.robot, cfg.sim)[1]

    def check(info):
        idx = state._indices(info)
        for key, adr in (("qpos", info.qpos_adr), ("qvel", info.qvel_adr), ("act", info.actuator_ids),
                         ("feet", info.foot_body_ids)):
            assert torch.arange(100)[idx[key]].tolist() == list(adr), key
        assert idx["foot"][:, 0].tolist() == list(info.foot_sensor_adr)

    monkeypatch.setattr(state, "id", lambda _: 0, raising=False)  # every info at one address
    go1 = info_of("go1")
    check(go1)
    del go1
    gc.collect()
    check(info_of("hexapod"))  # 18 joints, 6 feet: go1's 12 and 4 would be wrong
    check(info_of("go1"))
