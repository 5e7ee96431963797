"""Every shipped policy's rollout, recorded to compare two versions of the code (a refactor must not change
what a pretrained policy does). Each card: its policy on a one-robot env built from its own config (seed 0),
`--steps` steps; the actions, the policy observations and the rewards saved as one .npz per card.

    python benchmarks/pretrained_fingerprint.py outputs/fingerprint/before        # record
    python benchmarks/pretrained_fingerprint.py outputs/fingerprint/after --compare outputs/fingerprint/before
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch


def rollout(name: str, steps: int) -> dict[str, np.ndarray]:
    from locomotion import api, pretrained
    from locomotion.env import LocomotionEnv

    policy, cfg = api.load_policy(pretrained.checkpoint(name))
    cfg.num_envs, cfg.seed = 1, 0
    env = LocomotionEnv(cfg)
    obs = env.get_observations()
    acts, pol_obs, rews, dones = [], [], [], []
    with torch.no_grad():
        for _ in range(steps):
            a = policy(obs)
            acts.append(a.numpy().copy())
            pol_obs.append(obs["policy"].numpy().copy())
            obs, r, d, _ = env.step(a)
            rews.append(r.numpy().copy())
            dones.append(d.numpy().copy())
    return {k: np.stack(v) for k, v in dict(actions=acts, obs=pol_obs, rewards=rews, dones=dones).items()}


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", type=Path)
    p.add_argument("--compare", type=Path, default=None)
    p.add_argument("--steps", type=int, default=150)
    p.add_argument("--only", nargs="*", default=None)
    args = p.parse_args(argv)
    from locomotion import pretrained

    torch.set_num_threads(1)
    args.out.mkdir(parents=True, exist_ok=True)
    worst = 0.0
    for name in args.only or pretrained.names():
        rec = rollout(name, args.steps)
        np.savez(args.out / f"{name}.npz", **rec)
        line = f"{name:28s} {args.steps} steps, {int(rec['dones'].sum())} ends, return {rec['rewards'].sum():.6f}"
        if args.compare is not None:
            ref = np.load(args.compare / f"{name}.npz")
            diff = max(float(np.abs(rec[k].astype(float) - ref[k].astype(float)).max()) for k in rec)
            worst = max(worst, diff)
            line += f" | max abs diff vs {args.compare.name}: {diff:.3g}"
        print(line, flush=True)
    if args.compare is not None:
        print(f"worst max abs diff: {worst:.3g} ({'bit-identical' if worst == 0 else 'CHANGED'})")
    return 0 if worst == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
