"""Env throughput against raw mujoco.batch stepping of the same compiled model.

    .venv/bin/python benchmarks/bench_env_throughput.py [--num-envs 256 1024 4096] [--threads 2]
    .venv/bin/python benchmarks/bench_env_throughput.py --num-envs 1024 --terrain rough --task rough_teacher --scanner
    .venv/bin/python benchmarks/bench_env_throughput.py --num-envs 1024 --set sim.timestep_s=0.01 sim.decimation=2
    .venv/bin/python benchmarks/bench_env_throughput.py --backend warp --device cuda:0 --terrain plane rough
        # MuJoCo Warp (the warp extra): N = 1024 ... 16384 by default; "raw" is then WarpSim.step alone

Same N, decimation and threads, side by side in one run; repeats alternate env/raw
and the median is reported. The last column, the time inside `Batch.step` over the env step's wall time in the
same steps, is the env/raw ratio without the machine's drift between the two phases. The env step includes actions, physics, state, commands,
terminations, rewards, resets and observations. Not a test: timings go in docs/benchmarks.md.
"""
import argparse
import statistics
import time

import torch
import yaml

from locomotion.env import LocomotionEnv
from locomotion.envcfg import make_env_cfg


WARP_NUM_ENVS = [1024, 2048, 4096, 8192, 16384]


def physics_call(env):
    """The object whose `step` is the physics: mujoco.batch's Batch, or WarpSim itself (its host copies included)."""
    return env.sim.batch if env.cfg.sim.backend == "mujoco_batch" else env.sim


def time_env(env, steps, actions):
    """(wall s of `steps` env steps, s of it inside the physics call): the second, measured in the same steps, gives
    the physics' share of the env step without the machine's drift between the env and raw phases."""
    batch = physics_call(env)
    step = batch.step
    inside = [0.0]

    def timed_step(*args, **kwargs):
        t0 = time.perf_counter()
        out = step(*args, **kwargs)
        inside[0] += time.perf_counter() - t0
        return out

    batch.step = timed_step
    try:
        t = time.perf_counter()
        for i in range(steps):
            env.step(actions[i % len(actions)])
        return time.perf_counter() - t, inside[0]
    finally:
        del batch.step


def time_raw(env, steps, actions):
    """The same actuator targets written to ctrl, then the same physics call (Batch.step, WarpSim.step); nothing else."""
    term, dec = env.action_term, env.decimation
    if env.cfg.sim.backend != "mujoco_batch":
        targets = [(term.default + term.scale * a).to(env.sim.ctrl.dtype) for a in actions]
        t = time.perf_counter()
        for i in range(steps):
            env.sim.ctrl[:, term.actuator_ids] = targets[i % len(targets)]
            env.sim.step(dec)
        return time.perf_counter() - t
    b, ctrl = env.sim.batch, env.sim.batch.bind("ctrl")
    targets = [(term.default + term.scale * a).double().numpy() for a in actions]
    ids = term.actuator_ids.numpy()
    t = time.perf_counter()
    for i in range(steps):
        ctrl[:, ids] = targets[i % len(targets)]
        b.step(nstep=dec)
    return time.perf_counter() - t


def time_scanner(env, steps):
    """The star scan alone (4 x 52 heights per env) on the env's current state, as the observation calls it."""
    from locomotion.sensors.height_scan import StarScanner
    scanner, s = StarScanner(), env.state
    t = time.perf_counter()
    for _ in range(steps):
        scanner.scan(env.terrain, s.foot_pos_w, s.base_quat_w)
    return time.perf_counter() - t


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--num-envs", type=int, nargs="+", default=None,
                   help=f"default: 256 1024 4096 (mujoco_batch), {' '.join(map(str, WARP_NUM_ENVS))} (warp)")
    p.add_argument("--backend", choices=["mujoco_batch", "warp"], default="mujoco_batch", help="sim.backend")
    p.add_argument("--device", default="cpu", help="warp's device (sim.warp_device): cpu, cuda:0")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--torch-threads", type=int, default=2,
                   help="torch's intra-op threads, as train's torch_threads (2); sections before 27 ran with 1")
    p.add_argument("--steps", type=int, default=100)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--terrain", nargs="+", default=[None], help="conf/terrain presets, one table each (plane: none)")
    p.add_argument("--task", default="velocity")
    p.add_argument("--randomization", default=None, help="a conf/randomization preset (default: none)")
    p.add_argument("--scanner", action="store_true", help="also time the star height scan alone")
    p.add_argument("--set", nargs="*", default=[], metavar="KEY=VALUE",
                   help="env config overrides, e.g. sim.timestep_s=0.01 sim.decimation=2 sim.solver_iterations=4")
    a = p.parse_args()
    torch.set_num_threads(a.torch_threads)
    overrides = {k: yaml.safe_load(v) for k, v in (kv.split("=", 1) for kv in a.set)}
    if a.backend == "warp":
        overrides.update({"sim.backend": "warp", "sim.warp_device": a.device})
    for terrain in a.terrain:
        table(a, None if terrain == "plane" else terrain, overrides)


def table(a, terrain, overrides):
    raw = "raw mujoco.batch" if a.backend == "mujoco_batch" else f"raw WarpSim.step ({a.device})"
    print(f"| N | env steps/s | {raw} steps/s | env / raw | physics share of the env step |  (threads={a.threads}, torch threads={a.torch_threads}, {a.set or 'sim defaults'}, "
          f"terrain={terrain or 'plane'}, task={a.task}, randomization={a.randomization or 'none'}, backend={a.backend})")
    print("|---|---|---|---|---|")
    for n in a.num_envs or (WARP_NUM_ENVS if a.backend == "warp" else [256, 1024, 4096]):
        cfg = make_env_cfg(task=a.task, terrain=terrain, randomization=a.randomization, num_envs=n,
                           **{"sim.num_threads": a.threads, **overrides})
        env = LocomotionEnv(cfg)
        g = torch.Generator().manual_seed(0)
        actions = [0.3 * torch.randn(n, env.num_actions, generator=g) for _ in range(8)]
        time_env(env, 10, actions)
        e, r, sc, share = [], [], [], []
        for _ in range(a.repeats):
            wall, physics = time_env(env, a.steps, actions)
            e.append(n * a.steps / wall)
            share.append(physics / wall)
            r.append(n * a.steps / time_raw(env, a.steps, actions))
            if a.scanner:
                sc.append(n * a.steps / time_scanner(env, a.steps))
        me, mr = statistics.median(e), statistics.median(r)
        print(f"| {n} | {me:,.0f} | {mr:,.0f} | {me / mr:.2f} | {statistics.median(share):.3f} |", flush=True)
        if a.scanner:  # per-step times: the scan's share of one env step
            ms = statistics.median(sc)
            print(f"star scan alone: {1e3 * n / ms:.2f} ms per step of {n} envs, env step {1e3 * n / me:.2f} ms: "
                  f"{100 * me / ms:.1f} % of the step (task={a.task})", flush=True)


if __name__ == "__main__":
    main()
