"""scenario=robustness: its rows' physics (widened ranges, the model variant), its pushes and their falls."""
import math

import pytest
import torch

from locomotion.envcfg import load_env_cfg, make_env_cfg
from locomotion.errors import ConfigError
from locomotion.eval import robustness as rb
from locomotion.eval import velocity_grid as vg

STAND = [("stand", 0.0, 0.0, 0.0)]


def zero_policy(obs):
    return torch.zeros(obs["policy"].shape[0], 12)


def cfg():
    return load_env_cfg(make_env_cfg(num_envs=1, **{"sim.num_threads": 1}))


def test_widened_ranges_keep_their_centre_and_stay_physical():
    rz = rb.randomization_preset("robust")
    w = rb.widened(rz, 1.5)
    for key in ("friction", "added_base_mass_kg", "link_inertia_scale", "imu_gyro_bias_rad_s"):
        (lo, hi), (wlo, whi) = getattr(rz, key), getattr(w, key)
        assert (wlo + whi) / 2 == pytest.approx((lo + hi) / 2) and whi - wlo == pytest.approx(1.5 * (hi - lo)), key
    assert w.joint_damping_Nms_rad == [0.0, 1.25]  # [-0.25, 1.25] clamped: damping is never negative
    assert rb.widened(rz, 10.0).link_mass_scale[0] > 0  # a scale stays > 0
    assert w.push_interval_s == rz.push_interval_s and rb.without_pushes(w).push_interval_s is None


def test_an_unknown_preset_is_refused_naming_the_key():
    with pytest.raises(ConfigError, match=r"^model_variant: no randomization preset 'nosuch'; available: .*robust"):
        rb.randomization_preset("nosuch", "model_variant")


def test_each_robot_is_pushed_once_at_its_time_by_the_push_speed(monkeypatch):
    made, seen = vg.eval_env, {}

    def eval_env(*a, **kw):
        env = made(*a, **kw)
        seen["env"] = env
        return env

    monkeypatch.setattr(vg, "eval_env", eval_env)
    n, steps, dt = 6, 300, 0.02
    at, direction = vg._push_schedule(n, steps, dt, settle_s=1.0, seed=1)
    assert torch.all(at * dt >= 2.0) and torch.all(at * dt <= steps * dt - vg.PUSH_WINDOW_S)
    torch.testing.assert_close(torch.linalg.norm(direction, dim=1), torch.ones(n))
    assert at.unique().numel() > 1  # random times, not one moment for all

    gentle = vg.evaluate_velocity_grid(zero_policy, cfg(), envs_per_command=4, episode_length_s=6.0, num_threads=1,
                                       commands=STAND, push_m_s=0.3)
    hard = vg.evaluate_velocity_grid(zero_policy, cfg(), envs_per_command=4, episode_length_s=6.0, num_threads=1,
                                     commands=STAND, push_m_s=4.0)
    assert gentle["summary"]["push_fall_rate"] == 0.0 and gentle["summary"]["fall_rate"] == 0.0
    assert hard["summary"]["push_fall_rate"] > 0.0  # a standing robot does not take a 4 m/s shove
    assert hard["summary"]["push_fall_rate"] == hard["summary"]["fall_rate"]  # no fall came before its push
    nominal = vg.evaluate_velocity_grid(zero_policy, cfg(), envs_per_command=4, episode_length_s=6.0, num_threads=1,
                                        commands=STAND)
    assert "push_fall_rate" not in nominal["summary"]
    # the gentle push shows in the tracking error of a robot commanded to stand still
    assert gentle["summary"]["yaw_rate_error_rad_s"] >= 0 and (
        gentle["rows"][0]["lin_vel_error_m_s"] > nominal["rows"][0]["lin_vel_error_m_s"] + 0.002)


def test_a_fall_long_after_its_push_is_not_the_pushs():
    fell = torch.tensor([True, True, True, False])
    fell_at = torch.tensor([100, 260, 99, -1])
    push_at = torch.tensor([100, 100, 100, 100])
    assert vg._push_falls(fell, fell_at, push_at, dt=0.02).tolist() == [True, False, False, False]  # 3 s = 150 steps


def test_the_model_variant_reaches_the_physics():
    from locomotion.eval.envs import eval_env

    env = eval_env(cfg(), num_envs=3, duration_s=1.0, seed=0, threads=1,
                   randomization=rb.randomization_preset("go1_model_variant", "model_variant"))
    m = env.sim.batch.get_model(2)
    dofs = env.info.qvel_adr
    assert m.dof_damping[dofs].tolist() == [1.0] * 12 and m.dof_frictionloss[dofs] == pytest.approx([0.3] * 12)
    assert not math.isclose(m.body_mass[env.info.base_body_id], env.model.body_mass[env.info.base_body_id])


def test_sim2sim_model_variant_reaches_the_plain_mujoco_model_and_pushes_topple_a_robot(tiny_run):
    import numpy as np

    from locomotion.deploy import robustness as dr
    from locomotion.deploy import scenarios as ds
    from locomotion.deploy.policy import OnnxPolicy
    from locomotion.deploy.runner import Sim2Sim, apply_model_variant

    policy = OnnxPolicy(tiny_run / "exported/policy.onnx")
    cfg = ds.Sim2SimCfg(envs_per_command=1, episode_length_s=6.0, **dr.ROBUSTNESS_VARIANT)
    sim = Sim2Sim(policy, 2)
    mass0 = sim.model.body_mass.copy()
    applied = apply_model_variant(sim, cfg)
    dofs = sim.index.qvel_adr
    assert applied == dr.ROBUSTNESS_VARIANT
    assert np.all(sim.model.dof_damping[dofs] == 1.0) and np.allclose(sim.model.dof_frictionloss[dofs], 0.3)
    ratio = sim.model.body_mass[1:] / mass0[1:]
    assert np.all((ratio >= 0.85) & (ratio <= 1.15)) and ratio.std() > 0.02  # each body its own draw
    out = dr.robustness(policy, ds.Sim2SimCfg(envs_per_command=1, episode_length_s=6.0, push_velocities_m_s=[4.0]))
    nominal, push, variant = out["rows"]
    assert [r["row"] for r in out["rows"]] == ["nominal", "push 4 m/s", "model variant"]
    assert "push_fall_rate" not in nominal and push["push_fall_rate"] > 0  # 4 m/s topples an untrained policy
    assert variant["model_variant"]["joint_damping_Nms_rad"] == 1.0
