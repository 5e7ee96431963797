"""CI smoke training: train 2 iterations, evaluate and export the result; kill and resume."""
import csv
import math
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch

ROOT = Path(__file__).resolve().parents[1]
SMALL = ["quick_check=false", "num_envs=32", "algo.num_steps_per_env=8", "sim.num_threads=1", "torch_threads=1"]


def _train(run_dir, *extra, timeout=180):
    cmd = [sys.executable, "-m", "locomotion.apps.train", *SMALL, f"hydra.run.dir={run_dir}", *extra]
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=timeout)


@pytest.mark.slow
def test_smoke_train_evaluate_export(tmp_path):
    run = tmp_path / "run"
    p = _train(run, "max_iterations=2", "save_interval=1")
    assert p.returncode == 0, p.stderr[-2000:]
    rows = list(csv.DictReader(open(run / "metrics.csv")))
    assert [int(r["iteration"]) for r in rows] == [1, 2] and all(float(r["steps_per_s"]) > 0 for r in rows)
    for f in ("config.yaml", "metrics.csv", "model_0.pt", "model_1.pt", "exported/policy.pt", "exported/policy.onnx"):
        assert (run / f).exists(), f
    assert list(run.glob("events.out.tfevents.*"))

    out = tmp_path / "eval.json"
    cmd = [sys.executable, "-m", "locomotion.apps.evaluate", f"checkpoint={run}/model_1.pt", "envs_per_command=2",
           "episode_length_s=1.0", "settle_s=0.2", "num_threads=1", f"output_json={out}"]
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=180)
    assert p.returncode == 0, p.stderr[-2000:]
    result = json.loads(out.read_text())
    assert [r["command"] for r in result["rows"]][:3] == ["stand", "forward_0.5", "forward_1.0"]
    falls = [r["fall_rate"] for r in result["rows"]]
    assert all(f in (0.0, 0.5, 1.0) for f in falls)  # 2 robots per command
    assert result["summary"]["fall_rate"] == pytest.approx(sum(falls) / len(falls))  # equal rows: the mean
    assert result["summary"]["envs"] == 20 and all(len(r["air_time_fraction"]) == 4 for r in result["rows"])


def test_onnx_and_torchscript_agree_with_the_trained_policy(tiny_run):
    import onnxruntime as ort
    from locomotion.learn.io.policy import load_policy, run_config
    from locomotion.env import LocomotionEnv
    run = tiny_run
    cfg = run_config(run / "model_0.pt")
    cfg.num_envs, cfg.sim.num_threads = 2, 1
    policy = load_policy(run / "model_0.pt", LocomotionEnv(cfg), cfg)
    obs = torch.randn(7, 48) * 3  # a batch size the export never saw; the normalizer is inside
    from tensordict import TensorDict
    with torch.inference_mode():
        ref = policy(TensorDict({"policy": obs}, batch_size=[7])).numpy()
    ts = torch.jit.load(str(run / "exported/policy.pt"))
    np.testing.assert_allclose(ts(obs).detach().numpy(), ref, rtol=1e-5, atol=1e-5)
    sess = ort.InferenceSession(str(run / "exported/policy.onnx"))
    onnx_out = sess.run(["actions"], {"obs": obs.numpy()})[0]
    np.testing.assert_allclose(onnx_out, ref, rtol=1e-4, atol=1e-4)


@pytest.mark.slow
def test_killed_training_resumes_from_its_last_checkpoint(tmp_path):
    run = tmp_path / "run"
    cmd = [sys.executable, "-m", "locomotion.apps.train", *SMALL, "max_iterations=400", "save_interval=2",
           "export=false", f"hydra.run.dir={run}"]
    rng = np.random.default_rng(0)
    for attempt in range(3):  # SIGKILL at random moments, several times; every checkpoint left must load
        proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 300  # a wait that ends at the checkpoints; the bound only stops a hang
        while time.time() < deadline and len(list(run.glob("model_*.pt"))) < 2 * (attempt + 1):
            time.sleep(0.1)
        time.sleep(float(rng.uniform(0.0, 0.5)))
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        for ckpt in run.glob("model_*.pt"):
            d = torch.load(ckpt, weights_only=False)
            assert {"actor_state_dict", "optimizer_state_dict", "iter", "infos"} <= set(d)
        # a kill mid-save may leave the temporary file; it never carries a checkpoint's name
        assert all(t.name.startswith(".model_") and ".pt.tmp" in t.name for t in run.glob(".*tmp*"))
    last = max(run.glob("model_*.pt"), key=lambda p: int(p.stem.split("_")[1]))
    it = torch.load(last, weights_only=False)["iter"]
    resumed = tmp_path / "resumed"
    p = _train(resumed, f"resume={last}", f"max_iterations={it + 3}", "save_interval=1", "export=false")
    assert p.returncode == 0, p.stderr[-2000:]
    assert f"resumed from {last} at iteration {it + 1}" in p.stdout
    assert f"it {it + 2}/{it + 3}" in p.stdout  # continues the count, does not restart at 1
    iters = [int(l.split(",")[0]) for l in (resumed / "metrics.csv").read_text().splitlines()[1:]]
    assert iters == [it + 2, it + 3]
    assert torch.load(resumed / f"model_{it + 2}.pt", weights_only=False)["iter"] == it + 2


def test_velocity_grid_fits_the_trained_command_range():
    from omegaconf import OmegaConf
    from locomotion.eval.velocity_grid import VELOCITY_GRID, velocity_grid

    def cfg(vx, wz):
        return OmegaConf.create({"task": {"commands": {"lin_vel_x": vx, "ang_vel_z": wz}}})

    assert velocity_grid(cfg([-1.0, 1.0], [-1.0, 1.0])) == VELOCITY_GRID  # Go1's default: the grid as written
    small = dict((name, (vx, vy, wz)) for name, vx, vy, wz in velocity_grid(cfg([-0.3, 0.3], [-1.0, 1.0])))
    assert small["forward_0.3"] == (0.3, 0.0, 0.0) and small["left_0.15"] == (0.0, 0.15, 0.0)
    assert small["turn_left_1.0"] == (0.0, 0.0, 1.0) and small["arc_0.15_0.5"] == (0.15, 0.0, 0.5)
    assert max(abs(v[0]) for v in small.values()) <= 0.3  # never beyond what the policy was trained on
    slow_turns = dict((n, v) for n, *v in velocity_grid(cfg([-1.0, 1.0], [-0.5, 0.5])))
    assert slow_turns["turn_right_0.5"] == [0.0, 0.0, -0.5]
    assert dict((n, v) for n, *v in velocity_grid(cfg([-1, 1], [-1, 1]), lin_scale=0.5))["forward_0.5"] == [0.5, 0, 0]


def test_velocity_grid_counts_falls_and_averages_the_survivors():
    """A flailing policy falls: every fall is counted per command, the summary is the mean over equal rows,
    and the metrics of a command whose robots all fell are NaN, not a number computed from fallen robots."""
    from locomotion.envcfg import load_env_cfg, make_env_cfg
    from locomotion.eval.velocity_grid import VELOCITY_GRID, evaluate_velocity_grid
    cfg = load_env_cfg(make_env_cfg(num_envs=1, **{"sim.num_threads": 1}))
    gen = torch.Generator().manual_seed(0)
    flail = lambda obs: 1.0 * torch.randn(obs["policy"].shape[0], 12, generator=gen)  # some fall, some stand
    result = evaluate_velocity_grid(flail, cfg, envs_per_command=4, episode_length_s=3.0, settle_s=0.2,
                                    num_threads=1, commands=VELOCITY_GRID[:4])
    falls = [r["fall_rate"] for r in result["rows"]]
    assert 0 < sum(falls) < len(falls) and all(f in (0.0, 0.25, 0.5, 0.75, 1.0) for f in falls)
    assert result["summary"]["fall_rate"] == pytest.approx(sum(falls) / len(falls))
    for r in result["rows"]:
        assert math.isnan(r["lin_vel_error_m_s"]) == (r["fall_rate"] == 1.0)
