"""Replays: the .rrd read back with rerun's RrdReader, and a headless MP4."""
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
    from locomotion.learn.policy import load_policy, run_config
    from locomotion.env import LocomotionEnv
    cfg = run_config(checkpoint)
    cfg.num_envs, cfg.sim.num_threads = k, 1
    env = LocomotionEnv(cfg)
    return env, load_policy(checkpoint, env, cfg)


def test_rrd_has_the_scene_and_the_simulators_base_position(checkpoint, tmp_path):
    from rerun.chunk import RrdReader
    from locomotion.learn.replay import RerunRecorder, rollout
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
                trunk_rows += list(zip(t, xyz))
    for p in ("/world/terrain", "/world/env0/trunk", "/world/env0/height_scan", "/world/env1/FR_foot", "/world/env0/contact_forces",
              "/plots/velocity/vx", "/plots/velocity/vx_cmd", "/plots/reward/total",
              "/plots/reward/tracking_lin_vel", "/plots/joint_pos/FR_calf_joint", "/plots/torque/RL_hip_joint",
              "/plots/foot_height/leg3"):
        assert p in paths, p
    assert any(p.startswith("/world/env0/trunk/geom") for p in paths)
    times = sorted({t for t, _ in trunk_rows})
    assert len(times) == steps
    last = max(trunk_rows, key=lambda r: r[0])[1]
    np.testing.assert_allclose(np.asarray(last).reshape(3), final_base, atol=1e-6)  # stored as float32


def test_headless_mp4_has_the_expected_frames_and_size(checkpoint, tmp_path, needs_rendering):
    import imageio.v3 as iio
    from locomotion.learn.replay import VideoRecorder, rollout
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
    assert paths["steps"] == 25 and paths["rrd"] == str(tmp_path / "replay.rrd")
    assert (tmp_path / "replay.rrd").stat().st_size > 10_000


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
