"""stable-baselines3's SAC through its own VecEnv over the Face (the wiring: benchmarks/offpolicy_libraries.py)."""

from __future__ import annotations

import time

import numpy as np
import torch
from torch import nn

from .harness import HIDDEN, Clock, Face, evaluate, make_face, warmup_steps


def run(a, clock: Clock) -> dict:
    import stable_baselines3
    from stable_baselines3 import SAC
    from stable_baselines3.common.callbacks import BaseCallback

    from locomotion.learn.sac.sb3_vec_env import ForwardingVecEnv

    class SB3VecEnv(ForwardingVecEnv):
        """A stable_baselines3 VecEnv over the Face (same_step autoreset, torch arrays viewed as numpy)."""

        def __init__(self, face: Face):
            self.env = self.face = face
            self._actions = None
            super().__init__(face.num_envs, face.single_observation_space, face.single_action_space)

        def reset(self):
            obs, _ = self.face.reset(seed=self._seeds[0])
            self._reset_seeds()
            self._reset_options()
            return obs.numpy()

        def step_async(self, actions: np.ndarray) -> None:
            self._actions = actions

        def step_wait(self):
            obs, reward, terminated, truncated, info = self.face.step(torch.from_numpy(self._actions))
            done = terminated | truncated
            infos: list[dict] = [{} for _ in range(self.num_envs)]
            if bool(done.any()):
                final, time_out = info["final_obs"], truncated & ~terminated
                for i in torch.nonzero(done).flatten().tolist():
                    infos[i] = {"terminal_observation": final[i].numpy(), "TimeLimit.truncated": bool(time_out[i])}
            return obs.numpy(), reward.numpy(), done.numpy(), infos

    class Budget(BaseCallback):
        def __init__(self, deadline: float):
            super().__init__()
            self.deadline = deadline

        def _on_step(self) -> bool:
            return time.perf_counter() < self.deadline

    _, face = make_face(a, "same_step")
    venv = SB3VecEnv(face)
    n, w = a.num_envs, warmup_steps(a)
    model = SAC(
        "MlpPolicy",
        venv,
        learning_rate=a.lr,
        buffer_size=a.buffer_size,
        learning_starts=w * n,  # no update during the warm-up (uniform random actions below this count)
        batch_size=a.batch_size,
        tau=a.tau,
        gamma=a.gamma,
        train_freq=1,
        gradient_steps=a.gradient_steps,
        ent_coef=f"auto_{a.ent_coef_init}",
        target_entropy="auto",
        policy_kwargs={"net_arch": {"pi": list(HIDDEN), "qf": list(HIDDEN)}, "activation_fn": nn.ReLU},
        device=a.device,
        seed=a.seed,
        verbose=0,
    )
    never = 10**12
    model.learn(total_timesteps=2 * n, log_interval=never)
    t = time.perf_counter()
    model.learn(total_timesteps=(w - 2) * n, reset_num_timesteps=False, log_interval=never)
    clock.collect((w - 2) * n, time.perf_counter() - t)
    assert model._n_updates == 0 and model.replay_buffer is not None
    assert model.replay_buffer.size() * n == min(w * n, a.buffer_size // n * n)

    t = time.perf_counter()
    model.train(gradient_steps=a.bench_updates, batch_size=a.batch_size)
    clock.bench(a.bench_updates, time.perf_counter() - t)

    model.learning_starts = 0
    face.stats.clear()
    steps0, updates0 = model.num_timesteps, model._n_updates
    t = time.perf_counter()
    model.learn(
        total_timesteps=never,
        callback=Budget(t + 60.0 * a.minutes),
        reset_num_timesteps=False,
        log_interval=never,
    )
    clock.train(
        env_steps=model.num_timesteps - steps0,
        updates=model._n_updates - updates0,
        seconds=time.perf_counter() - t,
        stats=face.stats,
    )
    clock.out.update(total_env_steps=model.num_timesteps, total_updates=model._n_updates)
    clock.out.update(evaluate(a, lambda obs: model.predict(obs.numpy(), deterministic=True)[0]))
    venv.close()
    return {"version": stable_baselines3.__version__}
