"""Seed 003 as written: R2 as roll and pitch, R3 signed, the SAC preset's section 4.2 settings and its
cosine-annealed learning rate with warm restarts."""

from __future__ import annotations

import math
from types import SimpleNamespace

import pytest
import torch

from locomotion import math as lm
from locomotion.learn.sac.lr_schedule import CosineWarmRestarts
from locomotion.schemas import make_train_cfg
from locomotion.terms import rewards


def _tilted(roll_rad: float, pitch_rad: float, dt: float = 0.02):
    # q = q_pitch * q_roll (ZYX with no yaw)
    cr, sr, cp, sp = math.cos(roll_rad / 2), math.sin(roll_rad / 2), math.cos(pitch_rad / 2), math.sin(pitch_rad / 2)
    q = torch.tensor([[cr * cp, sr * cp, cr * sp, -sr * sp]])
    return SimpleNamespace(state=SimpleNamespace(base_quat_w=q), step_dt=dt)


def test_r2_is_the_steps_absolute_roll_plus_pitch_in_radians_whatever_the_sign():
    for roll, pitch in [(0.1, -0.05), (-0.1, 0.05), (0.0, 0.0)]:
        env = _tilted(roll, pitch)
        torch.testing.assert_close(lm.roll_pitch_from_quat(env.state.base_quat_w), torch.tensor([[roll, pitch]]))
        per_step = rewards.roll_pitch_step(env) * env.step_dt  # what weight x dt multiplies by w2
        torch.testing.assert_close(per_step, torch.tensor([abs(roll) + abs(pitch)]))


def test_r3_is_signed_power_times_the_step_positive_when_driving_negative_when_braking():
    cfg = make_train_cfg(["+experiment=hexapod_seed003"])
    assert cfg.task.rewards.r3_energy.func == "joint_power"
    r3 = rewards.joint_power
    torque = torch.tensor([[2.0] * 18, [2.0] * 18])
    vel = torch.tensor([[1.5] * 18, [-1.5] * 18])  # driving, then braking
    env = SimpleNamespace(state=SimpleNamespace(joint_torque=torque, joint_vel=vel))
    dt = 0.02
    torch.testing.assert_close(r3(env) * dt, torch.tensor([18 * 3.0 * dt, -18 * 3.0 * dt]))
    # weighted -18.75 as the seed's - w3 R3: driving costs, braking pays
    assert cfg.task.rewards.r3_energy.weight == -18.75
    assert rewards.mechanical_power(env).tolist() == [54.0, 54.0]  # the absolute reading (section 22) does not


def test_the_seed_preset_is_sac_with_its_section_4_2_settings_and_ppo_is_a_named_variant():
    cfg = make_train_cfg(["+experiment=hexapod_seed003"])
    a = cfg.algo
    assert a.name == "sac" and list(a.actor_hidden_dims) == [512, 512] == list(a.critic_hidden_dims)
    assert a.activation == "relu" and a.sac_options.lr_restart_period_steps == 1_500_000
    s = a.sac
    assert (s.learning_rate, s.batch_size, s.buffer_size, s.learning_starts) == (3e-4, 100, 1_000_000, 5000)
    assert s.target_entropy == -18.0 and cfg.task.rewards.termination.weight == 0.0
    r = cfg.task.rewards
    assert (r.r2_rotation.func, r.r2_rotation.weight) == ("roll_pitch_step", -65.764)
    yaw = make_train_cfg(["+experiment=hexapod_seed003", "task=hexapod_seed003_yaw_rate"]).task.rewards
    assert yaw.r2_rotation.func == "yaw_rotation" and yaw.r2_rotation.weight == -65.764
    assert make_train_cfg(["+experiment=hexapod_seed003_ppo"]).algo.name == "ppo"


def test_the_seed_observation_is_61_values_and_5_previous_of_54():
    from locomotion.env import LocomotionEnv

    env = LocomotionEnv(make_train_cfg(["+experiment=hexapod_seed003", "num_envs=2", "sim.num_threads=1"]))
    assert env.get_observations()["policy"].shape == (2, 61 + 5 * 54)  # 331; the seed's 348 is not broken down


def test_cosine_warm_restarts_falls_from_the_peak_to_zero_and_restarts_each_period():
    s = CosineWarmRestarts(3e-4, 1000)
    assert s.at(0) == pytest.approx(3e-4) and s.at(500) == pytest.approx(1.5e-4) and s.at(999) < 1e-9
    assert s.at(1000) == pytest.approx(3e-4) and s.at(2500) == pytest.approx(1.5e-4)
    steps = iter([0, 250])
    s.clock = lambda: next(steps)
    assert s(1.0) == pytest.approx(3e-4) and s(0.3) == pytest.approx(3e-4 * (1 + math.cos(math.pi / 4)) / 2)


def test_a_sac_run_applies_the_schedule_to_actor_critics_and_entropy(tmp_path):
    from locomotion.learn.sac import sac

    cfg = make_train_cfg(
        [
            "algo=sac",
            "quick_check=false",
            "num_envs=4",
            "algo.num_steps_per_env=4",
            "sim.num_threads=1",
            "torch_threads=1",
            "algo.sac.batch_size=16",
            "algo.sac.learning_starts=8",
            "algo.sac.buffer_size=200",
            "algo.actor_hidden_dims=[16]",
            "algo.critic_hidden_dims=[16]",
            "algo.sac_options.lr_restart_period_steps=64",
            "max_iterations=2",
            "export=false",
        ]
    )
    progress = sac.build(cfg, tmp_path / "run")
    progress.learn(2, None)  # 32 transitions: half a period
    m = progress.model_
    expect = CosineWarmRestarts(3e-4, 64).at(m.num_timesteps)
    for opt in (m.actor.optimizer, m.critic.optimizer, m.ent_coef_optimizer):
        assert opt.param_groups[0]["lr"] == pytest.approx(expect, rel=0.2)
    assert opt.param_groups[0]["lr"] < 2.5e-4


def test_steering_biases_the_observed_yaw_by_minus_the_offset_wrapped():
    from locomotion.terms.observations import yaw_in_episode_frame

    yaw = torch.tensor([0.0, 0.2, 3.1])
    q = torch.stack([torch.cos(yaw / 2), torch.zeros(3), torch.zeros(3), torch.sin(yaw / 2)], 1)
    env = SimpleNamespace(state=SimpleNamespace(base_quat_w=q), command=SimpleNamespace(frame_yaw_rad=torch.zeros(3)))
    torch.testing.assert_close(yaw_in_episode_frame(env)[:, 0], yaw)
    # a walker holding its observed yaw at 0 is turned to +0.2 rad: at yaw 0.2 it observes 0
    steered = yaw_in_episode_frame(env, steer_rad=0.2)[:, 0]
    torch.testing.assert_close(steered, torch.tensor([-0.2, 0.0, 2.9]))
    torch.testing.assert_close(yaw_in_episode_frame(env, steer_rad=-0.3)[2:, 0], torch.tensor([3.4 - 2 * math.pi]))


def test_drift_is_measured_across_the_start_heading_from_the_first_position():
    import importlib.util
    from pathlib import Path

    path = Path(__file__).parents[1] / "benchmarks" / "hexapod_forward.py"
    spec = importlib.util.spec_from_file_location("hexapod_forward", path)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    # a robot starting at (1, 1) heading 90 degrees, walking 2 m along its heading and drifting 0.5 m to its right
    xy = torch.tensor([[[1.0, 1.0]], [[1.5, 3.0]]])
    p = mod.in_frame(xy, torch.tensor([math.pi / 2]))
    torch.testing.assert_close(p[-1, 0], torch.tensor([2.0, -0.5]))


def test_the_forward_walker_stages_fix_the_bits_and_the_fine_tune_starts_from_a_sac_checkpoint(tmp_path):
    from locomotion.learn.sac import sac

    s1 = make_train_cfg(["+experiment=hexapod_seed003_forward"])
    assert list(s1.task.commands.directions) == ["forward"] and s1.task.commands.direction_change_prob == 0.0
    s2 = make_train_cfg(["+experiment=hexapod_seed003_forward_finetune"])
    w = [s2.task.rewards[k].weight for k in ("direction_progress", "direction_sideways", "r2_rotation", "r3_energy")]
    assert w == [6000.0, -100.0, -3000.0, -150.0] and s2.algo == s1.algo
    tiny = [
        "quick_check=false",
        "num_envs=4",
        "algo.num_steps_per_env=2",
        "sim.num_threads=1",
        "torch_threads=1",
        "algo.sac.batch_size=8",
        "algo.sac.learning_starts=8",
        "algo.sac.buffer_size=100",
        "algo.sac.gradient_steps=1",
        "algo.actor_hidden_dims=[16,16]",
        "algo.critic_hidden_dims=[16,16]",
        "export=false",
        "max_iterations=2",
    ]
    run1 = tmp_path / "s1"
    sac.train(make_train_cfg(["+experiment=hexapod_seed003_forward", *tiny]), run1)
    ck = str(run1 / "model_1.pt")
    p2 = sac.build(
        make_train_cfg(["+experiment=hexapod_seed003_forward_finetune", *tiny, f"init_from={ck}"]), tmp_path / "s2"
    )
    saved = torch.load(ck, weights_only=False)
    for k, v in saved["sb3"]["parameters"]["policy"].items():
        torch.testing.assert_close(p2.model_.policy.state_dict()[k], v)
    assert p2.model_.num_timesteps == 0 and p2.iteration == 0  # a new run: counters from zero


_TINY_BRANCH = [
    "quick_check=false",
    "num_envs=4",
    "algo.num_steps_per_env=2",
    "sim.num_threads=1",
    "torch_threads=1",
    "algo.sac.batch_size=8",
    "algo.sac.learning_starts=8",
    "algo.sac.buffer_size=100",
    "algo.sac.gradient_steps=1",
    "algo.actor_hidden_dims=[16,16]",
    "algo.critic_hidden_dims=[16,16]",
    "algo.sac_options.side_branch_width=4",
    "export=false",
    "max_iterations=4",
]


def _actor_weights(model):
    a = model.actor
    return [w.detach().clone() for w in (a.latent_pi[0].weight, a.latent_pi[2].weight, a.mu.weight, a.log_std.weight)]


def test_the_side_branch_is_frozen_in_simulation_and_the_main_branch_when_it_adapts(tmp_path):
    from locomotion.learn.sac import sac

    p1 = sac.build(make_train_cfg(["+experiment=hexapod_seed003_forward", *_TINY_BRANCH]), tmp_path / "s1")
    assert [m.out_features for m in p1.model_.actor.latent_pi if isinstance(m, torch.nn.Linear)] == [20, 20]
    assert [m.out_features for m in p1.policy.mlp if isinstance(m, torch.nn.Linear)][:2] == [20, 20]  # export
    l0, l1, mu, _ = before = _actor_weights(p1.model_)
    assert l1[:16, 16:].abs().sum() == 0 and l1[16:, :16].abs().sum() == 0 and mu[:, 16:].abs().sum() == 0
    p1.learn(4, None)
    after = _actor_weights(p1.model_)
    torch.testing.assert_close(after[0][16:], before[0][16:])  # side: unchanged
    torch.testing.assert_close(after[1][16:], before[1][16:])
    torch.testing.assert_close(after[2][:, 16:], before[2][:, 16:])
    assert not torch.equal(after[0][:16], before[0][:16]) and not torch.equal(after[2][:, :16], before[2][:, :16])
    assert after[1][:16, 16:].abs().sum() == 0 and after[1][16:, :16].abs().sum() == 0  # no weights across
    p1.save()
    ck = sorted((tmp_path / "s1").glob("model_*.pt"))[-1]
    p2 = sac.build(
        make_train_cfg(
            ["+experiment=hexapod_seed003_adapt_side", *_TINY_BRANCH, f"init_from={ck}", "max_iterations=4"]
        ),
        tmp_path / "s2",
    )
    start = _actor_weights(p2.model_)
    for s, a in zip(start, after, strict=True):
        torch.testing.assert_close(s, a)  # the stage's weights
    bias_mu = p2.model_.actor.mu.bias.detach().clone()
    p2.learn(4, None)
    end = _actor_weights(p2.model_)
    torch.testing.assert_close(end[0][:16], start[0][:16])  # main: frozen, momentum and all
    torch.testing.assert_close(end[1][:16], start[1][:16])
    torch.testing.assert_close(end[2][:, :16], start[2][:, :16])
    torch.testing.assert_close(p2.model_.actor.mu.bias, bias_mu)
    assert not torch.equal(end[2][:, 16:], start[2][:, 16:])  # the side learns
    assert end[1][:16, 16:].abs().sum() == 0 and end[1][16:, :16].abs().sum() == 0


def test_the_adaptation_world_has_its_gravity_and_stiffer_servos():
    from locomotion.env import LocomotionEnv

    cfg = make_train_cfg(["+experiment=hexapod_seed003_adapt_side", "num_envs=1", "sim.num_threads=1"])
    env = LocomotionEnv(cfg)
    assert env.sim.model.opt.gravity[2] == pytest.approx(-10.79)
    base = LocomotionEnv(make_train_cfg(["+experiment=hexapod_seed003_forward", "num_envs=1", "sim.num_threads=1"]))
    assert base.sim.model.opt.gravity[2] == pytest.approx(-9.81)
    assert make_train_cfg(["+experiment=hexapod_seed003_adapt_main"]).algo.sac_options.train_branch == "main"
