"""gymnasium.vector.VectorEnv face over the same LocomotionEnv step, for other RL libraries.

Observations are the 'policy' group as a Box; the other groups come in info["obs_groups"].
Envs reset inside step (autoreset mode SAME_STEP): the returned obs of an ended env is
its first obs of the next episode, and info["final_obs"] holds its last one.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import torch
from gymnasium.vector import AutoresetMode

from locomotion.env import LocomotionEnv


class GymVectorEnv(gym.vector.VectorEnv):
    metadata = {"autoreset_mode": AutoresetMode.SAME_STEP, "render_modes": []}

    def __init__(self, cfg):
        self.env = LocomotionEnv(cfg)
        self.env.return_final_obs = True
        self.num_envs = self.env.num_envs
        obs_dim = self.env.get_observations()["policy"].shape[-1]
        clip = float(self.env.action_term.clip)
        self.single_observation_space = gym.spaces.Box(-np.inf, np.inf, (obs_dim,), np.float32)
        self.single_action_space = gym.spaces.Box(-clip, clip, (self.env.num_actions,), np.float32)
        self.observation_space = gym.vector.utils.batch_space(self.single_observation_space, self.num_envs)
        self.action_space = gym.vector.utils.batch_space(self.single_action_space, self.num_envs)

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self.env.gen.manual_seed(int(seed))
        self.env.reset_all()
        return self._policy(self.env.get_observations()), {}

    def step(self, actions):
        obs, rew, dones, extras = self.env.step(torch.as_tensor(np.asarray(actions), dtype=torch.float32))
        terminated = extras["terminated"].numpy()
        truncated = extras["time_outs"].numpy()
        # gymnasium's info dict: values of any kind
        info: dict[str, Any] = {"obs_groups": {k: v.numpy() for k, v in obs.items() if k != "policy"}}
        if "final_obs" in extras:
            done = dones.numpy()
            final = np.full(self.num_envs, None, dtype=object)
            pol = extras["final_obs"]["policy"].numpy()
            for i in np.flatnonzero(done):
                final[i] = pol[i]
            info["final_obs"] = final
            info["_final_obs"] = done
        return self._policy(obs), rew.numpy().astype(np.float32), terminated, truncated, info

    @staticmethod
    def _policy(obs):
        return obs["policy"].numpy()
