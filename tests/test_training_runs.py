"""What a training run promises, checked in-process on tiny runs: the time budget's final checkpoint,
init_from, resume against an uninterrupted run, and the student's noise schedule."""

import csv

import pytest
import torch

from locomotion.learn.ppo.ppo import train
from locomotion.schemas import make_train_cfg

TINY = ["num_envs=16", "algo.num_steps_per_env=8", "sim.num_threads=1", "torch_threads=1", "export=false"]


def _rows(run):
    return list(csv.DictReader(open(run / "metrics.csv")))


def _mlp(path):
    sd = torch.load(path, weights_only=False)["actor_state_dict"]
    return {k: v for k, v in sd.items() if k.startswith("mlp.")}


def test_the_time_budget_ends_the_run_with_a_checkpoint_of_its_last_iteration(tmp_path):
    run = train(make_train_cfg([*TINY, "max_iterations=100000", "max_time_min=0.05", "save_interval=1000"]),
                tmp_path / "run")
    last = int(_rows(run)[-1]["iteration"])
    assert 1 <= last < 100000
    assert sorted(p.name for p in run.glob("model_*.pt")) == sorted({"model_0.pt", f"model_{last - 1}.pt"})
    assert torch.load(run / f"model_{last - 1}.pt", weights_only=False)["iter"] == last - 1


def test_init_from_starts_a_new_run_from_the_weights_not_the_iteration(tmp_path):
    a = train(make_train_cfg([*TINY, "max_iterations=2", "max_time_min=null"]), tmp_path / "a")
    start = _mlp(a / "model_1.pt")
    b = train(make_train_cfg([*TINY, "max_iterations=1", "max_time_min=null", "algo.ppo.learning_rate=1e-12",
                              f"init_from={a / 'model_1.pt'}"]), tmp_path / "b")
    assert [r["iteration"] for r in _rows(b)] == ["1"]  # a new run: its own count from 1
    got = _mlp(b / "model_0.pt")  # one update at a vanishing learning rate: still a's weights
    assert all(torch.allclose(got[k], start[k], atol=1e-6) for k in start)
    scratch = _mlp(train(make_train_cfg([*TINY, "max_iterations=1", "max_time_min=null"]), tmp_path / "c")
                   / "model_0.pt")
    assert not all(torch.allclose(scratch[k], start[k], atol=1e-3) for k in start)


def test_a_resumed_run_continues_the_count_optimizer_and_curriculum_not_the_episodes(tmp_path):
    """What resume claims (docs/architecture.md): iteration, weights, optimizer, normalizers, RNG and the
    curriculum continue; the simulator's state is not saved, so the envs restart. Its first iteration starts
    from exactly the weights the uninterrupted run had at that point."""
    terrain = ["terrain=stairs", "terrain.num_rows=3", "terrain.num_cols=2", "terrain.tile_size_m=4.0"]
    full = train(make_train_cfg([*TINY, *terrain, "max_iterations=4", "max_time_min=null", "save_interval=1"]),
                 tmp_path / "full")
    half = train(make_train_cfg([*TINY, *terrain, "max_iterations=2", "max_time_min=null", "save_interval=1"]),
                 tmp_path / "half")
    assert all(torch.equal(_mlp(half / "model_1.pt")[k], v) for k, v in _mlp(full / "model_1.pt").items())
    ck = torch.load(half / "model_1.pt", weights_only=False)
    assert "optimizer_state_dict" in ck and ck["infos"]["env_state"]["curriculum"]["level"].shape == (16,)
    resumed = train(make_train_cfg([*TINY, *terrain, "max_iterations=4", "max_time_min=null", "save_interval=1",
                                    f"resume={half / 'model_1.pt'}"]), tmp_path / "resumed")
    assert [r["iteration"] for r in _rows(resumed)] == ["3", "4"]
    got = torch.load(resumed / "model_3.pt", weights_only=False)
    assert got["iter"] == 3 and set(got) == set(ck)
    steps = lambda d: float(d["optimizer_state_dict"]["state"][0]["step"])  # Adam's update count
    per_iteration = steps(torch.load(half / "model_0.pt", weights_only=False))
    assert per_iteration > 0 and steps(got) == steps(ck) + 2 * per_iteration  # two more iterations, not restarted


@pytest.mark.parametrize("start,n,it,want", [(0.0, 100, 0, 0.0), (0.0, 100, 50, 0.5), (0.2, 100, 50, 0.6),
                                             (0.0, 100, 500, 1.0), (0.3, 0, 0, 1.0)])
def test_the_height_noise_curriculum_ramps_linearly_to_full(start, n, it, want):
    from locomotion.learn.distill.distill import DistillCfg, noise_scale
    cfg = DistillCfg(teacher="x", noise_scale_start=start, noise_curriculum_iterations=n)
    assert noise_scale(cfg, it) == pytest.approx(want)
