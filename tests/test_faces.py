"""The two faces over the same step: rsl-rl's OnPolicyRunner and gymnasium's VectorEnv."""
import numpy as np
import torch


from locomotion.envcfg import make_env_cfg


def test_rsl_rl_runner_runs_2_iterations(tmp_path):
    from locomotion.env import LocomotionEnv
    from locomotion.schemas import make_train_cfg
    from locomotion.learn.ppo.ppo import rsl_rl_cfg
    from locomotion.learn.ppo.runner import Runner
    cfg = make_train_cfg(["num_envs=16", "sim.num_threads=1", "algo.num_steps_per_env=8"])
    env = LocomotionEnv(cfg)
    runner = Runner(env, rsl_rl_cfg(cfg), log_dir=str(tmp_path))
    before = [p.clone() for p in runner.alg.get_policy().parameters()]
    runner.learn_until(2)
    after = list(runner.alg.get_policy().parameters())
    assert any(not torch.equal(a, b) for a, b in zip(after, before)), "PPO did not update the actor"
    assert (tmp_path / "model_1.pt").exists() and (tmp_path / "metrics.csv").exists()
    assert len((tmp_path / "metrics.csv").read_text().strip().splitlines()) == 3


