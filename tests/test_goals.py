"""Goal reaching (seed 002, locomotion/terms/goals.py): where goals are drawn, what the policy sees, when a goal
counts as reached, the progress reward, the velocity command it steers, and bad goal settings."""

from __future__ import annotations

import pytest
import torch

from locomotion.terms.goals import GoalCfg, GoalCommand


def _quat(yaw):
    return torch.stack([torch.cos(yaw / 2), torch.zeros_like(yaw), torch.zeros_like(yaw), torch.sin(yaw / 2)], 1)


def test_goals_are_drawn_in_their_distance_and_bearing_ranges_from_the_robot():
    n = 2000
    g = GoalCommand(GoalCfg(distance_m=[1.5, 5.0], bearing_rad=[-0.5, 0.5]), n, torch.Generator().manual_seed(0))
    pos = torch.zeros(n, 3)
    pos[:, 0] = 10.0
    yaw = torch.full((n,), 1.0)
    g.start(torch.arange(n))
    g.update(0.02, pos_w=pos, quat_w=_quat(yaw), vel_command=torch.zeros(n, 3))
    d = g.goal_w - pos[:, :2]
    r, b = torch.linalg.norm(d, dim=1), torch.atan2(d[:, 1], d[:, 0]) - 1.0
    assert r.min() >= 1.5 and r.max() <= 5.0 and r.max() > 4.9
    assert b.min() >= -0.5 - 1e-5 and b.max() <= 0.5 + 1e-5
    g_b = g.to_goal_b(pos, _quat(yaw))  # in the base frame: ahead, within the bearing
    assert torch.all(g_b[:, 0] > 0) and torch.allclose(torch.linalg.norm(g_b, dim=1), r, atol=1e-5)


def test_a_goal_within_the_reach_radius_is_reached_and_replaced_and_the_command_points_at_the_goal():
    g = GoalCommand(GoalCfg(reach_radius_m=0.3, speed_m_s=0.8, slow_radius_m=0.5), 3, torch.Generator().manual_seed(1))
    g.place(torch.tensor([[0.2, 0.0], [2.0, 0.0], [0.0, 3.0]]))
    vel = torch.zeros(3, 3)
    g.update(0.02, pos_w=torch.zeros(3, 3), quat_w=_quat(torch.zeros(3)), vel_command=vel)
    assert g.reached.tolist() == [True, False, False] and g.reached_count.tolist() == [1, 0, 0]
    assert torch.linalg.norm(g.goal_w[0]) >= 1.5  # a new goal, drawn from where the robot stands
    # robot 1: goal 2 m ahead -> full speed ahead, no turn; robot 2: goal to the left -> sideways, turning left
    torch.testing.assert_close(vel[1], torch.tensor([0.8, 0.0, 0.0]))
    assert vel[2, 1] == pytest.approx(0.8) and vel[2, 2] == pytest.approx(1.0)  # bearing 90 deg, capped at 1 rad/s
    assert g.metrics(torch.tensor([0, 1])) == {"Episode/goal_success": 0.5, "Episode/goals_reached": 0.5}


def _env(*extra, n=2):
    from locomotion.env import LocomotionEnv
    from locomotion.schemas import make_train_cfg

    env = LocomotionEnv(make_train_cfg(["task=goal", f"num_envs={n}", "sim.num_threads=1", "randomization=none",
                                        *extra]))
    assert env.goal is not None
    return env, env.goal


def test_the_policy_sees_the_goal_in_its_base_frame_and_progress_pays_the_distance_closed():
    env, goal = _env()
    env.step(torch.zeros(2, 12))  # the first update draws the goals
    goal.place(torch.tensor([[3.0, 0.0], [0.0, -4.0]]) + env.state.base_pos_w[:, :2])
    obs, *_ = env.step(torch.zeros(2, 12))
    s = env.obs_manager.term_slices("policy")
    g_b = obs["policy"][:, s["goal_position_b"]] / 0.2
    yaw = torch.atan2(2 * env.state.base_quat_w[:, 0] * env.state.base_quat_w[:, 3],
                      1 - 2 * env.state.base_quat_w[:, 3] ** 2)
    expect = torch.stack([torch.tensor([3.0, 0.0]), torch.tensor([0.0, -4.0])])
    rot = torch.stack([torch.stack([torch.cos(yaw), torch.sin(yaw)], 1), torch.stack([-torch.sin(yaw), torch.cos(yaw)], 1)], 1)
    torch.testing.assert_close(g_b, torch.einsum("nij,nj->ni", rot, expect), atol=0.05, rtol=0)
    from locomotion.terms.rewards import goal_progress

    term = goal_progress(env)
    term(env)  # primes the distance
    b = env.info.base_qpos_adr
    before = torch.linalg.norm(goal.goal_w - env.state.base_pos_w[:, :2], dim=1)
    env.sim.qpos[:, b] += 0.01  # 1 cm along +x (the state the term reads, and the sim under it)
    env.state.base_pos_w[:, 0] += 0.01
    after = torch.linalg.norm(goal.goal_w - env.state.base_pos_w[:, :2], dim=1)
    torch.testing.assert_close(term(env) * env.step_dt, before - after)


def test_end_on_reach_ends_the_episode_as_a_success_not_a_fall():
    env, goal = _env("task.goal.end_on_reach=true", "+task.terminations.goal_reached.time_out=true", n=1)
    env.step(torch.zeros(1, 12))
    goal.place(env.state.base_pos_w[:, :2] + 0.1)  # within 0.3 m
    _, _, done, extras = env.step(torch.zeros(1, 12))
    assert done.item() and extras["time_outs"].item() and not extras["terminated"].item()
    assert extras["log"]["Episode/goal_success"] == 1.0


def test_bad_goal_settings_are_refused_naming_the_key():
    from locomotion.errors import ConfigError
    from locomotion.schemas import make_train_cfg
    from locomotion.envcfg import validate_env

    for override, match in (
        ("task.goal.distance_m=[5.0,1.5]", r"^task\.goal\.distance_m"),
        ("task.goal.reach_radius_m=0", r"^task\.goal\.reach_radius_m"),
        ("task.goal.distance_m=[0.1,2.0]", r"^task\.goal\.distance_m: the nearest goal"),
        ("~task.observations.policy.terms.goal_position_b", None),
    ):
        cfg = make_train_cfg(["task=goal", override] + (["~task.observations.policy.terms.goal_distance"]
                                                          if override.startswith("~") else []))
        with pytest.raises(ConfigError, match=match or r"^task\.observations\.policy\.terms: task\.goal is set"):
            validate_env(cfg)
    # a velocity policy sees its goal through the command the goal writes: it may be fine-tuned on goals
    validate_env(make_train_cfg(["+experiment=teacher_rough", "+task.goal={}"]))


def test_the_goal_scenario_reports_success_path_pitch_and_air_time_and_refuses_a_velocity_policy(tmp_path, tiny_run):
    from locomotion.errors import ConfigError
    from locomotion.eval import evaluate_checkpoint
    from locomotion.eval.config import EvaluateCfg, validate_evaluate
    from locomotion.learn.ppo.ppo import train
    from locomotion.schemas import make_train_cfg
    from omegaconf import OmegaConf

    run = tmp_path / "goal"
    train(make_train_cfg(["task=goal", "num_envs=8", "algo.num_steps_per_env=4", "max_iterations=1",
                          "max_time_min=null", "sim.num_threads=1", "torch_threads=1", "export=false"]), run)
    result = evaluate_checkpoint(run / "model_0.pt", scenario="goal", envs_per_command=8, goal_time_limit_s=1.0,
                                 physics="nominal", num_threads=1, output_json=str(tmp_path / "g.json"))
    (row,) = result["rows"]
    assert row["row"] == "flat" and row["envs"] == 8 and len(row["success_rate_per_direction"]) == 8
    assert row["success_rate"] == 0.0  # 3 m in 1 s cannot be walked
    assert len(row["air_time_fraction"]) == 4 and 0 <= row["mean_abs_pitch_deg"] < 90
    from locomotion.eval.goal import format_table

    assert 0 <= row["speed_m_s"] < 3.0 and "| speed (m/s) |" in format_table(result)  # beside success
    cfg = OmegaConf.structured(EvaluateCfg(checkpoint=str(tiny_run / "model_0.pt"), scenario="goal"))
    with pytest.raises(ConfigError, match=r"^scenario: goal needs a policy trained with task.goal"):
        validate_evaluate(cfg)


def test_the_goal_is_drawn_as_a_red_box_in_replays_and_videos(tmp_path, needs_rendering):
    from rerun.chunk import RrdReader

    from locomotion.learn.io.replay import RerunRecorder, VideoRecorder

    env, goal = _env(n=1)
    env.step(torch.zeros(1, 12))
    goal.place(env.state.base_pos_w[:, :2] + torch.tensor([[0.8, 0.0]]))  # in the camera's view
    rrd, video = RerunRecorder(env, tmp_path / "g.rrd", num_envs=1), VideoRecorder(env, tmp_path / "g.mp4")
    for _ in range(3):
        env.step(torch.zeros(1, 12))
        rrd.log_step()
        video.log_step()
    frame = video.camera.renderer.render().copy()  # the last scene, the box added
    plain = video.camera.render()  # the same scene without it
    rrd.close()
    video.close()
    assert "/world/env0/goal" in {c.entity_path for c in RrdReader(tmp_path / "g.rrd").stream()}

    def red(img):
        return int(((img[..., 0] > 150) & (img[..., 1] < 80) & (img[..., 2] < 80)).sum())

    assert red(frame) > 50 and red(plain) < red(frame) / 10, (red(frame), red(plain))
