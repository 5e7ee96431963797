"""`replay`'s schema and job: a checkpoint's policy run for a while on a few envs, written as a rerun
recording and/or an MP4 (the recorders: learn/io/replay.py)."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

from omegaconf import MISSING

from locomotion.envcfg import TerrainSchema, validate_terrain
from locomotion.errors import COUNT, COUNT_OR_ZERO, POSITIVE, Bound, ConfigError, bounded, check_bounds
from locomotion.learn.io.checkpoints import run_config_node


@dataclass
class ReplayCfg:
    checkpoint: str = MISSING
    duration_s: float = bounded(10.0, POSITIVE)
    num_envs: int = bounded(4, COUNT)
    terrain: TerrainSchema | None = None  # `terrain=<conf/terrain/name>`; None: the checkpoint's own
    command: list[float] | None = None  # fixed [vx, vy, yaw rate]; None: the task's resampled commands
    rrd: bool = True
    video: bool = False
    video_width: int = bounded(480, Bound(16, 4096, integer=True))
    video_height: int = bounded(320, Bound(16, 4096, integer=True))
    out_dir: str | None = None  # default: the checkpoint's run dir
    num_threads: int = bounded(0, COUNT_OR_ZERO)  # physics threads (0: all cores)
    seed: int = 2
    verbose: int = bounded(1, Bound(0, 2, integer=True))  # 0: warnings only, 1: progress, 2: debug


def validate_replay(cfg) -> None:
    check_bounds(cfg)
    run_config_node(cfg.checkpoint)  # readable, ours, and carries the config of its run
    if cfg.command is not None and len(cfg.command) != 3:
        raise ConfigError("command", f"expected [vx, vy, yaw_rate], got {list(cfg.command)}")
    if cfg.terrain is not None:
        validate_terrain(cfg.terrain)
    if not (cfg.rrd or cfg.video):
        raise ConfigError("rrd", "nothing to write: set rrd=true or video=true")


def replay_stem(terrain: str | None = None) -> str:
    """A replay's file names: what it ran on and when (a second replay neither overwrites the first's .rrd
    nor leaves its .mp4 beside a new .rrd)."""
    return f"replay_{terrain or 'own_terrain'}_{time.strftime('%Y-%m-%d_%H-%M-%S')}"


def replay(cfg: ReplayCfg, stem: str | None = None) -> dict:
    """Run cfg.checkpoint's policy and write <stem>.rrd and/or <stem>.mp4 (default stem: replay_stem());
    returns {kind: path}."""
    from locomotion.env import LocomotionEnv
    from locomotion.learn.io.policy import load_policy, run_config
    from locomotion.learn.io.replay import RerunRecorder, VideoRecorder, rollout

    train_cfg = run_config(cfg.checkpoint)
    train_cfg.num_envs, train_cfg.seed, train_cfg.sim.num_threads = cfg.num_envs, cfg.seed, cfg.num_threads
    if cfg.terrain is not None:
        train_cfg.terrain = cfg.terrain
    if cfg.command is not None:  # a fixed command means a fixed yaw rate too, not heading steering
        train_cfg.task.commands.heading_command = False
    env = LocomotionEnv(train_cfg)
    policy = load_policy(cfg.checkpoint, env, train_cfg)
    from locomotion.pretrained import output_dir

    out = Path(cfg.out_dir or output_dir(cfg.checkpoint))
    stem = stem or replay_stem()
    recorders, paths = [], {}
    if cfg.rrd:
        recorders.append(RerunRecorder(env, out / f"{stem}.rrd", num_envs=cfg.num_envs))
        paths["rrd"] = str(out / f"{stem}.rrd")
    if cfg.video:
        recorders.append(VideoRecorder(env, out / f"{stem}.mp4", width=cfg.video_width, height=cfg.video_height))
        paths["video"] = str(out / f"{stem}.mp4")
    steps = rollout(env, policy, cfg.duration_s, recorders=recorders, command=cfg.command)
    paths["steps"] = steps
    return paths
