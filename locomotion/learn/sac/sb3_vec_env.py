"""stable-baselines3's VecEnv over the batched LocomotionEnv (what `algo=sac` trains on).

Observations are the 'policy' group as numpy arrays (views of the env's CPU tensors), actions come in [-1, 1]^A
(SAC's tanh range) and go through the ActionMap. Envs start over on the step that ends them (rsl-rl's
convention, SB3's too): an ended env's info carries its true last observation ("terminal_observation") and
whether it ran out of time ("TimeLimit.truncated"), so SAC bootstraps through time-outs and not through falls.
"""

from __future__ import annotations

from collections import deque
from typing import Any

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3.common.vec_env import VecEnv

from locomotion.learn.sac.sac_policy import ActionMap

LAST_EPISODES = 100  # the return and length in the progress line average this many ended episodes


class ForwardingVecEnv(VecEnv):
    """VecEnv's remaining interface (close, attributes, methods) forwarded to the one batched env, self.env."""

    env: Any

    def close(self) -> None:
        self.env.close()

    def get_attr(self, attr_name, indices=None):
        return [getattr(self.env, attr_name, None) for _ in self._get_indices(indices)]

    def set_attr(self, attr_name, value, indices=None) -> None:
        setattr(self.env, attr_name, value)

    def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
        return [getattr(self.env, method_name)(*method_args, **method_kwargs) for _ in self._get_indices(indices)]

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False for _ in self._get_indices(indices)]


class Sb3VecEnv(ForwardingVecEnv):
    def __init__(self, env, action_map: ActionMap):
        self.env, self.action_map = env, action_map
        env.return_final_obs = True
        obs_dim = env.get_observations()["policy"].shape[-1]
        act_dim = action_map.scale.numel()
        super().__init__(
            env.num_envs,
            gym.spaces.Box(-np.inf, np.inf, (obs_dim,), np.float32),
            gym.spaces.Box(-1.0, 1.0, (act_dim,), np.float32),
        )
        self._actions: np.ndarray | None = None
        self._ret = torch.zeros(env.num_envs, dtype=torch.float64)
        self._len = torch.zeros(env.num_envs, dtype=torch.long)
        self.returns: deque[float] = deque(maxlen=LAST_EPISODES)
        self.lengths: deque[int] = deque(maxlen=LAST_EPISODES)
        self.episode_logs: list[dict] = []  # the env's extras["log"] of the steps where episodes ended
        self.step_metrics: list[dict] = []  # its Metrics/* (tracking errors over all envs) of every step

    def reset(self) -> np.ndarray:
        self.env.reset_all()
        self._ret[:], self._len[:] = 0.0, 0
        return self.env.get_observations()["policy"].numpy()

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = actions

    def step_wait(self):
        assert self._actions is not None, "step_async first"
        with torch.no_grad():
            action = self.action_map(torch.as_tensor(self._actions, dtype=torch.float32))
        obs, reward, dones, extras = self.env.step(action)
        self._count(reward, dones, extras)
        infos: list[dict] = [{} for _ in range(self.num_envs)]
        if bool(dones.any()):
            final, time_out = extras["final_obs"]["policy"], extras["time_outs"] & ~extras["terminated"]
            for i in torch.nonzero(dones).flatten().tolist():
                infos[i] = {"terminal_observation": final[i].numpy(), "TimeLimit.truncated": bool(time_out[i])}
        return obs["policy"].numpy(), reward.numpy(), dones.numpy(), infos

    def _count(self, reward: torch.Tensor, dones: torch.Tensor, extras: dict) -> None:
        self.step_metrics.append({k: v for k, v in extras["log"].items() if k.startswith("Metrics/")})
        self._ret += reward.double()
        self._len += 1
        ids = torch.nonzero(dones).flatten()
        if len(ids):
            self.returns.extend(self._ret[ids].tolist())
            self.lengths.extend(self._len[ids].tolist())
            self._ret[ids], self._len[ids] = 0.0, 0
            self.episode_logs.append(extras["log"])
