"""Each reward term against a hand-computed state, on the tiny robot (tests/tiny_robot.py: 8 joints, 4 feet)."""
import math

import pytest
import torch

from locomotion.env import LocomotionEnv
from locomotion.terms import rewards as R
from tests.tiny_robot import NUM_JOINTS as J


@pytest.fixture
def env(tiny_env_cfg):
    e = LocomotionEnv(tiny_env_cfg(num_envs=4))
    e.step(torch.zeros(4, J))
    return e


def test_tracking_is_maximal_at_zero_error(env):
    s = env.state
    env.command.vel[:, :2] = s.base_lin_vel_b[:, :2]
    env.command.vel[:, 2] = s.base_ang_vel_b[:, 2]
    assert torch.allclose(R.tracking_lin_vel(env), torch.ones(4))
    assert torch.allclose(R.tracking_ang_vel(env), torch.ones(4))
    env.command.vel[:, 0] += 0.5
    expected = math.exp(-0.25 / 0.25)
    assert torch.allclose(R.tracking_lin_vel(env, sigma=0.25), torch.full((4,), expected), atol=1e-5)
    env.command.vel[:, 0] += 0.5  # a larger error is rewarded less
    assert torch.all(R.tracking_lin_vel(env) < expected)


def test_base_motion_penalties(env):
    s = env.state
    s.base_lin_vel_b[:] = torch.tensor([0.3, -0.2, 0.5])
    s.base_ang_vel_b[:] = torch.tensor([1.0, -2.0, 3.0])
    assert torch.allclose(R.lin_vel_z(env), torch.full((4,), 0.25))
    assert torch.allclose(R.ang_vel_xy(env), torch.full((4,), 5.0))
    s.projected_gravity_b[:] = torch.tensor([0.0, 0.0, -1.0])
    assert torch.allclose(R.orientation(env), torch.zeros(4))
    g = torch.tensor([math.sin(0.2), 0.0, -math.cos(0.2)])
    s.projected_gravity_b[:] = g
    assert torch.allclose(R.orientation(env), torch.full((4,), math.sin(0.2) ** 2))


def test_roll_pitch_penalty(env):
    half = 0.1  # pure roll of 0.2 rad
    env.state.base_quat_w[:] = torch.tensor([math.cos(half), math.sin(half), 0.0, 0.0])
    assert torch.allclose(R.roll_pitch(env), torch.full((4,), 0.04), atol=1e-6)


def test_height_penalties(env):
    env.state.base_pos_w[:, 2] = 0.25
    assert torch.allclose(R.base_height(env, target_m=0.30), torch.full((4,), 0.0025), atol=1e-7)
    env.command.base_height_m[:] = 0.35
    assert torch.allclose(R.base_height_to_ref(env), torch.full((4,), 0.01), atol=1e-7)


def test_joint_penalties(env):
    s, a = env.state, env.action_term
    s.joint_torque[:] = 2.0
    assert torch.allclose(R.torques(env), torch.full((4,), 4.0 * J))
    s.joint_pos[:] = a.default + 0.1
    assert torch.allclose(R.pose_similarity(env), torch.full((4,), J * 0.01), atol=1e-6)
    a.last_action = torch.zeros(4, J)
    a.action = torch.full((4, J), 0.5)
    assert torch.allclose(R.action_rate(env), torch.full((4,), 0.25 * J))
    s.joint_acc[:] = 10.0
    assert torch.allclose(R.dof_acc(env), torch.full((4,), 100.0 * J))


def test_dof_pos_limits_zero_inside_and_linear_outside(env):
    s = env.state
    lo, hi = env.joint_limits[:, 0], env.joint_limits[:, 1]
    s.joint_pos[:] = (lo + hi) / 2
    assert torch.allclose(R.dof_pos_limits(env), torch.zeros(4))
    s.joint_pos[:, 0] = hi[0]  # 5 % of the half range past the 0.9 soft limit
    over = (hi[0] - lo[0]) / 2 * 0.1
    assert torch.allclose(R.dof_pos_limits(env)[0], over, atol=1e-5)


def test_feet_air_time_rewards_long_swings_only_when_moving(env):
    at = env.air_time
    at.first_contact[:] = False
    at.first_contact[:, 0] = True
    at.last_air_time_s[:] = 0.7
    env.command.vel[:] = torch.tensor([1.0, 0.0, 0.0])
    assert torch.allclose(R.feet_air_time(env, target_s=0.5), torch.full((4,), 0.2), atol=1e-6)
    env.command.vel[:] = 0.0
    assert torch.allclose(R.feet_air_time(env), torch.zeros(4))


def test_air_time_bookkeeping():
    from locomotion.sensors.contact import FootAirTime
    at = FootAirTime(1, 1)
    up, down = torch.tensor([[False]]), torch.tensor([[True]])
    for _ in range(5):
        at.update(up, 0.02)
    assert not at.first_contact.any()
    at.update(down, 0.02)
    assert at.first_contact.all() and abs(at.last_air_time_s.item() - 0.12) < 1e-6
    at.update(down, 0.02)
    assert not at.first_contact.any()


def test_feet_stumble_flags_a_foot_pushing_into_a_wall(env):
    f = env.state.foot_force_w
    f[:] = torch.tensor([0.0, 0.0, 30.0])  # standing: vertical forces only
    f[1, 2] = torch.tensor([40.0, 0.0, 5.0])  # env 1: a foot against a riser (horizontal 8x vertical)
    f[2, 0] = torch.tensor([20.0, 20.0, 10.0])  # env 2: 2.8x, a hard push-off on flat ground
    f[3, :] = 0.0  # env 3: all feet in the air
    assert R.feet_stumble(env).tolist() == [0.0, 1.0, 0.0, 0.0]
    assert R.feet_stumble(env, ratio=2.0).tolist() == [0.0, 1.0, 1.0, 0.0]


def test_collision_counts_thigh_and_shank_contacts(env):
    env.state.penalized_contact[:] = False
    env.state.penalized_contact[1, :2] = True
    assert R.collision(env).tolist() == [0, 2, 0, 0]


def test_reward_sum_is_weighted_and_scaled_by_dt(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=4, **{"task.clip_reward_at_zero": False}))
    _, rew, _, _ = env.step(torch.zeros(4, J))
    parts = env.reward_manager.last_step
    assert torch.allclose(rew, sum(parts.values()), atol=1e-6)
    r = env.reward_manager
    name, func, weight, params, _ = r.terms[0]
    assert torch.allclose(parts[name], func(env, **params) * weight * env.step_dt, atol=1e-6)


def test_clip_at_zero(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=4, **{"task.clip_reward_at_zero": True,
                                                "task.rewards.tracking_lin_vel.weight": 0.0,
                                                "task.rewards.tracking_ang_vel.weight": 0.0}))
    _, rew, _, _ = env.step(torch.randn(4, J))
    assert torch.all(rew == 0.0)


def test_feet_clearance_pays_for_lifted_swing_feet_up_to_the_target(env):
    env.command.vel[:] = torch.tensor([0.5, 0.0, 0.0])
    s = env.state
    s.foot_contact[:] = True
    s.foot_contact[1, 0] = False  # env 1 swings its first foot 4 cm clear: half the 8 cm target
    s.foot_contact[2, :] = False  # env 2: every foot far above the target: capped at 1
    r = env.cfg.robot.foot_radius_m
    s.foot_pos_w[1, 0, 2] = r + 0.04
    s.foot_pos_w[2, :, 2] = r + 0.5
    out = R.feet_clearance(env, target_m=0.08)
    assert out[0] == 0.0 and out[1] == pytest.approx(0.5 / 4, abs=1e-5) and out[2] == pytest.approx(1.0)
    env.command.vel[:] = 0.0
    assert R.feet_clearance(env).abs().max() == 0.0  # nothing for standing still


def test_termination_penalty_is_added_after_the_clip(tiny_env_cfg):
    # every other term is a penalty here, so the clip zeroes the step; a fall must still cost its weight x dt
    env = LocomotionEnv(tiny_env_cfg(num_envs=4, **{"task.clip_reward_at_zero": True,
                                               "task.rewards.tracking_lin_vel.weight": 0.0,
                                               "task.rewards.tracking_ang_vel.weight": 0.0,
                                               "task.rewards.termination.weight": -100.0}))
    env.step(torch.randn(4, J))
    env.terminated[:] = False
    env.terminated[1] = True
    rew = env.reward_manager.compute(env)
    assert rew[0] == 0.0 and rew[2] == 0.0
    assert rew[1] == pytest.approx(-100.0 * env.step_dt)
    assert env.reward_manager.last_step["termination"][1] == pytest.approx(-100.0 * env.step_dt)


def test_dof_vel_is_the_squared_joint_speed(env):
    env.state.joint_vel[:] = torch.arange(J, dtype=torch.float32) * 0.5
    assert torch.allclose(R.dof_vel(env), torch.full((4,), sum((0.5 * j) ** 2 for j in range(J))))


def test_stand_still_penalizes_the_pose_error_only_under_a_zero_command(env):
    s, a = env.state, env.action_term
    s.joint_pos[:] = a.default
    s.joint_pos[:, 2] += 0.3  # one joint 0.3 rad off the homing pose, another -0.1
    s.joint_pos[:, 5] -= 0.1
    env.command.vel[:] = 0.0
    env.command.vel[3] = torch.tensor([0.5, 0.0, 0.0])  # env 3 is asked to walk
    out = R.stand_still(env, command_threshold=0.1)
    assert torch.allclose(out[:3], torch.full((3,), 0.4), atol=1e-6) and out[3] == 0.0
    env.command.vel[:] = torch.tensor([0.05, 0.0, 0.0])  # below the threshold counts as standing
    assert torch.allclose(R.stand_still(env), torch.full((4,), 0.4), atol=1e-6)


def test_feet_air_time_counts_a_turn_in_place_as_moving_only_with_include_yaw(env):
    at = env.air_time
    at.first_contact[:] = False
    at.first_contact[:, 1] = True
    at.last_air_time_s[:] = 0.8
    env.command.vel[:] = torch.tensor([0.0, 0.0, 1.0])  # turn on the spot
    assert torch.allclose(R.feet_air_time(env, target_s=0.5), torch.full((4,), 0.3), atol=1e-6)
    assert torch.allclose(R.feet_air_time(env, target_s=0.5, include_yaw=False), torch.zeros(4))


def test_feet_clearance_is_measured_from_the_ground_under_the_foot(tiny_env_cfg):
    """On stairs a foot 10 cm above a 12 cm step is 10 cm clear, not 22."""
    from locomotion.eval import scenarios
    from locomotion.envcfg import load_env_cfg
    cfg = load_env_cfg(tiny_env_cfg(num_envs=1))
    t = scenarios._tile_cfg(cfg, "pyramid_stairs", 0.0, params={"step_height_min_m": 0.12, "step_height_max_m": 0.12})
    env = scenarios._make_env(cfg, 1, t, duration_s=1.0, seed=0, threads=1)
    env.command.vel[:] = torch.tensor([0.5, 0.0, 0.0])
    s = env.state
    centre = torch.as_tensor(env.terrain.origins_w[0, 0, :2], dtype=torch.float32)
    top = float(env.terrain.height_at(centre[:1].numpy(), centre[1:].numpy())[0])
    assert top > 0.2  # the top platform, several 12 cm steps up
    s.foot_contact[:] = True
    s.foot_contact[0, 0] = False
    s.foot_pos_w[0, 0, :2] = centre
    s.foot_pos_w[0, 0, 2] = top + env.cfg.robot.foot_radius_m + 0.06
    out = R.feet_clearance(env, target_m=0.12)
    assert out[0] == pytest.approx(0.5 / 4, abs=1e-4)  # 6 of 12 cm, one foot of four


def test_feet_below_platform_counts_a_foot_in_a_pit_on_the_types_named(tiny_env_cfg):
    """A 20 cm gaps tile: the robot spawns on the centre platform (z = 0); a sole 10 cm into the pit beyond it
    counts, one on the platform or within the margin does not, nor the same foot when gaps is not named."""
    from locomotion.eval import scenarios
    from locomotion.envcfg import load_env_cfg
    cfg = load_env_cfg(tiny_env_cfg(num_envs=1))
    t = scenarios._tile_cfg(cfg, "gaps", 0.4, params={"gap_min_m": 0.0, "gap_max_m": 0.5})
    env = scenarios._make_env(cfg, 1, t, duration_s=1.0, seed=0, threads=1)
    assert env.curriculum.types[env.curriculum.col[0]] == "gaps"
    centre = env.spawn_origins_w[0]
    assert abs(float(centre[2])) < 1e-6  # the platforms' top
    r = env.cfg.robot.foot_radius_m
    s = env.state
    s.foot_pos_w[0, :, 2] = centre[2] + r  # all four soles on the platform
    assert R.feet_below_platform(env).tolist() == [0.0]
    s.foot_pos_w[0, 1, 2] = centre[2] + r - 0.02  # within the 3 cm margin (a stone 2 cm lower)
    tile_centre = torch.as_tensor(env.terrain.origins_w[0, 0, :2], dtype=torch.float32)
    s.foot_pos_w[0, 2, :2] = tile_centre + torch.tensor([0.75 + 0.1, 0.0])  # in the pit past the 1.5 m platform
    s.foot_pos_w[0, 2, 2] = centre[2] + r - 0.1
    assert float(env.terrain.height_at(s.foot_pos_w[0, 2, :1].numpy(), s.foot_pos_w[0, 2, 1:2].numpy())[0]) < -0.5
    assert R.feet_below_platform(env).tolist() == [1.0]
    assert R.feet_below_platform(env, tile_types=["stepping_stones"]).tolist() == [0.0]


def test_feet_below_platform_refuses_a_tile_type_that_does_not_exist():
    from locomotion.errors import ConfigError
    cfg = {"feet_below_platform": R.RewardTermCfg(weight=-1.0, params={"tile_types": ["gaps", "stone"]})}
    with pytest.raises(ConfigError, match=r"feet_below_platform.params.tile_types: unknown terrain type 'stone'"):
        R.validate(cfg)
