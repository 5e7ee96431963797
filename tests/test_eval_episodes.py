"""scenario=episodes: one training episode per robot, its end and what was read of it."""
import dataclasses
import math

import pytest
import torch

from locomotion.envcfg import load_env_cfg, make_env_cfg
from locomotion.eval.config import EvaluateCfg
from locomotion.eval.episodes import evaluate_episodes


def zero_policy(obs):
    return torch.zeros(obs["policy"].shape[0], 12)


def cfg_of(**overrides):
    return load_env_cfg(make_env_cfg(num_envs=4, **{"sim.num_threads": 1, "task.episode_length_s": 2.0, **overrides}))


def settings():
    return EvaluateCfg(checkpoint="x", envs_per_command=3, num_threads=1, seed=0)


def test_a_standing_robot_lives_the_whole_episode_level_on_all_feet_and_does_not_move():
    r = evaluate_episodes(zero_policy, cfg_of(), settings())
    assert r["envs"] == 3 and r["fall_rate"] == 0.0
    assert r["episode_s"] == pytest.approx(2.0)
    assert abs(r["mean_pitch_deg"]) < 2.0 and r["mean_abs_roll_deg"] < 2.0
    assert min(r["contact_fraction"]) > 0.95  # all feet down (the spawn drop is the first few steps in the air)
    assert r["action_rate"] == 0.0  # the same (zero) action every step
    assert abs(r["forward_speed_m_s"]) < 0.05 and abs(r["progress_m"]) < 0.05
    assert math.isnan(r["drift_per_m"])  # no distance covered: no drift per metre


def test_a_termination_ends_the_episode_as_a_fall_at_its_step():
    # a pitch limit of ~0 ends every episode at the first step: a fall after one policy step
    tc = cfg_of()
    tc.task.terminations["bad_orientation"].params = {"max_roll_rad": 1e-9, "max_pitch_rad": 1e-9}
    r = evaluate_episodes(zero_policy, tc, dataclasses.replace(settings(), envs_per_command=2))
    assert r["fall_rate"] == 1.0
    assert r["episode_s"] == pytest.approx(tc.sim.timestep_s * tc.sim.decimation)


def test_a_stochastic_policy_samples_its_actions_and_a_deterministic_one_does_not(tiny_run):
    from locomotion.learn.io.policy import load_checkpoint, probe_env

    _, env = probe_env(tiny_run / "model_0.pt")
    obs = env.get_observations()
    det, _ = load_checkpoint(tiny_run / "model_0.pt")
    sto, _ = load_checkpoint(tiny_run / "model_0.pt", stochastic=True)
    with torch.inference_mode():
        assert torch.equal(det(obs), det(obs))
        a, b = sto(obs), sto(obs)
    assert not torch.equal(a, b)
    assert (a - det(obs)).abs().mean() > 0.1  # the initial std is 1: samples sit far from the mean
