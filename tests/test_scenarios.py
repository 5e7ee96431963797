"""Evaluation scenarios: placement on terrain, goal tests, pushes and friction rows act on the physics."""
import dataclasses
import math

import pytest
import torch
from omegaconf import OmegaConf

from locomotion import math as lm
from locomotion.eval import rollout, scenarios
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
                                           stairs_time_limit_s=2.0, step_heights_m=[0.12], physics="nominal"))
    for name in ("stairs_up", "stairs_down"):
        r = scenarios.evaluate_scenario(standing_policy, train_cfg(), name, cfg=cfg)
        row = r["rows"][0]
        assert row["row"] == "step_12cm" and row["envs"] == 4
        assert row["success_rate"] == 0.0 and row["fall_rate"] == 0.0 and math.isnan(row["time_to_goal_s"])
        assert row["ended_before_goal"] == {"fall": 0, "time_out": 0, "fault": 0} and row["randomization"] == "nominal"
        assert r["time_limit_s"] == 2.0  # an explicit limit applies to both directions
        assert row["lin_vel_error_m_s"] == pytest.approx(0.5, abs=0.1)  # commanded 0.5 m/s, stood still


def test_a_hard_lateral_push_topples_a_standing_robot_and_no_push_does_not():
    cfg = OmegaConf.structured(EvaluateCfg(checkpoint="x", envs_per_command=4, num_threads=1, seed=0,
                                           episode_length_s=5.0, speed_m_s=0.0, push_velocities_m_s=[0.0, 4.0],
                                           physics="nominal"))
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


def test_a_fall_after_the_goal_is_a_fall_and_is_told_apart_from_one_before_it():
    env = stairs_env(2)
    n = env.num_envs
    at_goal = torch.tensor([True, False])

    def topple(e, k):
        if k == 20:  # a hard sideways kick to both robots, after robot 0 reached its goal
            e.sim.qvel[:, e.info.base_qvel_adr + 1] += 6.0
            e.sim.qvel[:, e.info.base_qvel_adr + 3] += 20.0

    o = rollout.rollout(env, standing_policy, torch.zeros(n), speed_m_s=0.0, duration_s=3.0,
                        goal=lambda e: at_goal, on_step=topple)
    assert o.t_goal_s[0] == pytest.approx(env.step_dt) and torch.isnan(o.t_goal_s[1])
    row = rollout.row("r", [o])
    assert row["fall_rate"] == 1.0 and row["success_rate"] == 0.5  # robot 0 reached its goal, then fell: both
    assert row["fall_before_goal_rate"] == 0.5 and row["ended_before_goal"]["fall"] == 1  # robot 1's fall only


def test_an_episode_that_ends_before_the_goal_fails_by_its_cause_though_it_restarts_on_the_goal():
    """On stairs_up an ended robot restarts at the tile origin, the top platform: still a failure."""
    env = stairs_env(4)
    n, top = env.num_envs, float(env.terrain.height_range[1])
    centre = torch.as_tensor(env.terrain.origins_w[0, 0, :2], dtype=torch.float32)
    env.place(torch.arange(n), (centre + torch.tensor([4.3, 0.0])).repeat(n, 1), torch.full((n,), math.pi))  # facing in

    def end_three_episodes(e, k):
        if k == 5:
            e.episode_length_buf[0] = e.max_episode_length  # robot 0: its episode times out
            e.sim.qvel[1, e.info.base_qvel_adr] = float("nan")  # robot 1: a simulation fault
            b = e.info.base_qpos_adr  # robot 2: rolled over by 120 degrees, a fall
            e.sim.qpos[2, b + 3 : b + 7] = torch.tensor([0.5, math.sqrt(3) / 2, 0.0, 0.0], dtype=torch.float64)

    goal = lambda e: scenarios.on_top_platform(e, top, 0.12)
    o = rollout.rollout(env, standing_policy, torch.full((n,), math.pi), speed_m_s=0.0, duration_s=3.0, goal=goal,
                        on_step=end_three_episodes)
    assert goal(env)[:2].all()  # robots 0 and 1 stand on the top platform now...
    assert o.end_cause.tolist() == [rollout.TIME_OUT, rollout.FAULT, rollout.FALL, rollout.RUNNING]
    assert not o.reached.any()  # ... and none of them climbed
    row = rollout.row("step_12cm", [o])
    assert row["success_rate"] == 0.0 and row["ended_before_goal"] == {"fall": 1, "time_out": 1, "fault": 1}
    assert row["walking_rate"] == 0.25  # robot 3 stood at the foot of the stairs until the limit: its own column


def test_progress_is_measured_along_the_commanded_heading():
    env = scenarios._make_env(train_cfg(), 3, None, duration_s=3.0, seed=0, threads=1, friction=[0.01, 0.01])  # slides
    yaw = torch.tensor([0.0, math.pi / 2, 0.0])
    env.place(torch.arange(3), torch.zeros(3, 2), yaw)
    along = torch.stack([torch.cos(yaw), torch.sin(yaw)], 1)
    along[2] = torch.tensor([0.0, 1.0])  # robot 2 is carried sideways

    def carry(e, k):
        v = e.info.base_qvel_adr
        e.sim.qvel[:, v : v + 2] = (0.8 * along).double()

    o = rollout.rollout(env, standing_policy, yaw, speed_m_s=0.8, duration_s=1.0, on_step=carry,
                        goal=lambda e: e.state.base_pos_w[:, 0].abs() + e.state.base_pos_w[:, 1].abs() > 0.5)
    pos = env.state.base_pos_w
    assert (o.end_cause == rollout.RUNNING).all()
    assert o.progress_m[0].item() == pytest.approx(pos[0, 0].item(), abs=1e-4) and o.progress_m[0] > 0.3  # along +x
    assert o.progress_m[1].item() == pytest.approx(pos[1, 1].item(), abs=1e-4) and o.progress_m[1] > 0.3  # along +y
    assert abs(o.progress_m[2].item()) < 0.05 and pos[2, 1] > 0.3  # moved, but not along its heading


def test_a_robot_standing_still_on_blocks_covers_no_ground_and_does_not_succeed():
    cfg = OmegaConf.structured(EvaluateCfg(checkpoint="x", envs_per_command=4, num_threads=1, seed=0,
                                           episode_length_s=3.0, difficulties=[0.75], layout_seeds=[7, 8],
                                           physics="nominal"))
    r = scenarios.evaluate_scenario(standing_policy, train_cfg(), "blocks", cfg=cfg)
    (row,) = r["rows"]
    assert row["success_rate"] == 0.0 and row["fall_rate"] == 0.0 and abs(row["progress_m"]) < 0.1
    assert row["layouts"] == 2 and row["envs"] == 8 and row["success_rate_per_layout"] == [0.0, 0.0]
    assert row["terrain"] == "blocks 5-16.25 cm" and r["min_progress_m"] == 4.0


@pytest.mark.parametrize("scenario,label", [("gaps", "gaps 30 cm"), ("stepping_stones", "stepping_stones difficulty 0.5")])
def test_gaps_and_stepping_stones_are_traversal_rows_that_a_standing_robot_does_not_pass(scenario, label):
    cfg = OmegaConf.structured(EvaluateCfg(checkpoint="x", envs_per_command=2, num_threads=1, seed=0,
                                           episode_length_s=1.0, settle_s=0.2, difficulties=[0.5],
                                           layout_seeds=[7], physics="nominal"))
    r = scenarios.evaluate_scenario(standing_policy, train_cfg(), scenario, cfg=cfg)
    (row,) = r["rows"]
    assert row["terrain"] == label and row["success_rate"] == 0.0 and r["min_progress_m"] == 4.0
    assert row["fall_rate"] == 0.0  # it stands on the centre platform


def test_layouts_differ_by_seed_and_each_repeats():
    import numpy as np
    from terrains import TerrainGrid

    from locomotion.envcfg import terrain_config
    xy = np.stack(np.meshgrid(np.linspace(0.5, 23.5, 47), np.linspace(0.5, 23.5, 47)), -1).reshape(-1, 2)

    def ground(seed):  # the 3 x 3 blocks tiles' heights on a 0.5 m lattice
        grid = TerrainGrid(terrain_config(scenarios._tile_cfg(train_cfg(), "discrete_blocks", 0.75, tiles=3, seed=seed)))
        return grid.height_at(xy[:, 0], xy[:, 1])

    assert np.array_equal(ground(7), ground(7)) and not np.array_equal(ground(7), ground(8))
    assert ground(8).max() > 0.05  # there are blocks


def test_each_row_comes_nominal_and_under_the_training_randomization():
    tc = train_cfg()
    tc.randomization = dataclasses.replace(tc.randomization, name="t", friction=[0.3, 0.3])
    cfg = OmegaConf.structured(EvaluateCfg(checkpoint="x", envs_per_command=2, num_threads=1, seed=0,
                                           episode_length_s=1.0, speed_m_s=0.0, push_velocities_m_s=[0.0]))
    r = scenarios.evaluate_scenario(standing_policy, tc, "push", cfg=cfg)
    assert [row["randomization"] for row in r["rows"]] == ["nominal", "training"]
    nominal = scenarios._Setup(standing_policy, tc, cfg).make_env(None, 1.0)
    trained = scenarios._Setup(standing_policy, tc, cfg, tc.randomization).make_env(None, 1.0)
    assert nominal.sim.batch.get_model(0).geom_friction[:, 0].max() == pytest.approx(1.0)
    assert trained.sim.batch.get_model(0).geom_friction[:, 0].max() == pytest.approx(0.3)


def test_pit_rows_are_built_at_full_depth_whatever_shallower_pits_the_run_trained_on():
    tc = train_cfg()
    tc.terrain = scenarios._tile_cfg(tc, "gaps", 0.0, params={"depth_start_fraction": 0.1})
    cfg = OmegaConf.structured(EvaluateCfg(checkpoint="x", envs_per_command=2, num_threads=1, seed=0,
                                           episode_length_s=0.5, settle_s=0.1, difficulties=[0.5556],
                                           layout_seeds=[7], physics="nominal"))
    su = scenarios._Setup(standing_policy, tc, cfg, None)
    t = scenarios._tile_cfg(tc, "gaps", 0.5556, params=scenarios.EVAL_PARAMS["gaps"], tiles=3)
    env = su.make_env(t, 0.5)
    assert env.terrain.height_range[0] == pytest.approx(-1.0)  # the pit floor: depth_m, not 0.1 + 0.9 * 0.5556 m
    (row,) = scenarios.evaluate_scenario(standing_policy, tc, "gaps", cfg=cfg)["rows"]
    assert row["terrain"] == "gaps 30 cm" and row["pit_depth_m"] == pytest.approx(1.0)
