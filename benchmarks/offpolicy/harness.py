"""What the three SAC runners share: the Face every library sees, episode statistics, the evaluation, the MLP
and the phase timings (benchmarks/offpolicy_libraries.py says what each phase measures)."""

from __future__ import annotations

import math
import time
from collections import deque
from typing import Any, Callable

import gymnasium as gym
import numpy as np
import torch
from torch import nn

from locomotion.gym_env import GymVectorEnv, make_vector

LIBRARIES = ("sb3", "skrl", "torchrl")
HIDDEN = (256, 256)
LOG_STD_MIN, LOG_STD_MAX = -20.0, 2.0  # SB3's SAC clamp; skrl's GaussianMixin defaults; set for torchrl below
LAST_EPISODES = 100


class EpisodeStats:
    """Returns and lengths of episodes from a same_step stream (the ending step's reward is the episode's)."""

    def __init__(self, num_envs: int):
        self.ret = torch.zeros(num_envs, dtype=torch.float64)
        self.len = torch.zeros(num_envs, dtype=torch.long)
        self.returns: deque[float] = deque(maxlen=LAST_EPISODES)
        self.lengths: deque[int] = deque(maxlen=LAST_EPISODES)
        self.ended = self.falls = 0

    def update(self, reward, terminated, truncated) -> None:
        terminated, truncated = torch.as_tensor(terminated), torch.as_tensor(truncated)
        self.ret += torch.as_tensor(reward, dtype=torch.float64)
        self.len += 1
        done = terminated | truncated
        if bool(done.any()):
            ids = torch.nonzero(done).flatten()
            self.returns.extend(self.ret[ids].tolist())
            self.lengths.extend(self.len[ids].tolist())
            self.ended += len(ids)
            self.falls += int(terminated.sum())
            self.ret[ids], self.len[ids] = 0.0, 0

    def clear(self) -> None:
        """Forget the ended episodes (the running ones keep counting)."""
        self.returns.clear()
        self.lengths.clear()
        self.ended = self.falls = 0


class Face(gym.vector.VectorWrapper):
    """What every library sees: actions in [-1, 1]^A mapped onto the env's box, info without the nested
    "obs_groups" dict, episode statistics. action_map "box": affine onto [low, high] (the docs' face: a tanh
    actor covers every reachable target; 0 is the box centre); "centered": a * max(|low|, |high|) clipped to the
    box (0 is the default pose), or a * action_bound where that is given (action units around the default pose)."""

    def __init__(self, env: GymVectorEnv, action_map: str = "box", action_bound: float | None = None):
        super().__init__(env)
        self.autoreset_mode = env.autoreset_mode  # torchrl's GymWrapper reads it as an attribute
        low = torch.as_tensor(env.single_action_space.low)
        high = torch.as_tensor(env.single_action_space.high)
        if action_map == "box":
            self._mid, self._half = (high + low) / 2, (high - low) / 2
        else:
            self._mid, self._half = torch.zeros_like(low), torch.maximum(low.abs(), high.abs())
            if action_bound is not None:
                self._half = torch.full_like(low, action_bound)
        self._low, self._high = low, high
        shape = env.single_action_space.shape
        self.single_action_space = gym.spaces.Box(-1.0, 1.0, shape, np.float32)
        self.action_space = gym.vector.utils.batch_space(self.single_action_space, env.num_envs)
        self.stats = EpisodeStats(env.num_envs)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        info.pop("obs_groups", None)
        return obs, info

    def step(self, actions):
        a = torch.as_tensor(actions, dtype=torch.float32).clamp(-1.0, 1.0)
        env_action = torch.minimum(torch.maximum(self._mid + self._half * a, self._low), self._high)
        obs, reward, terminated, truncated, info = self.env.step(env_action)
        info.pop("obs_groups", None)
        self.stats.update(reward, terminated, truncated)
        return obs, reward, terminated, truncated, info


def make_face(a, autoreset_mode: str) -> tuple[GymVectorEnv, Face]:
    gv = make_vector(
        num_envs=a.num_envs,
        robot="go1",
        task="velocity",
        overrides={"sim.num_threads": a.threads, **dict(kv.split("=", 1) for kv in a.override)},
        autoreset_mode=autoreset_mode,
        array_type="torch",
    )
    return gv, Face(gv, a.action_map, a.action_bound)


def warmup_steps(a) -> int:
    return max(math.ceil(a.warmup / a.num_envs), 20)


def evaluate(a, act) -> dict:
    """act(obs (N, D) tensor) -> (N, A) actions in [-1, 1], deterministic; a fresh env, next_step autoreset."""
    gv, face = make_face(a, "next_step")
    obs, _ = face.reset(seed=a.seed + 1000)
    steps = round(a.eval_seconds / gv.env.step_dt)
    err_sum = cmd_sum = 0.0
    count = falls = 0
    prev_done = torch.zeros(a.num_envs, dtype=torch.bool)
    t = time.perf_counter()
    with torch.no_grad():
        for _ in range(steps):
            obs, _, terminated, truncated, _ = face.step(act(obs))
            terminated, truncated = torch.as_tensor(terminated), torch.as_tensor(truncated)
            done = terminated | truncated
            valid = ~(done | prev_done)  # done: the env has started over; prev_done: the ignored restart step
            cmd = gv.env.command.vel[:, :2]
            err = torch.linalg.norm(cmd - gv.env.state.base_lin_vel_b[:, :2], dim=1)
            err_sum += float(err[valid].sum())
            cmd_sum += float(torch.linalg.norm(cmd, dim=1)[valid].sum())
            count += int(valid.sum())
            falls += int(terminated.sum())
            prev_done = done
    face.close()
    return {
        "eval_sim_s": steps * gv.env.step_dt,
        "eval_wall_s": time.perf_counter() - t,
        "track_err_xy": err_sum / max(count, 1),
        "cmd_xy_mean": cmd_sum / max(count, 1),
        "eval_falls": falls,
        "fall_rate": falls / a.num_envs,
    }


def mlp(n_in: int, n_out: int) -> nn.Sequential:
    layers, last = [], n_in
    for h in HIDDEN:
        layers += [nn.Linear(last, h), nn.ReLU()]
        last = h
    return nn.Sequential(*layers, nn.Linear(last, n_out))


class Clock:
    """Per-phase timings and counts, flattened into the JSON line."""

    def __init__(self):
        self.out: dict[str, Any] = {}

    def collect(self, transitions: int, seconds: float) -> None:
        self.out.update(
            collect_transitions=transitions, collect_s=seconds, collect_env_steps_per_s=transitions / seconds
        )

    def bench(self, updates: int, seconds: float) -> None:
        self.out.update(bench_updates=updates, bench_s=seconds, updates_per_s=updates / seconds)

    def train(self, *, env_steps: int, updates: int, seconds: float, stats: EpisodeStats) -> None:
        self.out.update(
            train_s=seconds,
            train_env_steps=env_steps,
            train_updates=updates,
            train_env_steps_per_s=env_steps / seconds,
            train_updates_per_s=updates / seconds,
            episodes_ended=stats.ended,
            episode_falls=stats.falls,
            ep_return_mean=float(np.mean(stats.returns)) if stats.returns else None,
            ep_len_mean=float(np.mean(stats.lengths)) if stats.lengths else None,
            ep_last_n=len(stats.returns),
        )


def warm_up(a, clock: Clock, step: Callable[[], None]) -> None:
    """warmup_steps batched steps of step(), the first 2 untimed: the collection benchmark."""
    w = warmup_steps(a)
    for _ in range(2):
        step()
    t = time.perf_counter()
    for _ in range(w - 2):
        step()
    clock.collect((w - 2) * a.num_envs, time.perf_counter() - t)


def bench_updates(a, clock: Clock, update: Callable[[], None]) -> None:
    """--bench-updates calls of update() alone: the updates benchmark."""
    t = time.perf_counter()
    for _ in range(a.bench_updates):
        update()
    clock.bench(a.bench_updates, time.perf_counter() - t)


def train_for_minutes(a, clock: Clock, face: Face, step: Callable[[], None]) -> int:
    """step() (a batched env step and its --gradient-steps updates) until --minutes of wall clock are spent,
    the episodes counted from the start of it; returns the batched steps taken."""
    face.stats.clear()
    steps, t = 0, time.perf_counter()
    deadline = t + 60.0 * a.minutes
    while time.perf_counter() < deadline:
        step()
        steps += 1
    n, g = a.num_envs, a.gradient_steps
    clock.train(env_steps=steps * n, updates=steps * g, seconds=time.perf_counter() - t, stats=face.stats)
    return steps
