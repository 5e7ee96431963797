"""Env step cost of each action space on one robot, side by side in one run.

    .venv/bin/python benchmarks/bench_actions.py [--robot a1] [--num-envs 1024] [--threads 2]

Repeats alternate the action spaces and the median is reported, with each space's ratio to joint_position.
Every kind goes through the same actuator (locomotion/actuator.py): joint_position, joint_range, torque,
task_space_ik and cpg write their targets once and step `decimation` substeps in one physics call; task_space
recomputes Jacobians and Cartesian PD torques before every substep (physics rate), so its physics call is
split into `decimation` calls; task_space_ik and cpg solve IK once per policy step.
Not a test: timings go in docs/benchmarks.md.
"""
import argparse
import statistics
import time

import torch

from locomotion.env import LocomotionEnv
from locomotion.envcfg import make_env_cfg

KINDS = ("joint_position", "joint_range", "torque", "task_space", "task_space_ik", "cpg")


def steps_per_s(env, steps, actions) -> float:
    t = time.perf_counter()
    for i in range(steps):
        env.step(actions[i % len(actions)])
    return env.num_envs * steps / (time.perf_counter() - t)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--robot", default="a1")
    p.add_argument("--num-envs", type=int, default=1024)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--steps", type=int, default=50)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--kinds", nargs="+", default=list(KINDS))
    a = p.parse_args()
    torch.set_num_threads(1)
    envs, acts = {}, {}
    for kind in a.kinds:
        cfg = make_env_cfg(robot=a.robot, num_envs=a.num_envs,
                           **{"sim.num_threads": a.threads, "task.actions.kind": kind})
        envs[kind] = LocomotionEnv(cfg)
        g = torch.Generator().manual_seed(0)
        acts[kind] = [(0.3 * torch.randn(a.num_envs, envs[kind].num_actions, generator=g)).clamp(-1, 1)
                      for _ in range(8)]
        steps_per_s(envs[kind], 10, acts[kind])  # warm-up
    rates = {k: [] for k in a.kinds}
    for _ in range(a.repeats):
        for k in a.kinds:
            rates[k].append(steps_per_s(envs[k], a.steps, acts[k]))
    base = statistics.median(rates[a.kinds[0]])
    print(f"| action space | env steps/s | ms per env step | / {a.kinds[0]} |  "
          f"(robot={a.robot}, N={a.num_envs}, threads={a.threads}, {a.repeats} repeats x {a.steps} steps)")
    print("|---|---|---|---|")
    for k in a.kinds:
        m = statistics.median(rates[k])
        print(f"| {k} | {m:,.0f} | {1e3 * a.num_envs / m:.1f} | {m / base:.2f} |", flush=True)


if __name__ == "__main__":
    main()
