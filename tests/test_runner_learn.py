"""The Runner runs rsl-rl's learn() one iteration per call (so a time budget can end a run after any iteration):
the same training as one call of rsl-rl's own runner, one TensorBoard writer, and rsl-rl's checkpoints."""

import torch
from rsl_rl.runners import OnPolicyRunner

from locomotion.env import LocomotionEnv
from locomotion.learn.ppo.ppo import rsl_rl_cfg
from locomotion.learn.ppo.runner import Runner
from locomotion.schemas import make_train_cfg

TINY = ["num_envs=16", "algo.num_steps_per_env=8", "sim.num_threads=1", "torch_threads=1", "save_interval=2"]


def _trained(runner_class, log_dir, iterations: int, **kw):
    cfg = make_train_cfg(TINY)
    torch.manual_seed(cfg.seed)
    env = LocomotionEnv(cfg)
    runner = runner_class(env, rsl_rl_cfg(cfg), log_dir=log_dir, **kw)
    runner.learn(iterations, init_at_random_ep_len=True)
    return runner


def test_learning_one_iteration_per_call_trains_exactly_as_rsl_rls_single_call(tmp_path):
    ours = _trained(Runner, str(tmp_path / "ours"), 5)
    theirs = _trained(OnPolicyRunner, None, 5)
    a, b = ours.alg.get_policy().state_dict(), theirs.alg.get_policy().state_dict()
    assert set(a) == set(b) and all(torch.equal(a[k], b[k]) for k in a)
    assert ours.current_learning_iteration == theirs.current_learning_iteration == 4
    run = tmp_path / "ours"
    assert sorted(p.name for p in run.glob("model_*.pt")) == ["model_0.pt", "model_2.pt", "model_4.pt"]
    assert len(list(run.glob("events.out.tfevents.*"))) == 1  # one writer for the run, not one per call
    assert len((run / "metrics.csv").read_text().strip().splitlines()) == 1 + 5


def test_a_spent_time_budget_stops_after_the_iteration_and_saves_it(tmp_path):
    cfg = make_train_cfg(TINY)
    runner = Runner(LocomotionEnv(cfg), rsl_rl_cfg(cfg), log_dir=str(tmp_path))
    runner.learn_until(100, max_time_s=0.0)  # spent before the first iteration ends
    assert runner.current_learning_iteration == 0
    assert sorted(p.name for p in tmp_path.glob("model_*.pt")) == ["model_0.pt"]
    assert not runner.logger.writer_open  # closed at the run's end
