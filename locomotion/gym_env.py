"""gymnasium.vector.VectorEnv face over the same LocomotionEnv step, for other RL libraries.

    import gymnasium as gym
    envs = gym.make_vec("locomotion.gym_env:locomotion/Go1-Velocity-v0", num_envs=256)   # or GymVectorEnv(cfg)

Observations are the 'policy' group as a Box; the other groups come in info["obs_groups"]. Autoreset modes
(https://farama.org/Vector-Autoreset-Mode):
- "next_step" (the default, what gymnasium's wrappers expect): the step that ends an episode returns its true
  last observation; the next step ignores that env's action and returns the first observation of a new
  episode with reward 0 and both flags false. The batched physics steps every env, so that env is started
  over once more after the step (`LocomotionEnv.restart`: no curriculum step, nothing logged).
- "same_step" (rsl-rl's convention): the ended env's returned observation is already its next episode's first;
  info["final_obs"][i] is its last one.
- "disabled": as next_step, and the caller starts ended envs over with reset(options={"reset_mask": done})
  (an ended env stepped without that is started over as in next_step).
array_type="torch" returns torch tensors and takes them, with no copies (the env is torch on the CPU).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, cast

import gymnasium as gym
import numpy as np
import torch
from gymnasium.vector import AutoresetMode

from locomotion.env import LocomotionEnv
from locomotion.errors import check_choice

AUTORESET_MODES = {
    "next_step": AutoresetMode.NEXT_STEP,
    "same_step": AutoresetMode.SAME_STEP,
    "disabled": AutoresetMode.DISABLED,
}
ARRAY_TYPES = ("numpy", "torch")
RENDER_MODES = ("rgb_array",)


class GymVectorEnv(gym.vector.VectorEnv):
    def __init__(
        self,
        cfg,
        *,
        autoreset_mode: str = "next_step",
        render_mode: str | None = None,
        array_type: str = "numpy",
        render_size: tuple[int, int] = (240, 320),
        obs_groups_in_info: bool = True,
    ):
        """cfg: an EnvCfg or EnvCfg-shaped config (locomotion.envcfg.make_env_cfg); render_size: (height, width);
        obs_groups_in_info=False leaves the other observation groups out of info (for tools that read every info
        key as one per-env array, such as torchrl's GymWrapper)."""
        check_choice("autoreset_mode", autoreset_mode, list(AUTORESET_MODES))
        check_choice("array_type", array_type, list(ARRAY_TYPES))
        if render_mode is not None:
            check_choice("render_mode", render_mode, list(RENDER_MODES))
        self.env = LocomotionEnv(cfg)
        self.env.return_final_obs = True
        self.num_envs = self.env.num_envs
        self.device = self.env.device  # where its tensors live (read by skrl's wrappers)
        self.autoreset_mode = AUTORESET_MODES[autoreset_mode]
        self.render_mode, self.array_type, self._render_size = render_mode, array_type, render_size
        self.obs_groups_in_info = obs_groups_in_info
        self.metadata = {
            "autoreset_mode": self.autoreset_mode,
            "render_modes": list(RENDER_MODES),
            "render_fps": int(round(1.0 / self.env.step_dt)),
        }
        obs_dim = self.env.get_observations()["policy"].shape[-1]
        low, high = (b.numpy() for b in self.env.action_term.bounds())
        self.single_observation_space = gym.spaces.Box(-np.inf, np.inf, (obs_dim,), np.float32)
        self.single_action_space = gym.spaces.Box(low, high, dtype=np.float32)
        self.observation_space = gym.vector.utils.batch_space(self.single_observation_space, self.num_envs)
        self.action_space = gym.vector.utils.batch_space(self.single_action_space, self.num_envs)
        self._pending = torch.zeros(self.num_envs, dtype=torch.bool)  # next_step: ended last step, start over now
        self._renderer = None

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """All envs start over; options={"reset_mask": (N,) bool} starts over only those (gymnasium's API)."""
        super().reset(seed=seed)  # seeds self.np_random
        if seed is not None:
            self.env.gen.manual_seed(int(seed))
        mask = None if options is None else options.get("reset_mask")
        if mask is None:
            self.env.reset_all()
            self._pending[:] = False
        else:
            ids = torch.nonzero(torch.as_tensor(np.asarray(mask), dtype=torch.bool)).flatten()
            if len(ids):
                self.env.restart(ids)
            self._pending[ids] = False
        obs = self.env.get_observations()
        return self._out(obs["policy"]), self._info(_tensors(obs))

    def step(self, actions):
        obs, reward, _, extras = self.env.step(torch.as_tensor(actions, dtype=torch.float32))
        terminated, truncated = extras["terminated"].clone(), extras["time_outs"].clone()
        reward = reward.clone()
        groups = _tensors(obs)
        info: dict[str, Any] = {}
        if self.autoreset_mode != AutoresetMode.SAME_STEP:
            ids = torch.nonzero(self._pending).flatten()
            if len(ids):
                self.env.restart(ids)
                groups = _tensors(self.env.get_observations())
                reward[ids], terminated[ids], truncated[ids] = 0.0, False, False
            done = terminated | truncated
            if bool(done.any()):  # the ended envs show their true last observation
                groups = {k: torch.where(done[:, None], extras["final_obs"][k], v) for k, v in groups.items()}
            self._pending = done
        elif "final_obs" in extras:
            done = terminated | truncated
            info["final_obs"], info["_final_obs"] = (
                self._final_obs(extras["final_obs"]["policy"], done),
                self._out(done),
            )
        info.update(self._info(groups))
        return self._out(groups["policy"]), self._out(reward), self._out(terminated), self._out(truncated), info

    def render(self):
        """One frame per env, (H, W, 3) uint8 each, rendered when an item is read (a lazy sequence)."""
        if self.render_mode is None:
            return None
        if self._renderer is None:
            from locomotion.deploy.video import FollowCamera

            height, width = self._render_size
            model = self.env.sim.batch.get_model(0)
            self._renderer = FollowCamera(model, height=height, width=width, base_qpos_adr=self.env.info.base_qpos_adr)
        return _Frames(self.env, self._renderer)

    def close(self, **kwargs):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self.env.close()
        super().close(**kwargs)

    # ------------------------------------------------------------------ internals
    def _out(self, x: torch.Tensor):
        return x if self.array_type == "torch" else x.numpy()

    def _info(self, groups: dict[str, torch.Tensor]) -> dict:
        if not self.obs_groups_in_info:
            return {}
        return {"obs_groups": {k: self._out(v) for k, v in groups.items() if k != "policy"}}

    def _final_obs(self, last: torch.Tensor, done: torch.Tensor):
        if self.array_type == "torch":
            return last  # (N, D): rows of envs that did not end hold their current observation
        final = np.full(self.num_envs, None, dtype=object)  # gymnasium's SyncVectorEnv layout
        for i in np.flatnonzero(done.numpy()):
            final[i] = last[i].numpy()
        return final


def _tensors(obs) -> dict[str, torch.Tensor]:
    return {str(k): cast(torch.Tensor, v) for k, v in obs.items()}


class _Frames(Sequence):
    """One frame per env, env i's qpos posed in the camera's MjData when item i is read."""

    def __init__(self, env: LocomotionEnv, camera):
        self.env, self.camera, self.n = env, camera, env.num_envs

    def __len__(self) -> int:
        return self.n

    def __getitem__(self, i):  # pyright: ignore[reportIncompatibleMethodOverride]
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(self.n))]
        if not -self.n <= i < self.n:
            raise IndexError(i)
        return self.camera.render(self.env.sim.qpos[i % self.n].numpy()).copy()


# ---------------------------------------------------------------------- gymnasium ids
ROBOTS = {
    "go1": "Go1",
    "go2": "Go2",
    "a1": "A1",
    "aliengo": "Aliengo",
    "anymal_c": "AnymalC",
    "spot": "Spot",
    "hexapod": "Hexapod",
}
TASKS = {  # id part -> (task preset, terrain preset or None)
    "Velocity": ("velocity", None),
    "VelocitySeed000": ("velocity_seed000", None),
    "Goal": ("goal", None),
    "RoughTeacher": ("rough_teacher", "rough"),
}


def make_vector(
    num_envs: int = 64,
    *,
    robot: str = "go1",
    task: str = "velocity",
    terrain: str | None = None,
    randomization: str | None = None,
    overrides: dict | None = None,
    **face,
) -> GymVectorEnv:
    """gym.make_vec's entry point: conf/ presets plus dotted overrides ({"sim.num_threads": 1}); face: the
    GymVectorEnv options (autoreset_mode, render_mode, array_type, render_size)."""
    from locomotion.envcfg import make_env_cfg

    cfg = make_env_cfg(robot, task, terrain, randomization=randomization, num_envs=num_envs, **(overrides or {}))
    return GymVectorEnv(cfg, **face)


def register_envs() -> list[str]:
    """locomotion/<Robot>-<Task>-v0 for each robot and task preset, plus the hexapod's seed 003 task."""
    pairs = [(r, t) for r in ROBOTS for t in TASKS]
    ids = []
    for robot, task_id in [*((r, t) for r, t in pairs), ("hexapod", "Seed003")]:
        task, terrain = TASKS.get(task_id, ("hexapod_seed003", None))
        env_id = f"locomotion/{ROBOTS[robot]}-{task_id}-v0"
        if env_id not in gym.registry:
            gym.register(
                env_id,
                vector_entry_point="locomotion.gym_env:make_vector",
                kwargs={"robot": robot, "task": task, "terrain": terrain},
            )
        ids.append(env_id)
    return ids


ENV_IDS = register_envs()
