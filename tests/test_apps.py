"""The small apps read what a run wrote: plot-run's curves come from metrics.csv, not from anywhere else."""

import csv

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
    from locomotion.learn.plots import read_metrics
    _write_run(tmp_path / "run")
    cols = read_metrics(tmp_path / "run")
    assert cols["mean_return"] == [0.0, 1.5, 3.0, 4.5, 6.0]
    assert np.isnan(cols["Episode_Reward/torques"][0]) and cols["Episode_Reward/torques"][1] == pytest.approx(-0.01)


def test_plot_run_writes_both_figures_and_refuses_a_dir_without_metrics(tmp_path, capsys):
    from locomotion.learn.plots import main
    _write_run(tmp_path / "run")
    assert main([str(tmp_path / "run")]) == 0
    for name in ("curves.png", "reward_terms.png"):
        png = (tmp_path / "run" / name).read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000
    (tmp_path / "empty").mkdir()
    assert main([str(tmp_path / "empty")]) == 2
    assert "no metrics.csv" in capsys.readouterr().err
