"""sim.skip_static_geoms on the rough grid: env and raw steps/s with and without, side by side.

    .venv/bin/python benchmarks/bench_skip_static.py [--num-envs 1024] [--repeats 4]

Two envs of the perceptive teacher's task (rough_teacher, teacher randomization, 10 x 20 rough grid with
~2,900 box geoms), one per setting, stepped alternately with the same random actions; "raw" is Batch.step on
each env's own batch with the same ctrl. Reports medians, the ratio, and checks the trajectories are equal.
Not a test: timings go in docs/benchmarks.md.
"""
import argparse
import resource
import statistics
import time

import torch

from bench_env_throughput import time_env  # benchmarks/ is the script's directory
from locomotion.env import LocomotionEnv
from locomotion.envcfg import make_env_cfg


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--num-envs", type=int, default=1024)
    p.add_argument("--steps", type=int, default=10)
    p.add_argument("--repeats", type=int, default=4)
    p.add_argument("--threads", type=int, default=2)
    a = p.parse_args()
    n = a.num_envs
    envs, rss = {}, {}
    for skip in (False, True):
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        envs[skip] = LocomotionEnv(make_env_cfg(num_envs=n, task="rough_teacher", terrain="rough",
                                                randomization="teacher",
                                                **{"sim.num_threads": a.threads, "sim.skip_static_geoms": skip}))
        envs[skip].step(torch.zeros(n, 12))
        rss[skip] = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1e6  # GB (ru_maxrss is kB)
    g = torch.Generator().manual_seed(0)
    acts = [0.3 * torch.randn(n, 12, generator=g) for _ in range(8)]
    env_rate, raw_rate = {False: [], True: []}, {False: [], True: []}
    for _ in range(a.repeats):
        for skip, e in envs.items():
            env_rate[skip].append(n * a.steps / time_env(e, a.steps, acts))
        for skip, e in envs.items():
            t = time.perf_counter()
            for _ in range(a.steps):
                e.sim.batch.step(nstep=e.decimation)
            raw_rate[skip].append(n * a.steps / (time.perf_counter() - t))
    print(f"N = {n}, {a.threads} threads, median of {a.repeats} x {a.steps} steps")
    print("| skip_static_geoms | env steps/s | raw steps/s | build memory (GB, max RSS growth) |")
    print("|---|---|---|---|")
    for skip in (False, True):
        print(f"| {str(skip).lower()} | {statistics.median(env_rate[skip]):,.0f} | "
              f"{statistics.median(raw_rate[skip]):,.0f} | {rss[skip]:.2f} |")
    print(f"ratio env {statistics.median(env_rate[True]) / statistics.median(env_rate[False]):.2f}, "
          f"raw {statistics.median(raw_rate[True]) / statistics.median(raw_rate[False]):.2f}")
    print("trajectories equal:", torch.equal(envs[False].sim.qpos, envs[True].sim.qpos))


if __name__ == "__main__":
    main()
