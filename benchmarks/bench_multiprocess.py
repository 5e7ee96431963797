"""1 process vs K processes (torchrun, gloo) at the same total env count: end-to-end env-steps/s.

    .venv/bin/python benchmarks/bench_multiprocess.py [--iterations 12] [--num-envs 1024]

1 process: num_envs envs, MuJoCo and torch on all cores. K processes: num_envs / K envs each, one
MuJoCo and one torch thread each; gradients all-reduced every minibatch. The first two iterations are
warm-up. Not a test.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def rate(run_dir: Path, skip: int = 2) -> float:
    rows = list(csv.DictReader(open(run_dir / "metrics.csv")))[skip:]
    steps = sum(float(r["collect_time_s"]) + float(r["learn_time_s"]) for r in rows)
    per_it = float(rows[0]["env_steps"]) / float(rows[0]["iteration"])
    return per_it * len(rows) / steps


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--iterations", type=int, default=12)
    p.add_argument("--num-envs", type=int, default=1024)
    p.add_argument("--procs", type=int, default=2)
    a = p.parse_args()
    common = [f"max_iterations={a.iterations}", "max_time_min=null", "export=false", "save_interval=1000"]
    tmp = Path(tempfile.mkdtemp(prefix="bench_mp_"))
    one = tmp / "one"
    subprocess.run([sys.executable, "-m", "locomotion.apps.train", *common, f"num_envs={a.num_envs}",
                    f"hydra.run.dir={one}"], cwd=ROOT, check=True, capture_output=True)
    many = tmp / "many"
    env = dict(os.environ, OMP_NUM_THREADS="1")
    subprocess.run([sys.executable, "-m", "torch.distributed.run", f"--nproc_per_node={a.procs}", "--master_port=29577",
                    "-m", "locomotion.apps.train", *common, f"num_envs={a.num_envs // a.procs}", "sim.num_threads=1",
                    "torch_threads=1", f"hydra.run.dir={many}"], cwd=ROOT, check=True, capture_output=True, env=env)
    r1, rk = rate(one), rate(many)
    print(f"| setup | env-steps/s end to end |\n|---|---|\n| 1 process, {a.num_envs} envs, 2 threads | {r1:,.0f} |\n"
          f"| {a.procs} processes x {a.num_envs // a.procs} envs, 1 thread each (gloo) | {rk:,.0f} |\n"
          f"| ratio | {rk / r1:.2f} |")


if __name__ == "__main__":
    main()
