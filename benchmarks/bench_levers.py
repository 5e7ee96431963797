"""CPU levers: what one PPO iteration costs (collection vs update) for each setting, side by side.

    .venv/bin/python benchmarks/bench_levers.py [--iterations 3] [--levers default epochs=2 ...] [--base +experiment=teacher_rough]

Each row builds the default training (Go1, flat) with one lever changed and times a few
iterations after a warm-up one; it reports the median collection and update time per
iteration and the end-to-end env-steps/s. What a lever does to learning per env-step
is measured by training runs (docs/benchmarks.md), not here. Not a test.
"""

import argparse
import statistics

import torch

from locomotion.env import LocomotionEnv
from locomotion.schemas import make_train_cfg
from locomotion.learn.ppo.ppo import rsl_rl_cfg
from locomotion.learn.ppo.runner import Runner

LEVERS = [
    ("default", []),
    ("num_envs=512", ["num_envs=512"]),
    ("num_envs=2048", ["num_envs=2048"]),
    ("num_steps_per_env=48", ["algo.num_steps_per_env=48"]),
    ("nets [512,256,128]", ["algo.actor_hidden_dims=[512,256,128]", "algo.critic_hidden_dims=[512,256,128]"]),
    ("nets [128,64]", ["algo.actor_hidden_dims=[128,64]", "algo.critic_hidden_dims=[128,64]"]),
    ("epochs=2", ["algo.ppo.num_learning_epochs=2"]),
    ("minibatches=8", ["algo.ppo.num_mini_batches=8"]),
    ("bf16 autocast off", ["algo.ppo.use_mixed_precision=false"]),
    ("torch_threads=1", ["torch_threads=1"]),
    ("epochs=3", ["algo.ppo.num_learning_epochs=3"]),
    ("minibatches=2", ["algo.ppo.num_mini_batches=2"]),
    ("epochs=3 minibatches=2", ["algo.ppo.num_learning_epochs=3", "algo.ppo.num_mini_batches=2"]),
    ("nets [256,128,64]", ["algo.actor_hidden_dims=[256,128,64]", "algo.critic_hidden_dims=[256,128,64]"]),
    (
        "nets [256,128,64] epochs=3",
        [
            "algo.actor_hidden_dims=[256,128,64]",
            "algo.critic_hidden_dims=[256,128,64]",
            "algo.ppo.num_learning_epochs=3",
        ],
    ),
    (
        "nets [256,128,64] num_steps_per_env=12",
        ["algo.actor_hidden_dims=[256,128,64]", "algo.critic_hidden_dims=[256,128,64]", "algo.num_steps_per_env=12"],
    ),
    ("nets [256,128]", ["algo.actor_hidden_dims=[256,128]", "algo.critic_hidden_dims=[256,128]"]),
    ("sim.num_threads=1 torch_threads=1", ["sim.num_threads=1", "torch_threads=1"]),
    ("symmetry off", ["algo.symmetry.enabled=false"]),
    ("physics 200 Hz", ["sim=200hz"]),  # the default is 100 Hz (conf/sim/, docs/benchmarks.md section 26)
]


def measure(overrides, iterations):
    cfg = make_train_cfg(overrides)
    torch.set_num_threads(int(cfg.torch_threads))
    env = LocomotionEnv(cfg)
    runner = Runner(env, rsl_rl_cfg(cfg), log_dir=None)
    times = []
    progress = runner.logger.after_log

    def after_log(kw, extras):
        times.append((kw["collect_time"], kw["learn_time"]))
        progress(kw, extras)

    runner.logger.after_log = after_log
    runner.learn(iterations + 1)
    times = times[1:]
    c = statistics.median(t[0] for t in times)
    u = statistics.median(t[1] for t in times)
    steps = cfg.num_envs * cfg.algo.num_steps_per_env
    return c, u, steps / (c + u)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--iterations", type=int, default=3)
    p.add_argument("--levers", nargs="*", help="names of the rows to run (default: all)")
    p.add_argument("--base", nargs="*", default=[], help="overrides under every row, e.g. +experiment=teacher_rough")
    a = p.parse_args()
    unknown = set(a.levers or []) - {n for n, _ in LEVERS}
    if unknown:
        p.error(f"unknown lever(s) {sorted(unknown)}; known: {[n for n, _ in LEVERS]}")
    print("| lever | collect s/it | update s/it | env-steps/s end to end |")
    print("|---|---|---|---|")
    for name, ov in LEVERS:
        if a.levers and name not in a.levers:
            continue
        c, u, fps = measure([*a.base, *ov], a.iterations)
        print(f"| {name} | {c:.2f} | {u:.2f} | {fps:,.0f} |", flush=True)


if __name__ == "__main__":
    main()
