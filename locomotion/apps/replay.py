"""`replay`: run a checkpoint for T seconds on K envs and write replay.rrd (open with `rerun replay.rrd`)
and optionally replay.mp4.

    replay checkpoint=outputs/<run>/model_199.pt terrain=stairs duration_s=10 num_envs=4 video=true
"""
from __future__ import annotations

from pathlib import Path

import torch
from hydra.core.config_store import ConfigStore
from omegaconf import OmegaConf

from locomotion.apps._cli import run
from locomotion.config import ReplayCfg, validate_replay

ConfigStore.instance().store(name="replay_schema", node=ReplayCfg)


def replay(cfg) -> dict:
    from locomotion.apps.evaluate import load_policy, run_config
    from locomotion.env import LocomotionEnv
    from locomotion.learn.replay import RerunRecorder, VideoRecorder, rollout
    train_cfg = run_config(cfg.checkpoint)
    train_cfg.num_envs = int(cfg.num_envs)
    train_cfg.seed = int(cfg.seed)
    train_cfg.sim.num_threads = int(cfg.num_threads)
    if cfg.terrain is not None:
        train_cfg.terrain = cfg.terrain
    if cfg.command is not None:  # a fixed command means a fixed yaw rate too, not heading steering
        train_cfg.task.commands.heading_command = False
    env = LocomotionEnv(train_cfg)
    policy = load_policy(cfg.checkpoint, env, train_cfg)
    out = Path(cfg.out_dir or Path(cfg.checkpoint).parent)
    recorders, paths = [], {}
    if cfg.rrd:
        recorders.append(RerunRecorder(env, out / "replay.rrd", cfg.num_envs))
        paths["rrd"] = str(out / "replay.rrd")
    if cfg.video:
        recorders.append(VideoRecorder(env, out / "replay.mp4", cfg.video_width, cfg.video_height))
        paths["video"] = str(out / "replay.mp4")
    steps = rollout(env, policy, cfg.duration_s, recorders, cfg.command)
    for k, p in paths.items():
        print(f"{k}: {p}  ({steps} steps)", flush=True)
    if "rrd" in paths:
        print(f"open it with: rerun {paths['rrd']}", flush=True)
    return paths


def main():
    run("replay", replay, validate_replay)


if __name__ == "__main__":
    main()
