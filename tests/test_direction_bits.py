"""Seed 003's task pieces: direction bits, its reward terms R0-R3, the death wall, the tripod-gait index."""

from __future__ import annotations

import math
from types import SimpleNamespace

import pytest
import torch

from locomotion.terms.commands import CommandCfg, VelocityCommand


def _command(directions=("forward", "backward", "left", "right"), *, prob=0.0, n=400, speed=0.2):
    cfg = CommandCfg(directions=list(directions), direction_speed_m_s=speed, direction_change_prob=prob,
                     resampling_time_s=1e9, standing_fraction=0.0)
    return VelocityCommand(cfg, n, torch.Generator().manual_seed(0))


def _quat(yaw):
    return torch.stack([torch.cos(yaw / 2), torch.zeros_like(yaw), torch.zeros_like(yaw), torch.sin(yaw / 2)], 1)


def test_each_bit_commands_its_direction_in_the_frame_the_episode_started_in():
    cmd = _command()
    ids = torch.arange(400)
    yaw0 = torch.linspace(-3, 3, 400)
    cmd.start(ids)
    cmd.update(0.02, _quat(yaw0))  # the frame: the heading at the first update
    assert set(cmd.direction_index.tolist()) == {0, 1, 2, 3}  # all four drawn
    for k, local in enumerate([(1, 0), (-1, 0), (0, 1), (0, -1)]):
        sel = cmd.direction_index == k
        lx, ly = local
        expect = torch.stack([torch.cos(yaw0) * lx - torch.sin(yaw0) * ly, torch.sin(yaw0) * lx + torch.cos(yaw0) * ly], 1)
        torch.testing.assert_close(cmd.direction_w[sel], expect[sel])
        torch.testing.assert_close(cmd.vel[sel], torch.tensor([0.2 * lx, 0.2 * ly, 0.0]).expand(int(sel.sum()), 3))
    # a later turn of the robot does not turn the frame
    before = cmd.direction_w.clone()
    cmd.update(0.02, _quat(yaw0 + 1.0))
    torch.testing.assert_close(cmd.direction_w, before)


def test_directions_change_at_their_per_step_rate_and_stay_in_the_episode_frame():
    cmd = _command(prob=0.01, n=2000)
    ids = torch.arange(2000)
    cmd.start(ids)
    cmd.update(0.02, _quat(torch.zeros(2000)))
    changed = 0
    for _ in range(100):
        prev = cmd.direction_index.clone()
        cmd.update(0.02, _quat(torch.full((2000,), 0.7)))
        changed += int((cmd.direction_index != prev).sum())
        # directions stay the frame's axes (frame yaw 0: unit x or y), whatever the robot's heading
        assert torch.allclose(cmd.direction_w.abs().sum(1), torch.ones(2000))
    # a redraw picks one of 4 directions: 3/4 of the 1 % draws change it
    assert changed / (2000 * 100) == pytest.approx(0.0075, rel=0.15)


def test_a_direction_command_is_refused_with_an_unknown_name():
    from locomotion.errors import ConfigError
    from locomotion.terms.commands import validate

    with pytest.raises(ConfigError, match=r"^task.commands.directions: needs distinct names from forward"):
        validate(CommandCfg(directions=["forward", "up"]))
    with pytest.raises(ConfigError, match="direction_change_prob"):
        validate(CommandCfg(directions=["forward"], direction_change_prob=1.5))


def _fake_env(direction_w, dt=0.02):
    n = len(direction_w)
    state = SimpleNamespace(base_pos_w=torch.zeros(n, 3))
    command = SimpleNamespace(direction_w=direction_w, has_directions=True)
    return SimpleNamespace(num_envs=n, state=state, command=command, step_dt=dt)


def test_progress_and_sideways_are_the_displacement_along_and_across_the_direction_per_step():
    from locomotion.terms.rewards import direction_progress, direction_sideways

    d = torch.tensor([[1.0, 0.0], [0.0, 1.0]])
    env = _fake_env(d)
    r0, r1 = direction_progress(env), direction_sideways(env)
    assert r0(env).tolist() == [0.0, 0.0] and r1(env).tolist() == [0.0, 0.0]  # first step: no displacement
    env.state.base_pos_w = torch.tensor([[0.004, 0.001, 0.0], [0.002, -0.006, 0.0]])
    torch.testing.assert_close(r0(env) * env.step_dt, torch.tensor([0.004, -0.006]))  # metres along d
    torch.testing.assert_close(r1(env) * env.step_dt, torch.tensor([0.001, 0.002]))  # |metres across d|
    r0.reset(torch.tensor([0]))
    env.state.base_pos_w = torch.tensor([[5.0, 5.0, 0.0], [0.002, -0.004, 0.0]])
    torch.testing.assert_close(r0(env) * env.step_dt, torch.tensor([0.0, 0.002]))  # a restart is not progress


def test_the_death_wall_catches_a_robot_that_stands_still_and_never_one_that_outwalks_it():
    from locomotion.terms.terminations import death_wall

    env = _fake_env(torch.tensor([[1.0, 0.0], [1.0, 0.0], [0.0, -1.0]]))
    wall = death_wall(env, start_gap_m=0.3, speed_m_s=0.1)  # 3 s to catch a robot that stays
    caught_at: list[float | None] = [None] * 3
    for k in range(1, 400):
        # robot 0 stands; robot 1 walks +x at 0.15 m/s; robot 2 walks +x (across its -y direction) at 0.15 m/s
        env.state.base_pos_w = torch.tensor([[0.0, 0.0, 0.0], [0.15 * k * 0.02, 0.0, 0.0], [0.15 * k * 0.02, 0.0, 0.0]])
        hit = wall(env)
        for i in range(3):
            if hit[i] and caught_at[i] is None:
                caught_at[i] = k * 0.02
    assert caught_at[0] == pytest.approx(3.0, abs=0.03) and caught_at[2] == pytest.approx(3.0, abs=0.03)
    assert caught_at[1] is None
    wall.reset(torch.tensor([0]))
    assert wall.gap_m[0] == pytest.approx(0.3)


def test_the_tripod_index_counts_only_one_tripod_standing_alone():
    from locomotion.eval.velocity_grid import tripod_steps

    c = torch.tensor([
        [1, 0, 1, 0, 1, 0],  # tripod A (L1 L3 R2) stands, B swings
        [0, 1, 0, 1, 0, 1],  # B stands
        [1, 1, 1, 1, 1, 1],  # all down: not a swing step
        [1, 1, 1, 0, 1, 0],  # A and one of B: a swing step, not alternating
    ], dtype=torch.bool)
    alternating, swing = tripod_steps(c)
    assert alternating.tolist() == [True, True, False, False] and swing.tolist() == [True, True, False, True]


def test_the_seed003_preset_runs_and_its_wall_ends_a_robot_that_does_not_walk():
    from locomotion.env import LocomotionEnv
    from locomotion.schemas import make_train_cfg

    cfg = make_train_cfg(["+experiment=hexapod_seed003", "num_envs=4", "sim.num_threads=1"])
    env = LocomotionEnv(cfg)
    obs = env.get_observations()["policy"]
    s = env.obs_manager.term_slices("policy")
    assert obs[:, s["direction_bits"]].sum(1).tolist() == [1.0] * 4
    assert s["joint_pos_rel_history"].stop - s["joint_pos_rel_history"].start == 5 * 18
    ended = None
    for k in range(200):  # zero actions: it stands, the wall (0.3 m at 0.1 m/s) arrives after 3 s
        _, _, done, extras = env.step(torch.zeros(4, env.num_actions))
        if done.any():
            ended = k, extras["terminated"].clone()
            break
    assert ended is not None and math.isclose((ended[0] + 1) * env.step_dt, 3.0, abs_tol=0.3) and ended[1].any()


def test_the_directions_scenario_holds_each_bit_without_the_wall_and_a_standing_robot_covers_no_ground():
    from locomotion.envcfg import to_typed
    from locomotion.eval.config import EvaluateCfg
    from locomotion.eval.directions import evaluate_directions
    from locomotion.schemas import make_train_cfg

    train_cfg = to_typed(make_train_cfg(["+experiment=hexapod_seed003"]))
    cfg = EvaluateCfg(checkpoint="-", envs_per_command=2, episode_length_s=4.0, num_threads=1)

    def stand(obs):  # zero actions: the homing pose
        return torch.zeros(obs["policy"].shape[0], 18)

    result = evaluate_directions(stand, train_cfg, cfg)
    assert [r["direction"] for r in result["rows"]] == list(train_cfg.task.commands.directions)
    for r in result["rows"]:
        # 4 s standing: the wall (3 s away) would have ended it, so it is off; no progress, every foot down
        assert r["success_rate"] == 0.0 and r["fall_rate"] == 0.0 and abs(r["progress_m"]) < 0.1
        assert min(r["contact_fraction"]) > 0.95 and r["heading_drift_deg"] < 5.0


def test_the_death_wall_is_drawn_behind_the_robot_across_its_direction_and_closes_in(tmp_path):
    from rerun.chunk import RrdReader

    from locomotion.env import LocomotionEnv
    from locomotion.learn.io.markers import task_boxes
    from locomotion.learn.io.replay import RerunRecorder
    from locomotion.schemas import make_train_cfg

    env = LocomotionEnv(make_train_cfg(["+experiment=hexapod_seed003", "num_envs=2", "sim.num_threads=1"]))
    rrd = RerunRecorder(env, tmp_path / "w.rrd", num_envs=1)
    behind, along = [], []
    for _ in range(25):  # 0.5 s standing: the wall (0.1 m/s) closes 5 cm, less what the robot drifts forward
        env.step(torch.zeros(2, env.num_actions))
        rrd.log_step()
        (wall,) = [b for b in task_boxes(env, 0) if b.name == "death_wall"]
        d = env.command.direction_w[0].numpy()
        xy = env.state.base_pos_w[0, :2].numpy()
        behind.append(float((xy - wall.center_w[:2]) @ d))
        along.append(float(xy @ d))
        assert math.isclose(wall.yaw_rad, math.atan2(d[1], d[0]), abs_tol=1e-6)  # its face across the direction
    rrd.close()
    closed = 0.1 * 24 * env.step_dt - (along[-1] - along[0])
    assert 0 < behind[-1] < behind[0] and math.isclose(behind[0] - behind[-1], closed, abs_tol=1e-4)
    assert "/world/env0/death_wall" in {c.entity_path for c in RrdReader(tmp_path / "w.rrd").stream()}


def test_the_heading_penalty_is_zero_on_the_episodes_start_heading_and_the_squared_wrapped_yaw_off_it():
    from locomotion.terms.rewards import heading_in_episode_frame

    yaw = torch.tensor([0.5, 0.5 + 0.3, 0.5 - 0.3, 0.5 + math.pi - 0.1])
    env = SimpleNamespace(state=SimpleNamespace(base_quat_w=_quat(yaw)),
                          command=SimpleNamespace(frame_yaw_rad=torch.full((4,), 0.5)))
    # off by pi - 0.1 is 0.1 short of turning round: the error wraps to pi - 0.1, not beyond
    torch.testing.assert_close(heading_in_episode_frame(env), torch.tensor([0.0, 0.09, 0.09, (math.pi - 0.1) ** 2]))


def test_the_direction_recipe_walks_in_place_on_alternating_tripods_at_zero_action():
    from locomotion.env import LocomotionEnv
    from locomotion.eval.velocity_grid import tripod_steps
    from locomotion.schemas import make_train_cfg

    cfg = make_train_cfg(["+experiment=hexapod_directions", "num_envs=2", "sim.num_threads=1"])
    env = LocomotionEnv(cfg)
    assert env.num_actions == 6 * 3  # a 3-D foot residual per leg (phases locked)
    contact, alternating, steps = torch.zeros(2, 6), 0, 0
    for k in range(150):  # 3 s: 7.5 gait cycles at 2.5 Hz
        _, _, done, _ = env.step(torch.zeros(2, env.num_actions))
        assert not done.any()
        if k >= 25:
            contact += env.state.foot_contact.float()
            a, _ = tripod_steps(env.state.foot_contact)
            alternating += int(a.sum())
            steps += 2
    fraction = contact / (150 - 25)
    assert torch.all((fraction > 0.3) & (fraction < 0.8)), fraction  # every leg steps (#24's gait bound)
    assert alternating / steps > 0.8  # one tripod stands while the other swings
    assert env.state.base_pos_w[:, 2].min() > 0.06  # the body is carried, not dragged
