"""The small apps read what a run wrote: plot-run's curves come from metrics.csv, not from anywhere else."""

import csv
import json

import numpy as np
import pytest


def _write_run(run, n=5):
    run.mkdir(parents=True)
    keys = ["iteration", "wall_time_s", "mean_return", "Metrics/lin_vel_error_m_s", "Metrics/ang_vel_error_rad_s",
            "mean_episode_length", "Episode_Reward/tracking_lin_vel", "Episode_Reward/torques"]
    with open(run / "metrics.csv", "w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        for i in range(n):
            w.writerow({"iteration": i + 1, "wall_time_s": 2.0 * i, "mean_return": i * 1.5,
                        "Metrics/lin_vel_error_m_s": 1.0 / (i + 1), "Metrics/ang_vel_error_rad_s": 0.5,
                        "mean_episode_length": 10 * i, "Episode_Reward/tracking_lin_vel": 0.1 * i,
                        "Episode_Reward/torques": "" if i == 0 else -0.01 * i})


def test_read_metrics_returns_columns_with_gaps_as_nan(tmp_path):
    from locomotion.learn.io.plots import read_metrics
    _write_run(tmp_path / "run")
    cols = read_metrics(tmp_path / "run")
    assert cols["mean_return"] == [0.0, 1.5, 3.0, 4.5, 6.0]
    assert np.isnan(cols["Episode_Reward/torques"][0]) and cols["Episode_Reward/torques"][1] == pytest.approx(-0.01)


def test_plot_run_writes_both_figures_and_refuses_a_dir_without_metrics(tmp_path, capsys):
    from locomotion.learn.io.plots import main
    _write_run(tmp_path / "run")
    assert main([str(tmp_path / "run")]) == 0
    for name in ("curves.png", "reward_terms.png"):
        png = (tmp_path / "run" / name).read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000
    (tmp_path / "empty").mkdir()
    assert main([str(tmp_path / "empty")]) == 2
    assert "no metrics.csv" in capsys.readouterr().err


@pytest.mark.slow
def test_every_app_logs_to_its_run_dir_and_verbose_0_keeps_only_warnings(tmp_path):
    import subprocess
    import sys
    from pathlib import Path
    root = Path(__file__).resolve().parents[1]
    tiny = ["num_envs=8", "algo.num_steps_per_env=4", "max_iterations=2", "export=false", "torch_threads=1"]
    runs = {v: tmp_path / f"v{v}" for v in (0, 1)}
    out = {}
    for v, run in runs.items():
        p = subprocess.run([sys.executable, "-m", "locomotion.apps.train", *tiny, f"verbose={v}",
                            f"hydra.run.dir={run}"], cwd=root, capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, p.stderr[-2000:]
        out[v] = p.stdout
    log = (runs[1] / "train.log").read_text()
    assert "it 2/2 |" in log and "[INFO][locomotion.learn.ppo.runner]" in log  # Hydra's job log, time and level
    assert "it 2/2 |" in out[1] and "it 1/2 |" not in out[0] and "training wall time" not in out[0]
    assert (runs[0] / "model_1.pt").is_file()  # quiet, not idle
    # the run ends with one line saying whether the policy walks, and its JSON
    (line,) = [x for x in log.splitlines() if "quick check of model_1.pt" in x]
    assert "nominal physics): lin err" in line and "targets <= 0.10, <= 0.15, <= 1 %: not met" in line  # 2 iterations
    assert json.loads((runs[1] / "quick_check.json").read_text())["met"] is False
