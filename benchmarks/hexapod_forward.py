"""Seed 003's forward walker: its lateral drift over an episode, and its heading against a steering offset.

    python benchmarks/hexapod_forward.py <run>/model_<it>.pt [--seconds 60] [--envs 16] [--steer -0.3 0 0.3]
        [--gravity 10.79 --kp 9.0] [--json out.json]

Each offset: --envs robots on the checkpoint's own task, the death wall removed, for --seconds with the
deterministic policy, the yaw it observes biased by the offset (seed 003 section 5.2; yaw_in_episode_frame's
steer_rad). Per offset, over the robots that did not fall: forward distance and lateral drift (m, in the frame of
the episode's start heading: the final |y| and the largest |y|), the heading over the run's last quarter and the
path's heading over its last half (rad), and how many fell. --gravity (m/s^2) and --kp (every joint, N m/rad)
put a walker in the changed world of seed 003's adaptation (section 5.3: hexapod_seed003_adapt_side.yaml). The drift at offset 0 is the seed's "drifting from
the X-axis by up to 10 meters" measure; heading against offset is its steering (it held course within +-0.3 rad).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import torch


def in_frame(xy_w: torch.Tensor, frame_yaw_rad: torch.Tensor) -> torch.Tensor:
    """(T, N, 2) positions (m, world) to the episode frame: x along the start heading, y to its left, from the
    first position."""
    d = xy_w - xy_w[:1]
    c, s = torch.cos(frame_yaw_rad), torch.sin(frame_yaw_rad)
    return torch.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], -1)


def rollout(  # noqa: PLR0913
    checkpoint: str,
    steer_rad: float,
    *,
    envs: int,
    seconds: float,
    seed: int = 0,
    gravity_m_s2: float | None = None,
    kp: float | None = None,
) -> dict:
    from locomotion import api
    from locomotion import math as lm
    from locomotion.env import LocomotionEnv

    policy, cfg = api.load_policy(checkpoint)
    cfg.num_envs, cfg.seed = envs, seed
    cfg.task.episode_length_s = seconds + 10.0
    cfg.task.terminations.pop("death_wall", None)
    if gravity_m_s2 is not None:
        cfg.sim.gravity_m_s2 = gravity_m_s2
    if kp is not None:
        cfg.robot.kp = {".*": kp}
    for group in cfg.task.observations.values():
        term = group.terms.get("yaw_in_episode_frame")
        if term is not None:
            term.params = {**term.params, "steer_rad": steer_rad}
    env = LocomotionEnv(cfg)
    obs = env.get_observations()
    fell = torch.zeros(envs, dtype=torch.bool)
    xy, yaw = [], []
    with torch.no_grad():
        for _ in range(round(seconds / env.step_dt)):
            obs, _, _, extras = env.step(policy(obs))
            fell |= extras["terminated"]  # a fallen robot restarts: its path after that is not counted
            xy.append(env.state.base_pos_w[:, :2].clone())
            yaw.append(lm.yaw_in_frame(env.state.base_quat_w, env.command.frame_yaw_rad))
    p = in_frame(torch.stack(xy), env.command.frame_yaw_rad)
    heading = torch.stack(yaw)
    ok = ~fell
    half, quarter = p.shape[0] // 2, p.shape[0] // 4
    path = p[-1] - p[half]

    def mean(x: torch.Tensor) -> float:
        return float(x[ok].mean()) if ok.any() else float("nan")

    return {
        "steer_rad": steer_rad,
        "forward_m": mean(p[-1, :, 0]),
        "drift_final_m": mean(p[-1, :, 1].abs()),
        "drift_max_m": mean(p[:, :, 1].abs().amax(0)),
        "heading_rad": mean(heading[-quarter:].mean(0)),
        "path_heading_rad": mean(torch.atan2(path[:, 1], path[:, 0])),
        "fell": int(fell.sum()),
        "envs": envs,
        "seconds": seconds,
    }


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    p.add_argument("checkpoint")
    p.add_argument("--seconds", type=float, default=60.0)
    p.add_argument("--envs", type=int, default=16)
    p.add_argument("--steer", type=float, nargs="*", default=[0.0])
    p.add_argument("--gravity", type=float, default=None)
    p.add_argument("--kp", type=float, default=None)
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    world = {"gravity_m_s2": args.gravity, "kp": args.kp}
    rows = [rollout(args.checkpoint, s, envs=args.envs, seconds=args.seconds, **world) for s in args.steer]
    print(
        "| steer (rad) | forward (m) | drift, final (m) | drift, max (m) | heading (rad) | path heading (rad) | fell |"
    )
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['steer_rad']:+.2f} | {r['forward_m']:.2f} | {r['drift_final_m']:.2f} | {r['drift_max_m']:.2f} | "
            f"{r['heading_rad']:+.3f} | {r['path_heading_rad']:+.3f} | {r['fell']}/{r['envs']} |"
        )
    if args.json is not None:
        args.json.write_text(json.dumps(rows, indent=1))
    return 0 if all(math.isfinite(r["forward_m"]) for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
