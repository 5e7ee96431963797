"""What evaluate counts: every end of an episode by its cause, fallen robots reported beside the survivors,
falls after a stairs goal, robots still walking at the time limit, and terrain paths that meet the terrain."""
import math

import pytest
import torch

from locomotion.envcfg import load_env_cfg, make_env_cfg
from locomotion.eval import velocity_grid as vg

GRID = [c for c in vg.VELOCITY_GRID if c[0] in ("stand", "forward_0.5")]


def zero_policy(obs):
    return torch.zeros(obs["policy"].shape[0], 12)


def _grid_with(monkeypatch, inject):
    """The velocity grid (2 robots per command, 2 s) with inject(env, step) run before every env step."""
    made = vg.eval_env

    def eval_env(*a, **kw):
        env = made(*a, **kw)
        step, count = env.step, {"k": 0}

        def stepped(action):
            inject(env, count["k"])
            count["k"] += 1
            return step(action)

        env.step = stepped
        return env

    monkeypatch.setattr(vg, "eval_env", eval_env)
    cfg = load_env_cfg(make_env_cfg(num_envs=1, **{"sim.num_threads": 1}))
    return vg.evaluate_velocity_grid(zero_policy, cfg, envs_per_command=2, episode_length_s=2.0, num_threads=1,
                                     commands=GRID)


def test_a_faulted_robot_is_an_other_end_not_a_walker_and_not_a_fall(monkeypatch):
    def fault_robot_0(env, k):
        if k == 60:
            env.sim.qvel[0, :] = float("nan")

    r = _grid_with(monkeypatch, fault_robot_0)
    stand, fwd = r["rows"]
    assert stand["fall_rate"] == 0.0 and stand["other_end_rate"] == 0.5 and stand["completed_rate"] == 0.5
    assert fwd["other_end_rate"] == 0.0 and fwd["completed_rate"] == 1.0
    assert r["summary"]["other_end_rate"] == 0.25 and r["summary"]["completed_rate"] == 0.75


def test_a_fallen_robot_counts_as_a_fall_and_its_errors_until_the_fall_are_reported_apart(monkeypatch):
    def tip_robot_2_over(env, k):  # a forward_0.5 robot: upside down at step 70 (bad_orientation ends it)
        if k == 70:
            a = env.info.base_qpos_adr
            env.sim.qpos[2, a + 3 : a + 7] = torch.tensor([0.0, 1.0, 0.0, 0.0], dtype=torch.float64)
            env.sim.batch.forward([2])

    r = _grid_with(monkeypatch, tip_robot_2_over)
    stand, fwd = r["rows"]
    assert fwd["fall_rate"] == 0.5 and fwd["other_end_rate"] == 0.0 and fwd["completed_rate"] == 0.5
    assert stand["fall_rate"] == 0.0
    # a standing robot commanded 0.5 m/s: 0.5 m/s of error, whether over the survivor or over both robots
    assert fwd["lin_vel_error_m_s"] == pytest.approx(0.5, abs=0.03)
    assert fwd["lin_vel_error_all_m_s"] == pytest.approx(0.5, abs=0.03)
    assert not math.isnan(r["summary"]["lin_vel_error_all_m_s"])


def test_every_blocks_path_crosses_a_block_where_random_headings_miss_some():
    from locomotion.eval import scenarios, tiles
    from locomotion.eval.tiles import tile_cfg
    from terrains.types import resolve_params

    tc = load_env_cfg(make_env_cfg(num_envs=1, **{"sim.num_threads": 1}))
    m, length = 256, 4.0
    for seed in (7, 8):
        terrain = tile_cfg(tc, "discrete_blocks", 1.0, tiles=3, seed=seed)
        env = scenarios._make_env(tc, m, terrain, duration_s=1.0, seed=0, threads=1)
        lowest = resolve_params("discrete_blocks", terrain.params["discrete_blocks"], terrain)["block_height_min_m"]
        centre = torch.as_tensor(env.terrain.origins_w[1, 1, :2], dtype=torch.float32).repeat(m, 1)
        g = torch.Generator().manual_seed(0)
        yaw = (2 * torch.rand(m, generator=g) - 1) * math.pi
        random_ok = tiles.path_meets_blocks(env, centre, yaw, length_m=length, min_height_m=0.5 * lowest)
        assert not random_ok.all()  # the draw the scenario used to keep: some paths meet no block
        yaw2, ok = tiles.headings_over_blocks(env, centre, yaw, gen=g, length_m=length, min_height_m=0.5 * lowest)
        assert ok.all() and torch.equal(yaw2[random_ok], yaw[random_ok])  # good headings are kept
        # the check is the terrain's: the heights under a path that meets a block include one above half its height
        d = torch.stack([torch.cos(yaw2), torch.sin(yaw2)], 1)
        pts = centre[:, None] + torch.linspace(0.3, length, 200)[None, :, None] * d[:, None]
        from locomotion.ground import ground_height_m
        centre_line = ground_height_m(env.terrain, pts.reshape(-1, 2)).reshape(m, -1).max(1).values
        assert (centre_line > 0.5 * lowest).float().mean() > 0.8  # most cross one under the base itself


def test_goal_rows_on_a_terrain_run_every_layout_seed_and_report_the_spread(monkeypatch):
    from types import SimpleNamespace

    from locomotion.eval import goal

    seen = []

    def fake_rollout(su, name, layout_seed=7):
        seen.append((name, layout_seed))
        ok = {7: 1.0, 8: 0.5, 9: 0.0}[layout_seed] if name != "flat" else 1.0
        return {"row": name, "success_rate": ok, "success_rate_per_direction": [ok, ok], "fall_rate": 1 - ok,
                "time_to_goal_s": 2.0 if ok else math.nan, "path_over_straight": 1.1 if ok else math.nan,
                "mean_abs_pitch_deg": 3.0, "speed_m_s": 0.5, "air_time_fraction": [0.4] * 4, "envs": 8}

    monkeypatch.setattr(goal, "_rollout", fake_rollout)
    su = SimpleNamespace(cfg=SimpleNamespace(goal_terrains=["flat", "fractal"], layout_seeds=[7, 8, 9]))
    flat, fractal = goal.goal_rows(su)
    assert seen == [("flat", 7), ("fractal", 7), ("fractal", 8), ("fractal", 9)]
    assert flat["layouts"] == 1 and fractal["layouts"] == 3 and fractal["envs"] == 24
    assert fractal["success_rate"] == pytest.approx(0.5) and fractal["success_rate_per_layout"] == [1.0, 0.5, 0.0]
    assert fractal["success_rate_std_across_layouts"] == pytest.approx(0.5)
    assert fractal["time_to_goal_s"] == 2.0  # over the layouts where robots reached it


def test_the_velocity_grid_of_a_randomized_policy_is_nominal_unless_asked_for_its_training_physics(tiny_run,
                                                                                                  monkeypatch):
    from locomotion.eval import evaluate_checkpoint
    from locomotion.terms.randomization import is_active

    seen = []
    made = vg.eval_env

    def eval_env(*a, **kw):
        seen.append(kw["randomization"])
        return made(*a, **kw)

    monkeypatch.setattr(vg, "eval_env", eval_env)
    ck = tiny_run / "model_0.pt"  # the default recipe: randomization=robust, pushes every 10 s
    out = tiny_run / "grid.json"
    r = evaluate_checkpoint(ck, envs_per_command=1, episode_length_s=2.0, num_threads=1, output_json=str(out))
    assert not is_active(seen[-1]) and r["summary"]["physics"] == "nominal"
    r = evaluate_checkpoint(ck, envs_per_command=1, episode_length_s=2.0, num_threads=1, output_json=str(out),
                            physics="training")
    assert seen[-1].name == "robust" and seen[-1].push_interval_s == 10.0 and r["summary"]["physics"] == "training"
