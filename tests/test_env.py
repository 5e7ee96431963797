"""The env's physics on the Go1-class robot; its semantics (observation layout, time-outs, resets, commands) on
the tiny robot (tests/tiny_robot.py)."""
import math

import numpy as np
import pytest
import torch

import yaml

from locomotion.env import LocomotionEnv
from locomotion.envcfg import CONF_DIR
from locomotion.state import EnvState
from tests.tiny_robot import NUM_JOINTS as J
from tests.tiny_robot import NUM_LEGS

# conf/sim/*.yaml as env overrides: the robot must stand at every physics rate a preset offers
PHYSICS = {p.stem: {f"sim.{k}": v for k, v in yaml.safe_load(p.read_text()).items()}
           for p in sorted((CONF_DIR / "sim").glob("*.yaml"))}


@pytest.mark.parametrize("physics", sorted(PHYSICS))
def test_stands_for_5_s_under_zero_action(env_cfg, physics):
    env = LocomotionEnv(env_cfg(num_envs=16, **PHYSICS[physics]))
    zeros = torch.zeros(env.num_envs, env.num_actions)
    steps = int(5.0 / env.step_dt)
    for _ in range(steps):
        _, _, done, _ = env.step(zeros)
        assert not done.any(), "a standing robot terminated"
    z = env.state.base_pos_w[:, 2]
    assert torch.all((z - env.info.nominal_base_height_m).abs() < 0.02), z
    assert env.episode_length_buf.min().item() == steps


@pytest.mark.parametrize("physics", sorted(PHYSICS))
def test_standing_feet_carry_the_weight(env_cfg, physics):
    env = LocomotionEnv(env_cfg(num_envs=4, **{"task.reset.joint_vel_noise_rad_s": [0, 0],
                                                "task.reset.base_lin_vel_noise_m_s": [0, 0],
                                                "task.reset.base_ang_vel_noise_rad_s": [0, 0]}, **PHYSICS[physics]))
    for _ in range(int(2.0 / env.step_dt)):
        env.step(torch.zeros(env.num_envs, env.num_actions))
    weight = env.info.total_mass_kg * 9.81
    fz = env.state.foot_force_w[..., 2].sum(1)
    assert torch.allclose(fz, torch.full_like(fz, weight), rtol=0.03), (fz, weight)
    assert env.state.foot_contact.all()


def test_observation_shapes_and_dtypes(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg())
    obs = env.get_observations()
    assert obs["policy"].shape == (8, 3 + 3 + 3 + 3 + 3 * J)
    assert obs["critic"].shape == (8, 12 + 3 * J + 1 + NUM_LEGS)
    for _ in range(3):
        obs, rew, done, extras = env.step(torch.randn(8, J))
    for v in obs.values():
        assert v.dtype == torch.float32 and torch.isfinite(v).all()
    assert rew.shape == (8,) and rew.dtype == torch.float32
    assert done.shape == (8,) and done.dtype == torch.bool
    assert extras["time_outs"].shape == (8,)


def test_seed000_preset_has_48_dim_policy_obs(env_cfg):
    from locomotion.envcfg import make_env_cfg
    env = LocomotionEnv(make_env_cfg(task="velocity_seed000", num_envs=4, **{"sim.num_threads": 1}))
    assert env.get_observations()["policy"].shape == (4, 48)


def test_time_out_exactly_at_the_limit(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(**{"task.episode_length_s": 0.5}))
    zeros = torch.zeros(8, J)
    for i in range(1, env.max_episode_length):
        _, _, done, extras = env.step(zeros)
        assert not done.any() and not extras["time_outs"].any(), f"early done at step {i}"
    _, _, done, extras = env.step(zeros)
    assert done.all() and extras["time_outs"].all()
    assert (env.episode_length_buf == 0).all()


def test_terminated_env_restarts_at_spawn(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg())
    zeros = torch.zeros(8, J)
    env.step(zeros)
    b = env.info.base_qpos_adr
    env.sim.qpos[3, b + 3:b + 7] = torch.tensor([0.0, 1.0, 0.0, 0.0], dtype=torch.float64)  # upside down
    env.sim.batch.forward()
    _, _, done, extras = env.step(zeros)
    assert done[3] and not extras["time_outs"][3]
    assert done.sum() == 1
    assert env.episode_length_buf[3] == 0
    assert env.state.projected_gravity_b[3, 2] < -0.9  # upright again
    assert abs(env.state.base_pos_w[3, 2].item() - env.info.init_base_height_m) < 0.01


def test_unstable_env_is_reset_and_counted(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg())
    env.step(torch.zeros(8, J))
    env.sim.qvel[2, :] = float("nan")
    env.sim.qvel[5, 0] = 1e6
    obs, rew, done, extras = env.step(torch.zeros(8, J))
    assert done[2] and done[5] and done.sum() == 2
    assert extras["time_outs"][2] and extras["time_outs"][5]  # truncations, not the policy's failure
    assert all(torch.isfinite(v).all() for v in obs.values()) and torch.isfinite(rew).all()
    assert sum(env.fault_counts.values()) >= 2
    assert any(k.startswith("Faults/") for k in extras["log"])
    assert torch.isfinite(env.sim.qvel).all()


def test_commands_respect_ranges_and_standing(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=256, **{"task.commands.lin_vel_x": [0.2, 0.5],
                                                  "task.commands.heading_command": False,
                                                  "task.commands.standing_fraction": 0.5,
                                                  "task.commands.turn_in_place_fraction": 0.0}))
    v = env.command.vel
    moving = ~env.command.standing
    assert torch.all(v[moving, 0] >= 0.2) and torch.all(v[moving, 0] <= 0.5)
    assert torch.all(v[env.command.standing] == 0)
    assert 0.35 < env.command.standing.float().mean() < 0.65


def test_heading_mode_turns_towards_heading(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(**{"task.reset.yaw_rad": [0, 0], "task.commands.heading_command": True}))
    env.command.heading_rad[:] = 0.5
    env.command.update(env.step_dt, env.state.base_quat_w)
    assert torch.allclose(env.command.vel[~env.command.standing, 2], torch.tensor(0.25), atol=0.02)


def test_turn_in_place_fraction_zeroes_linear_commands(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=400, **{"task.commands.turn_in_place_fraction": 0.5,
                                                  "task.commands.standing_fraction": 0.0,
                                                  "task.commands.lin_vel_x": [0.5, 1.0]}))
    v = env.command.vel
    turning = (v[:, :2] == 0).all(1)
    assert 0.4 < turning.float().mean() < 0.6
    assert torch.all(v[turning, 2] != 0)


def test_turn_in_place_min_rate_bounds_in_place_yaw(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=400, **{"task.commands.turn_in_place_fraction": 0.5,
                                                  "task.commands.turn_in_place_min_rad_s": 0.6,
                                                  "task.commands.standing_fraction": 0.0,
                                                  "task.commands.lin_vel_x": [0.5, 1.0]}))
    v = env.command.vel
    turning = (v[:, :2] == 0).all(1)
    yaw = v[turning, 2]
    assert torch.all(yaw.abs() >= 0.6 - 1e-6) and torch.all(yaw.abs() <= 1.0 + 1e-6)
    assert 0.3 < (yaw > 0).float().mean() < 0.7          # both directions
    walking_yaw = v[~turning, 2]
    assert (walking_yaw.abs() < 0.6).any()               # walking commands keep the full range


def test_sidestep_fraction_commands_pure_lateral_velocities_of_at_least_the_min(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=400, **{"task.commands.sidestep_fraction": 0.5,
                                                  "task.commands.sidestep_min_m_s": 0.3,
                                                  "task.commands.turn_in_place_fraction": 0.0,
                                                  "task.commands.standing_fraction": 0.0}))
    v = env.command.vel
    side = (v[:, 0] == 0) & (v[:, 2] == 0) & (v[:, 1] != 0)
    assert 0.4 < side.float().mean() < 0.6
    assert torch.all(v[side, 1].abs() >= 0.3 - 1e-6) and torch.all(v[side, 1].abs() <= 0.5 + 1e-6)
    assert 0.3 < (v[side, 1] > 0).float().mean() < 0.7   # both directions
    assert torch.all(v[~side, 2] != 0)                    # the others keep their sampled yaw rates


def test_sidesteps_stay_inside_a_forward_only_range(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=200, **{"task.commands.sidestep_fraction": 1.0,
                                                  "task.commands.turn_in_place_fraction": 0.0,
                                                  "task.commands.standing_fraction": 0.0,
                                                  "task.commands.lin_vel_x": [0.2, 0.5]}))
    v = env.command.vel
    assert torch.all(v[:, 0] == 0.2) and torch.all(v[:, 2] == 0)   # the slowest forward speed the range has


def test_turn_in_place_min_rate_respects_a_one_sided_range(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=200, **{"task.commands.turn_in_place_fraction": 1.0,
                                                  "task.commands.turn_in_place_min_rad_s": 0.5,
                                                  "task.commands.standing_fraction": 0.0,
                                                  "task.commands.ang_vel_z": [0.1, 0.3]}))
    yaw = env.command.vel[:, 2]
    assert torch.all((yaw >= 0.1 - 1e-6) & (yaw <= 0.3 + 1e-6))  # the min is capped by the range
    assert torch.all(yaw >= 0.3 - 1e-6)                          # ... at its largest magnitude
