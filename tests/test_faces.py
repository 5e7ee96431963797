"""The two faces over the same step: rsl-rl's OnPolicyRunner and gymnasium's VectorEnv."""
import numpy as np
import torch
from gymnasium.vector import AutoresetMode

from locomotion.envcfg import make_env_cfg


def test_rsl_rl_runner_runs_2_iterations(tmp_path):
    from locomotion.env import LocomotionEnv
    from locomotion.schemas import make_train_cfg
    from locomotion.learn.ppo import rsl_rl_cfg
    from locomotion.learn.runner import Runner
    cfg = make_train_cfg(["num_envs=16", "sim.num_threads=1", "algo.num_steps_per_env=8"])
    env = LocomotionEnv(cfg)
    runner = Runner(env, rsl_rl_cfg(cfg), log_dir=str(tmp_path))
    before = [p.clone() for p in runner.alg.get_policy().parameters()]
    runner.learn_until(2)
    after = list(runner.alg.get_policy().parameters())
    assert any(not torch.equal(a, b) for a, b in zip(after, before)), "PPO did not update the actor"
    assert (tmp_path / "model_1.pt").exists() and (tmp_path / "metrics.csv").exists()
    assert len((tmp_path / "metrics.csv").read_text().strip().splitlines()) == 3


def test_gymnasium_face_steps_with_its_declared_spaces():
    from locomotion.gym_env import GymVectorEnv
    env = GymVectorEnv(make_env_cfg(num_envs=4, **{"sim.num_threads": 1, "task.episode_length_s": 0.2}))
    assert env.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    env.action_space.seed(0)
    saw_end = False
    for _ in range(12):
        obs, rew, term, trunc, info = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs)
        assert rew.shape == (4,) and term.dtype == bool and trunc.dtype == bool
        if (term | trunc).any():
            saw_end = True
            i = int(np.flatnonzero(term | trunc)[0])
            assert info["final_obs"][i].shape == env.single_observation_space.shape
    assert saw_end  # 0.2 s episodes time out within 12 steps
