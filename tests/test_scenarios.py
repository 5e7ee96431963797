"""Evaluation scenarios: placement on terrain, goal tests, pushes and friction rows act on the physics."""
import math

import pytest
import torch
from omegaconf import OmegaConf

from locomotion import math as lm
from locomotion.eval import scenarios
from locomotion.errors import ConfigError
from locomotion.eval.config import EvaluateCfg, validate_evaluate
from locomotion.envcfg import load_env_cfg, make_env_cfg


def standing_policy(obs):
    return torch.zeros(obs["policy"].shape[0], 12)


def train_cfg():
    return load_env_cfg(make_env_cfg(num_envs=4, **{"sim.num_threads": 1}))


def stairs_env(m, h=0.12):
    t = scenarios._tile_cfg(train_cfg(), "pyramid_stairs", 0.0, params={"step_height_min_m": h, "step_height_max_m": h})
    return scenarios._make_env(train_cfg(), m, t, duration_s=5.0, seed=0, threads=1)


def test_place_stands_robots_on_the_ground_at_the_given_pose_and_goals_read_the_stairs():
    env = stairs_env(2)
    centre = torch.as_tensor(env.terrain.origins_w[0, 0, :2], dtype=torch.float32)
    top = float(env.terrain.height_range[1])
    assert top == pytest.approx(0.12 * 10)  # ten 12 cm steps on an 8 m tile
    xy = torch.stack([centre, centre + torch.tensor([4.3, 0.0])])
    yaw = torch.tensor([0.3, math.pi])
    env.place(torch.arange(2), xy, yaw)
    s = env.state
    assert torch.allclose(s.base_pos_w[:, :2], xy, atol=1e-5)
    ground = torch.tensor([top, 0.0])
    assert torch.allclose(s.base_pos_w[:, 2], ground + env.info.init_base_height_m, atol=1e-5)
    assert torch.allclose(lm.wrap_to_pi(lm.yaw_from_quat(s.base_quat_w) - yaw), torch.zeros(2), atol=1e-5)
    assert scenarios.on_top_platform(env, top, 0.12).tolist() == [True, False]
    assert scenarios.on_ground_level(env, 0.12).tolist() == [False, True]
    for _ in range(50):  # it stands where it was put: on the platform, and on the ground outside
        env.step(torch.zeros(2, 12))
    assert not env.terminated.any()
    assert torch.allclose(env.state.base_pos_w[:, 2] - ground, torch.full((2,), env.info.nominal_base_height_m),
                          atol=0.03)


def test_the_default_stairs_limits_are_10_s_to_climb_and_the_episode_to_descend():
    cfg = OmegaConf.structured(EvaluateCfg(checkpoint="x"))
    assert cfg.stairs_time_limit_s is None
    assert scenarios.stairs_time_limit_s(cfg, "stairs_up") == 10.0
    assert scenarios.stairs_time_limit_s(cfg, "stairs_down") == cfg.episode_length_s == 20.0
    cfg.episode_length_s = 30.0
    assert scenarios.stairs_time_limit_s(cfg, "stairs_down") == 30.0


def test_a_standing_policy_neither_climbs_nor_falls():
    cfg = OmegaConf.structured(EvaluateCfg(checkpoint="x", envs_per_command=4, num_threads=1, seed=0,
                                           stairs_time_limit_s=2.0, step_heights_m=[0.12]))
    for name in ("stairs_up", "stairs_down"):
        r = scenarios.evaluate_scenario(standing_policy, train_cfg(), name, cfg=cfg)
        row = r["rows"][0]
        assert row["row"] == "step_12cm" and row["envs"] == 4
        assert row["success_rate"] == 0.0 and row["fall_rate"] == 0.0 and math.isnan(row["time_to_goal_s"])
        assert r["time_limit_s"] == 2.0  # an explicit limit applies to both directions
        assert row["lin_vel_error_m_s"] == pytest.approx(0.5, abs=0.1)  # commanded 0.5 m/s, stood still


def test_a_hard_lateral_push_topples_a_standing_robot_and_no_push_does_not():
    cfg = OmegaConf.structured(EvaluateCfg(checkpoint="x", envs_per_command=4, num_threads=1, seed=0,
                                           episode_length_s=5.0, speed_m_s=0.0, push_velocities_m_s=[0.0, 4.0]))
    r = scenarios.evaluate_scenario(standing_policy, train_cfg(), "push", cfg=cfg)
    none, hard = r["rows"]
    assert none["fall_rate"] == 0.0 and none["success_rate"] == 1.0
    assert hard["fall_rate"] >= 0.5


def test_friction_rows_set_every_contact_friction():
    env = scenarios._make_env(train_cfg(), 2, None, duration_s=1.0, seed=0, threads=1, friction=[0.3, 0.3])
    for i in range(2):
        assert torch.allclose(torch.as_tensor(env.sim.batch.get_model(i).geom_friction[:, 0]),
                              torch.tensor(0.3, dtype=torch.float64))


@pytest.mark.parametrize("key,value", [("step_heights_m", []), ("frictions", [0.0]), ("difficulties", [1.5]),
                                       ("scenario", "stairs"), ("height_noise_scale", -0.5)])
def test_bad_scenario_settings_name_the_key(tiny_run, key, value):
    cfg = OmegaConf.structured(EvaluateCfg(checkpoint=str(tiny_run / "model_0.pt")))
    cfg[key] = value
    with pytest.raises(ConfigError, match=f"^{key}:"):
        validate_evaluate(cfg)


def test_a_robot_that_reached_the_goal_is_not_counted_as_falling_afterwards():
    env = stairs_env(2)
    n = env.num_envs
    at_goal = torch.tensor([True, False])

    def topple(e, k):
        if k == 20:  # a hard sideways kick to both robots, after robot 0 reached its goal
            e.sim.qvel[:, e.info.base_qvel_adr + 1] += 6.0
            e.sim.qvel[:, e.info.base_qvel_adr + 3] += 20.0

    fell, t_goal, _, _ = scenarios._rollout(env, standing_policy, torch.zeros(n), speed_m_s=0.0, duration_s=3.0,
                                            goal=lambda e: at_goal, on_step=topple)
    assert t_goal[0] == pytest.approx(env.step_dt) and torch.isnan(t_goal[1])
    assert fell.tolist() == [False, True]
