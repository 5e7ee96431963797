"""Replays: the .rrd read back with rerun's RrdReader (its scalars, its blueprint), and a headless MP4."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def checkpoint(tiny_run):
    return tiny_run / "model_0.pt"


def _env_and_policy(checkpoint, k):
    from locomotion.learn.io.policy import load_policy, run_config
    from locomotion.env import LocomotionEnv
    cfg = run_config(checkpoint)
    cfg.num_envs, cfg.sim.num_threads = k, 1
    env = LocomotionEnv(cfg)
    return env, load_policy(checkpoint, env, cfg)


def test_rrd_has_the_scene_and_the_simulators_base_position(checkpoint, tmp_path):
    from rerun.chunk import RrdReader
    from locomotion.learn.io.replay import RerunRecorder, rollout
    env, policy = _env_and_policy(checkpoint, 2)
    rec = RerunRecorder(env, tmp_path / "replay.rrd", num_envs=2)
    steps = rollout(env, policy, 0.5, recorders=[rec])
    assert steps == 25
    final_base = env.sim.qpos[1, :3].numpy().copy()

    paths, trunk_rows = set(), []
    for chunk in RrdReader(tmp_path / "replay.rrd").stream():
        paths.add(chunk.entity_path)
        if chunk.entity_path == "/world/env1/trunk" and not chunk.is_static:
            rb = chunk.to_record_batch()
            if "Transform3D:translation" in rb.schema.names:
                t = rb.column("sim_time").cast("int64").to_pylist()
                xyz = rb.column("Transform3D:translation").to_pylist()
                trunk_rows += list(zip(t, xyz, strict=True))
    for p in ("/world/terrain", "/world/env0/trunk", "/world/env0/height_scan", "/world/env1/FR_foot", "/world/env0/contact_forces",
              "/plots/velocity/env0/vx", "/plots/velocity/env1/yaw_rate_cmd", "/plots/reward/total",
              "/plots/reward/tracking_lin_vel", "/plots/joint_pos/FR_calf_joint", "/plots/joint_target/FR_calf_joint",
              "/plots/torque/RL_hip_joint", "/plots/foot_height/leg3", "/plots/foot_contact/leg0"):
        assert p in paths, p
    assert any(p.startswith("/world/env0/trunk/geom") for p in paths)
    times = sorted({t for t, _ in trunk_rows})
    assert len(times) == steps
    last = max(trunk_rows, key=lambda r: r[0])[1]
    np.testing.assert_allclose(np.asarray(last).reshape(3), final_base, atol=1e-6)  # stored as float32


class _Probe:
    """A recorder beside the rerun one: what the env held at each step, to compare the .rrd with."""

    def __init__(self, env):
        self.env, self.rows = env, []

    def log_step(self):
        s, cmd = self.env.state, self.env.command.vel
        self.rows.append(torch.stack([cmd[:, 0], s.base_lin_vel_b[:, 0], cmd[:, 2], s.base_ang_vel_b[:, 2]], 1).clone())

    def close(self):
        pass


def _scalar_series(path):
    """{entity path: (sim_time ns, value)} of every scalar entity under /plots, in time order."""
    from rerun.chunk import RrdReader
    series = {}
    for chunk in RrdReader(path).stream():
        if chunk.entity_path.startswith("/plots/"):
            rb = chunk.to_record_batch()
            t, v = rb.column("sim_time").cast("int64").to_pylist(), rb.column("Scalars:scalars").to_pylist()
            rows = zip(t, v, strict=True)
            series.setdefault(chunk.entity_path, []).extend((t, v[0]) for t, v in rows)
    return {p: sorted(rows) for p, rows in series.items()}


def test_scalars_sent_as_columns_hold_one_value_per_step_equal_to_the_envs(checkpoint, tmp_path, monkeypatch):
    from locomotion.learn.io import replay
    monkeypatch.setattr(replay, "SCALAR_CHUNK_STEPS", 10)  # 25 steps: two full chunks and the rest at close
    env, policy = _env_and_policy(checkpoint, 2)
    probe = _Probe(env)
    recorder = replay.RerunRecorder(env, tmp_path / "r.rrd", num_envs=2)
    steps = replay.rollout(env, policy, 0.5, recorders=[recorder, probe])
    series = _scalar_series(tmp_path / "r.rrd")
    want = torch.stack(probe.rows).double().numpy()  # (T, N, 4)
    step_ns = [round(1e9 * (t * env.step_dt)) for t in range(steps)]  # as set_time stamps the poses
    for i in range(2):
        for q, name in enumerate(("vx_cmd", "vx", "yaw_rate_cmd", "yaw_rate")):
            rows = series[f"/plots/velocity/env{i}/{name}"]
            assert [t for t, _ in rows] == step_ns, name
            np.testing.assert_array_equal([v for _, v in rows], want[:, i, q])
    assert not np.allclose(want[:, 0, 1], want[:, 1, 1])  # two envs, two series
    assert all(len(rows) == steps for rows in series.values())
    terms = [np.array([v for _, v in series[f"/plots/reward/{n}"]]) for n in env.reward_manager.episode_sums]
    np.testing.assert_allclose([v for _, v in series["/plots/reward/total"]], np.sum(terms, 0), atol=1e-12)
    joints, legs = env.info.num_joints, env.info.num_legs  # positions, targets, torques; heights, contacts
    assert len(series) == 2 * 6 + len(env.reward_manager.episode_sums) + 1 + 3 * joints + 2 * legs


def test_the_recording_carries_the_blueprint_of_its_views(checkpoint, tmp_path):
    from rerun.chunk import RrdReader
    from locomotion.learn.io.replay import RerunRecorder, rollout
    env, policy = _env_and_policy(checkpoint, 2)
    rollout(env, policy, 0.1, recorders=[RerunRecorder(env, tmp_path / "r.rrd", num_envs=2)])
    reader = RrdReader(tmp_path / "r.rrd")
    (blueprint,) = reader.blueprints()
    assert blueprint.application_id == reader.recordings()[0].application_id
    views, queries, timeline = {}, [], None
    for chunk in reader.stream(store=blueprint):
        rb = chunk.to_record_batch()
        if "ViewBlueprint:display_name" in rb.schema.names:
            name = rb.column("ViewBlueprint:display_name").to_pylist()[0][0]
            views[name] = rb.column("ViewBlueprint:class_identifier").to_pylist()[0][0]
        if "ViewContents:query" in rb.schema.names:
            queries += rb.column("ViewContents:query").to_pylist()[0]
        if "TimePanelBlueprint:timeline" in rb.schema.names:
            timeline = rb.column("TimePanelBlueprint:timeline").to_pylist()[0][0]
    assert views["scene"] == "3D"
    for name in ("vx env0", "vy env0", "yaw_rate env1", "reward terms", "joint positions and targets", "torques",
                 "foot heights", "foot contacts"):
        assert views[name] == "TimeSeries", name
    assert "/plots/velocity/env1/vx_cmd" in queries and "/plots/velocity/env1/vx" in queries
    assert timeline == "sim_time"


def test_headless_mp4_has_the_expected_frames_and_size(checkpoint, tmp_path, needs_rendering):
    import imageio.v3 as iio
    from locomotion.learn.io.replay import VideoRecorder, rollout
    env, policy = _env_and_policy(checkpoint, 1)
    video = VideoRecorder(env, tmp_path / "r.mp4", width=320, height=240)
    rollout(env, policy, 0.4, recorders=[video])
    frames = iio.imread(tmp_path / "r.mp4")
    assert frames.shape == (20, 240, 320, 3)
    assert frames.std() > 5  # not a blank image


@pytest.mark.slow
def test_train_records_a_video_every_k_iterations(tmp_path, needs_rendering):
    import imageio.v3 as iio
    run = tmp_path / "run"
    cmd = [sys.executable, "-m", "locomotion.apps.train", "num_envs=8", "algo.num_steps_per_env=5", "max_iterations=4",
           "video_every=2", "video_length_s=0.1", "sim.num_threads=1", "torch_threads=1", "export=false",
           f"hydra.run.dir={run}"]
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=180,
                       env=dict(os.environ, MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl")))
    assert p.returncode == 0, p.stderr[-2000:]
    videos = sorted((run / "videos").glob("it_*.mp4"))
    assert [v.name for v in videos] == ["it_00002.mp4"]  # iteration 4 is the last: nothing left to record
    assert iio.imread(videos[0]).shape[0] == 5


def test_the_replay_job_writes_an_rrd_of_the_asked_length_on_the_asked_terrain(checkpoint, tmp_path):
    from locomotion.eval.replay import ReplayCfg, replay
    from locomotion.eval.scenarios import terrain_preset
    stairs = terrain_preset("stairs")
    stairs.num_rows, stairs.num_cols = 2, 2
    paths = replay(ReplayCfg(checkpoint=str(checkpoint), duration_s=0.5, num_envs=2, terrain=stairs,
                             command=[0.5, 0.0, 0.0], out_dir=str(tmp_path), num_threads=1))
    (rrd,) = tmp_path.glob("replay_own_terrain_*.rrd")  # named by terrain and time: a second one overwrites nothing
    assert paths["steps"] == 25 and paths["rrd"] == str(rrd)
    assert rrd.stat().st_size > 10_000


def test_the_terrain_job_exports_the_composed_preset(tmp_path):
    from locomotion.envcfg import to_typed
    from locomotion.schemas import compose
    from locomotion.terrain_export import export
    cfg = to_typed(compose("terrain_export", ["terrain=stairs", "terrain.num_rows=1", "terrain.num_cols=1",
                                              "formats=[obj]", "previews=false", f"out_dir={tmp_path}"]))
    paths = export(cfg, "unused")
    assert set(paths) == {"obj"} and Path(paths["obj"]).parent == tmp_path
    text = open(paths["obj"]).read()
    assert text.count("\nv ") > 100 and text.count("\nf ") > 100  # a mesh, not an empty file
