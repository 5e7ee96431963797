"""Seed 001 as written (+experiment=seed001): its rates, its 59-dim observation, Table 1's terms, its command."""

import math

import pytest
import torch

from locomotion.env import LocomotionEnv
from locomotion.schemas import make_train_cfg
from locomotion.terms import observations as obs_terms
from locomotion.terms import rewards as reward_terms

SMALL = ["num_envs=4", "sim.num_threads=1"]


@pytest.fixture(scope="module")
def env():
    return LocomotionEnv(make_train_cfg(["+experiment=seed001", *SMALL]))


def test_policy_at_200_hz_over_1_khz_physics_with_a_59_dim_observation(env):
    assert env.cfg.sim.timestep_s == 0.001 and env.step_dt == pytest.approx(0.005)
    assert env.max_episode_length == 2000  # 10 s
    assert env.get_observations()["policy"].shape == (4, 59)
    assert env.cfg.task.actions.kind == "task_space" and env.cfg.robot.name == "a1"


def test_the_command_is_v_target_straight_ahead_drawn_per_episode(env):
    vel = env.command.vel
    assert ((vel[:, 0] >= 0.35) & (vel[:, 0] <= 0.4)).all() and (vel[:, 1:] == 0).all()
    before = vel.clone()
    for _ in range(50):
        env.step(torch.zeros(4, env.num_actions))
    assert torch.equal(env.command.vel, before)  # held over the episode
    assert torch.equal(reward_terms.speed_target(env), before[:, 0])  # r_alive = v_target


def test_orientation_and_feet_observations_read_the_pose(env):
    env.reset_all()
    q = obs_terms.base_quat(env)
    assert (q[:, 0] > 0.99).all()  # spawned level, facing +x
    assert reward_terms.quat_error(env) == pytest.approx(torch.linalg.norm(q - torch.tensor([1.0, 0, 0, 0]), dim=1))
    feet = obs_terms.foot_pos_leg(env)(env).view(4, 4, 3)
    assert (feet[..., 2] < -0.15).all() and (feet[..., 2] > -0.35).all()  # below the thigh joints, in the box's z range
    from locomotion.kinematics import LegKinematics

    kin = LegKinematics(env.model, env.info)  # the batched FK of the joint angles: another path to the same feet
    fk = kin.foot_pos(env.state.joint_pos.float()) - kin.hip_pos_b
    torch.testing.assert_close(feet, fk.view(4, 4, 3), atol=2e-3, rtol=0)


def test_quat_error_counts_yaw_and_is_the_same_for_q_and_minus_q(env):
    half = math.radians(30) / 2
    q = torch.tensor([[math.cos(half), 0.0, 0.0, math.sin(half)]])
    env.state.base_quat_w[:1] = q
    e1 = reward_terms.quat_error(env)[0]
    env.state.base_quat_w[:1] = -q
    e2 = reward_terms.quat_error(env)[0]
    assert e1 == pytest.approx(e2) and e1 == pytest.approx(2 * math.sin(half / 2), rel=1e-4)  # |q - 1|


def test_velocity_error_is_zero_at_v_target_and_power_is_signed(env):
    env.state.base_lin_vel_b[:, 0] = env.command.vel[:, 0]
    assert reward_terms.lin_vel_x_error(env) == pytest.approx(torch.zeros(4), abs=1e-7)
    env.state.base_lin_vel_b[:, 0] += 0.2
    assert reward_terms.lin_vel_x_error(env) == pytest.approx(torch.full((4,), 0.2), abs=1e-6)
    env.state.joint_torque[:] = 2.0
    env.state.joint_vel[:] = -1.0
    assert reward_terms.joint_power(env) == pytest.approx(torch.full((4,), -24.0))  # braking: negative


@pytest.mark.parametrize(
    "experiment, kind, kp", [("seed001_joint_space", "joint_position", 55.0), ("seed001_torque", "torque", None)]
)
def test_the_baselines_change_only_the_action_space(experiment, kind, kp):
    cfg = make_train_cfg([f"+experiment={experiment}", *SMALL])
    assert cfg.task.actions.kind == kind and cfg.task.name == "velocity_seed001" and cfg.sim.decimation == 5
    if kp is not None:
        assert dict(cfg.robot.kp) == {".*": kp}
    e = LocomotionEnv(cfg)
    e.step(torch.zeros(4, e.num_actions))
    assert e.get_observations()["policy"].shape == (4, 59)
