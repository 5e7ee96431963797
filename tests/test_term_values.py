"""Terms and their managers against values worked out by hand: observation noise, clip and scale, the
joint-position action and the fall thresholds on the tiny robot (tests/tiny_robot.py), and the velocity grid's
error for a Go1 that stands."""

import math

import pytest
import torch

from locomotion.env import LocomotionEnv
from locomotion.terms import terminations as T
from tests.tiny_robot import NUM_JOINTS


def test_an_observation_is_clipped_then_scaled_and_its_noise_stays_in_the_actor(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=64, **{"task.observations.policy.terms.base_lin_vel.scale": 2.0,
                                                "task.observations.policy.terms.base_lin_vel.noise": 0.1,
                                                "task.observations.policy.terms.base_lin_vel.clip": 0.5,
                                                "task.observations.critic.terms.base_lin_vel.scale": 2.0,
                                                "task.observations.critic.terms.base_lin_vel.noise": 0.1}))
    env.state.base_lin_vel_b[:] = torch.tensor([0.3, -2.0, 0.0])
    pol, cri = env.obs_manager.term_slices("policy")["base_lin_vel"], env.obs_manager.term_slices("critic")["base_lin_vel"]
    env.set_observation_noise(False)
    clean = env.obs_manager.compute(env)
    assert torch.allclose(clean["policy"][:, pol], torch.tensor([0.6, -1.0, 0.0]).expand(64, 3))
    env.set_observation_noise(True)
    a, b = env.obs_manager.compute(env), env.obs_manager.compute(env)
    err = (a["policy"][:, pol] - clean["policy"][:, pol]) / 2.0  # back in m/s: uniform noise of amplitude 0.1
    assert err[:, 0].abs().max() <= 0.1 + 1e-6 and err[:, 0].std() > 0.04  # U(-0.1, 0.1): std 0.058
    assert (err[:, 1] <= 1e-6).all()  # -2.0 + noise is clipped at -0.5 whatever the noise
    assert not torch.equal(a["policy"], b["policy"])  # fresh noise every step
    assert torch.equal(a["critic"], b["critic"]) and torch.equal(a["critic"][:, cri], clean["critic"][:, cri])


def test_joint_position_targets_are_the_homing_pose_plus_scale_times_the_clipped_action(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=2, **{"task.actions.clip": 2.0}))
    term = env.action_term
    a = torch.zeros(2, NUM_JOINTS)
    a[0, 0], a[0, 1], a[1, 2] = 1.0, 5.0, -9.0
    env.step(a)
    want = term.default + term.scale * torch.clamp(a, -2.0, 2.0)
    assert term.scale == env.cfg.robot.action_scale
    assert torch.allclose(env.sim.ctrl[:, term.actuator_ids].float(), want)
    assert torch.equal(term.action, torch.clamp(a, -2.0, 2.0))


def _roll_pitch_quat(roll, pitch):
    cr, sr, cp, sp = math.cos(roll / 2), math.sin(roll / 2), math.cos(pitch / 2), math.sin(pitch / 2)
    return torch.tensor([cr * cp, sr * cp, cr * sp, -sr * sp])  # roll about x, then pitch about y


def test_bad_orientation_fires_just_past_23_degrees_of_roll_and_30_of_pitch(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=4))
    q = env.state.base_quat_w
    for i, (r, p) in enumerate([(math.radians(22.5), 0.0), (math.radians(23.5), 0.0),
                                (0.0, math.radians(29.5)), (0.0, math.radians(30.5))]):
        q[i] = _roll_pitch_quat(r, p)
    assert T.bad_orientation(env).tolist() == [False, True, False, True]


def test_base_too_low_fires_below_its_height_over_the_ground(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=2))
    env.state.base_pos_w[:, 2] = torch.tensor([0.149, 0.151])
    assert T.base_too_low(env, min_height_m=0.15).tolist() == [True, False]


def test_a_standing_robots_tracking_error_is_the_command(env_cfg):
    from locomotion.envcfg import load_env_cfg
    from locomotion.eval.velocity_grid import VELOCITY_GRID, evaluate_velocity_grid
    cfg = load_env_cfg(env_cfg(num_envs=1))
    zero = lambda obs: torch.zeros(obs["policy"].shape[0], 12)
    grid = [c for c in VELOCITY_GRID if c[0] in ("stand", "forward_0.5", "forward_1.0", "left_0.5", "turn_left_1.0")]
    rows = {r["command"]: r for r in evaluate_velocity_grid(zero, cfg, envs_per_command=2, episode_length_s=2.0,
                                                            num_threads=1, commands=grid)["rows"]}
    assert all(r["fall_rate"] == 0.0 for r in rows.values())
    for name, vx, vy, wz in grid:
        assert rows[name]["lin_vel_error_m_s"] == pytest.approx(math.hypot(vx, vy), abs=0.03)
        assert rows[name]["yaw_rate_error_rad_s"] == pytest.approx(abs(wz), abs=0.03)
