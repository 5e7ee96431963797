"""Sweeps and scale-out: joblib multirun + sweep-summary, Optuna, and 2-process gloo training."""
import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch

ROOT = Path(__file__).resolve().parents[1]
TINY = ["quick_check=false", "num_envs=8", "algo.num_steps_per_env=4", "max_iterations=1", "export=false", "torch_threads=1"]


def _run(cmd, timeout=300, env=None):
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=timeout, env=env)
    assert p.returncode == 0, (p.stdout[-1500:], p.stderr[-3000:])
    return p


def _job_dirs(sweep: Path) -> dict[int, Path]:
    """Job dirs are named <num>_<overrides> (hydra.sweep.subdir)."""
    return {int(p.name.split("_", 1)[0]): p for p in sweep.iterdir() if (p / ".hydra").is_dir()}


@pytest.mark.slow
def test_joblib_multirun_with_a_bad_job_and_sweep_summary(tmp_path):
    """Three jobs, the middle one invalid (gamma 1.5): the other two train, the bad one is recorded as failed."""
    sweep = tmp_path / "sweep"
    two_iterations = [o if o != "max_iterations=1" else "max_iterations=2" for o in TINY]  # first != last row
    p = _run([sys.executable, "-m", "locomotion.apps.train", "-m", *two_iterations, "algo.ppo.gamma=0.99,1.5,0.98",
              "hydra/launcher=joblib", "hydra.launcher.n_jobs=2", f"hydra.sweep.dir={sweep}"])
    assert "error: job 1 failed: algo.ppo.gamma: must be a number in [0, 1], got 1.5" in p.stderr
    jobs = _job_dirs(sweep)
    assert "algo.ppo.gamma=0.98" in jobs[2].name  # named by its overrides
    assert (jobs[0] / "metrics.csv").is_file() and (jobs[2] / "metrics.csv").is_file()
    assert not (jobs[1] / "metrics.csv").exists() and (jobs[1] / "failed.txt").read_text().startswith("algo.ppo.gamma")
    _run([sys.executable, "-m", "locomotion.apps.sweep_summary", str(sweep)])
    import csv
    rows = {r["job"]: r for r in csv.DictReader(open(sweep / "summary.csv"))}
    assert set(rows) == {j.name for j in jobs.values()}
    assert rows[jobs[1].name]["failed"].startswith("algo.ppo.gamma") and list(rows)[-1] == jobs[1].name  # last
    for i in (0, 2):  # each job's row carries its own run's last metrics.csv row
        r, last = rows[jobs[i].name], list(csv.DictReader(open(jobs[i] / "metrics.csv")))[-1]
        assert r["failed"] == "" and ("algo.ppo.gamma=0.99" if i == 0 else "algo.ppo.gamma=0.98") in r["overrides"]
        assert float(r["iterations"]) == float(last["iteration"])
        assert float(r["mean_return"]) == pytest.approx(float(last["mean_return"]), nan_ok=True)
    assert (sweep / "curves.png").stat().st_size > 1000


@pytest.mark.slow
def test_a_reward_term_the_preset_leaves_out_is_switched_on_and_swept_from_the_command_line(tmp_path):
    sweep = tmp_path / "terms"
    _run([sys.executable, "-m", "locomotion.apps.train", "-m", *TINY, "+task.rewards.stand_still.weight=-0.5,-2",
          "+task.rewards.feet_stumble.params.ratio=3", f"hydra.sweep.dir={sweep}", "sim.num_threads=1"])
    from omegaconf import OmegaConf

    from locomotion.env import LocomotionEnv
    from locomotion.learn.ppo.ppo import TrainCfg
    jobs = _job_dirs(sweep)
    for job, weight in ((0, -0.5), (1, -2.0)):
        cfg = OmegaConf.merge(OmegaConf.structured(TrainCfg), OmegaConf.load(jobs[job] / "config.yaml"))
        cfg.num_envs, cfg.sim.num_threads = 2, 1
        active = {name: w for name, _, w, *_ in LocomotionEnv(cfg).reward_manager.terms}
        assert active["stand_still"] == weight  # the term the preset leaves out is on, at the swept weight
        assert "feet_stumble" not in active  # params alone (weight 0) switch nothing on
        assert active["tracking_lin_vel"] == 1.0  # the preset's terms are all still there
        assert cfg.task.rewards.feet_stumble.params == {"ratio": 3}


def test_new_observation_and_termination_terms_get_their_defaults_and_keep_the_preset():
    from locomotion.schemas import make_train_cfg
    cfg = make_train_cfg(["+task.observations.policy.terms.base_height.scale=2",
                          "+task.terminations.bad_orientation.params.max_roll_rad=0.5"])
    terms = cfg.task.observations.policy.terms
    assert terms.base_height.scale == 2.0 and terms.base_height.noise == 0.0 and terms.base_height.clip is None
    assert list(terms)[:-1] == list(make_train_cfg([]).task.observations.policy.terms)  # appended, none lost
    assert dict(cfg.task.terminations.bad_orientation.params) == {"max_roll_rad": 0.5, "max_pitch_rad": 1.0}


def test_make_env_cfg_switches_on_a_term_the_preset_leaves_out():
    from locomotion.envcfg import make_env_cfg
    cfg = make_env_cfg(**{"task.rewards.stand_still.weight": -0.5})
    assert cfg.task.rewards.stand_still.weight == -0.5 and cfg.task.rewards.tracking_lin_vel.weight == 1.0
    with pytest.raises(Exception, match="wieght"):
        make_env_cfg(**{"task.rewards.stand_still.wieght": -0.5})


@pytest.mark.slow
def test_optuna_sweep_of_2_trials(tmp_path):
    sweep = tmp_path / "optuna"
    p = _run([sys.executable, "-m", "locomotion.apps.train", "-m", *TINY, "+experiment=optuna_ppo",
              "hydra.sweeper.n_trials=2", f"hydra.sweep.dir={sweep}", "sim.num_threads=1"], timeout=400)
    assert "evaluate: lin_vel_error_m_s" in p.stdout
    assert (sweep / "optimization_results.yaml").is_file()
    jobs = _job_dirs(sweep)
    assert (jobs[0] / "eval_velocity_grid.json").is_file() and (jobs[1] / "eval_velocity_grid.json").is_file()


@pytest.mark.slow
def test_two_process_gloo_training_ends_with_identical_weights(tmp_path):
    run = tmp_path / "ddp"
    env = dict(os.environ, OMP_NUM_THREADS="1")
    import socket
    with socket.socket() as s:  # a free port on this machine, not a fixed one another run may hold
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    _run([sys.executable, "-m", "torch.distributed.run", "--nproc_per_node=2", f"--master_port={port}",
          "-m", "locomotion.apps.train", *TINY, "max_iterations=2", "sim.num_threads=1", "save_rank_weights=true",
          f"hydra.run.dir={run}"], env=env)
    a, b = torch.load(run / "rank0_actor.pt"), torch.load(run / "rank1_actor.pt")
    assert set(a) == set(b) and all(torch.equal(a[k], b[k]) for k in a)
    from omegaconf import OmegaConf
    assert OmegaConf.load(run / "config.yaml").seed == 0  # rank 0 logs; rank 1 ran with seed 1 on its own envs
