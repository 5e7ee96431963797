"""Seed 002 as written: its PPO balance reward and height terminations, its SAC goal settings, and the goal
task's speed limit."""

from __future__ import annotations

from types import SimpleNamespace

import pytest
import torch

from locomotion.schemas import make_train_cfg
from locomotion.terms import rewards, terminations


def _env(vx_b, vy_b=0.0, height_m=0.3):
    n = len(vx_b)
    v = torch.tensor([[x, vy_b, 0.0] for x in vx_b])
    state = SimpleNamespace(base_lin_vel_b=v, base_pos_w=torch.tensor([[1.0, 2.0, height_m]] * n))
    goal = SimpleNamespace(goal_w=torch.tensor([[4.0, 6.0]] * n))
    return SimpleNamespace(state=state, goal=goal, base_height_m=lambda: torch.full((n,), height_m))


def test_the_ppo_terms_read_forward_signed_backward_as_a_penalty_the_goal_distance_and_the_height():
    env = _env([0.5, -0.4])
    torch.testing.assert_close(rewards.forward_vel(env), torch.tensor([0.5, -0.4]))
    torch.testing.assert_close(rewards.forward_speed(env), torch.tensor([0.5, 0.0]))
    torch.testing.assert_close(rewards.backward_speed(env), torch.tensor([0.0, 0.4]))
    torch.testing.assert_close(rewards.distance_to_goal(env), torch.tensor([5.0, 5.0]))  # a 3-4-5 triangle
    torch.testing.assert_close(rewards.height_m(env), torch.tensor([0.3, 0.3]))


def test_the_speed_limit_costs_nothing_below_the_rated_speed_and_the_square_of_the_excess_above():
    env = _env([0.6, 2.0, 3.0], vy_b=0.8)  # |v| = 1.0, 2.154, 3.105
    r = rewards.speed_over_limit(env, max_speed_m_s=1.0)
    assert r[0] == pytest.approx(0.0, abs=1e-6)
    assert r[1] == pytest.approx(((2.0**2 + 0.8**2) ** 0.5 - 1.0) ** 2, rel=1e-5)
    assert r[2] == pytest.approx(((3.0**2 + 0.8**2) ** 0.5 - 1.0) ** 2, rel=1e-5)


def test_height_terminations_end_a_base_too_low_or_too_high_and_not_one_between():
    for h, low, high in [(0.15, True, False), (0.32, False, False), (0.55, False, True)]:
        env = _env([0.0], height_m=h)
        assert terminations.base_too_low(env, min_height_m=0.2).tolist() == [low]
        assert terminations.base_too_high(env, max_height_m=0.5).tolist() == [high]


def test_the_seed_presets_run_its_ppo_and_sac_settings():
    ppo = make_train_cfg(["+experiment=seed002_ppo"])
    assert ppo.num_envs == 16 and ppo.algo.ppo.learning_rate == 3e-4 and ppo.algo.obs_normalization
    assert 16 * ppo.algo.num_steps_per_env // ppo.algo.ppo.num_mini_batches == 64  # SB3's batch_size
    assert ppo.max_iterations * 16 * ppo.algo.num_steps_per_env >= 100_000
    w = {k: v.weight for k, v in ppo.task.rewards.items()}
    assert w == {
        "forward_speed": 0.5,
        "height_m": 1.0,
        "upright": 2.0,
        "forward_vel": 0.8,
        "distance_to_goal": -5.0,
        "backward_speed": -10.0,
    }
    assert {"bad_orientation", "base_too_low", "base_too_high"} <= set(ppo.task.terminations)
    sac = make_train_cfg(["+experiment=seed002_sac"])
    assert sac.num_envs == 48 and (sac.algo.sac.learning_rate, sac.algo.sac.batch_size) == (1e-4, 256)
    assert sac.algo.sac.buffer_size == 1_000_000 and sac.algo.sac.tau == 0.005
    assert round(sac.task.episode_length_s / (sac.sim.timestep_s * sac.sim.decimation)) == 4000
    w = {k: v.weight for k, v in sac.task.rewards.items() if v.weight}
    assert w == {"forward_speed": 0.6, "goal_progress": 1.2, "upright": 0.5, "action_l2": -0.001}


def test_the_balance_env_ends_an_episode_when_the_base_is_lifted_too_high():
    from locomotion.env import LocomotionEnv

    env = LocomotionEnv(make_train_cfg(["+experiment=seed002_ppo", "num_envs=2", "sim.num_threads=1"]))
    env.step(torch.zeros(2, env.num_actions))
    b = env.info.base_qpos_adr
    env.sim.qpos[1, b + 2] += 0.4  # lifted 0.4 m: over the 0.5 m limit
    env.sim.batch.forward()
    _, _, done, extras = env.step(torch.zeros(2, env.num_actions))
    assert done.tolist() == [False, True] and extras["terminated"][1]
