"""How mirror-equivariant trained policies are: mean |pi(M o) - M pi(o)| / mean |pi(o)| over 50 steps of 256 envs
of each checkpoint's own training env (M: learn/ppo/symmetry.py's mirror of its robot and task).

    .venv/bin/python benchmarks/symmetry_equivariance.py outputs/symmetry/off_s0 outputs/symmetry/on_s0 ...
"""
import sys

import torch

from locomotion.env import LocomotionEnv
from locomotion.learn.ppo import symmetry
from locomotion.learn.io.policy import load_checkpoint
from locomotion.learn.io.runs import resolve_checkpoint


def equivariance_error(checkpoint: str, num_envs: int = 256, steps: int = 50) -> float:
    policy, cfg = load_checkpoint(checkpoint)
    cfg.num_envs = num_envs
    env = LocomotionEnv(cfg)
    m = symmetry.mirror_of(env)
    obs, errs, sizes = env.get_observations(), [], []
    with torch.inference_mode():
        for _ in range(steps):
            a = policy(obs)
            errs.append((policy(m.observations(obs)) - m.actions(a)).abs().mean())
            sizes.append(a.abs().mean())
            obs, *_ = env.step(a)
    return float(torch.stack(errs).mean() / torch.stack(sizes).mean())


if __name__ == "__main__":
    torch.set_num_threads(2)
    print("| run | relative equivariance error |\n|---|---|")
    for run in sys.argv[1:]:
        print(f"| {run} | {equivariance_error(resolve_checkpoint(run)):.3f} |", flush=True)
