"""The env an evaluation runs in: the policy's own training env, made fixed-length and quiet."""

from __future__ import annotations

import copy

from locomotion.env import LocomotionEnv
from locomotion.envcfg import TerrainSchema
from locomotion.learn.ppo.ppo import TrainCfg
from locomotion.terms.randomization import RandomizationCfg


def eval_env(
    train_cfg: TrainCfg,
    *,
    num_envs: int,
    duration_s: float,
    seed: int,
    threads: int,
    height_noise_scale: float = 1.0,
    randomization: RandomizationCfg | None = None,
    terrain: TerrainSchema | None = None,
) -> LocomotionEnv:
    """No time-out inside duration_s, no heading steering (the caller sets the commands), training observation
    noise off, a student's height noise at height_noise_scale (1: as at the end of its training). randomization
    and terrain replace the training ones when given."""
    cfg = copy.deepcopy(train_cfg)
    cfg.num_envs, cfg.seed, cfg.sim.num_threads = num_envs, seed, threads
    cfg.task.episode_length_s = duration_s + 1.0
    cfg.task.commands.heading_command = False
    if randomization is not None:
        cfg.randomization = randomization
    if terrain is not None:
        cfg.terrain = terrain
    env = LocomotionEnv(cfg)
    env.set_observation_noise(False)
    env.set_height_noise_scale(height_noise_scale)  # a no-op for a teacher
    return env
