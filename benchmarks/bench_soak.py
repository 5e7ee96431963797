"""Long-run soak: train for --minutes and record the training process's memory (RSS) over time.

    .venv/bin/python benchmarks/bench_soak.py --minutes 30 [train overrides...]

Writes outputs/soak/memory.csv and memory.png and prints RSS at a few marks plus the
growth after the warm-up. Memory must not grow after the first minutes. Not a test.
"""
import argparse
import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def rss_mb(pid: int) -> float:
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--minutes", type=float, default=30.0)
    p.add_argument("--every-s", type=float, default=10.0)
    p.add_argument("--warmup-min", type=float, default=5.0)
    p.add_argument("--out", default=str(ROOT / "outputs" / "soak"))
    a, overrides = p.parse_known_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    cmd = [sys.executable, "-m", "locomotion.apps.train", "max_iterations=100000", "max_time_min=null", "save_interval=100",
           f"hydra.run.dir={out}/run", *overrides]
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=open(out / "train.log", "w"), stderr=subprocess.STDOUT)
    t0, rows = time.time(), []
    try:
        while time.time() - t0 < a.minutes * 60 and proc.poll() is None:
            rows.append((time.time() - t0, rss_mb(proc.pid)))
            time.sleep(a.every_s)
    finally:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(30)
        except subprocess.TimeoutExpired:
            proc.kill()
    with open(out / "memory.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["elapsed_s", "rss_mb"])
        w.writerows(rows)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.figure(figsize=(6, 3.2))
    plt.plot([r[0] / 60 for r in rows], [r[1] for r in rows])
    plt.xlabel("minutes")
    plt.ylabel("RSS (MB)")
    plt.title("train: resident memory over a soak run")
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig(out / "memory.png", dpi=110)
    for mark in (1, 5, 10, 20, 30):
        near = [r for r in rows if r[0] >= mark * 60]
        if near:
            print(f"{mark:>3} min: {near[0][1]:.0f} MB")
    after = [r[1] for r in rows if r[0] >= a.warmup_min * 60]
    if len(after) > 1:
        print(f"after {a.warmup_min:.0f} min: min {min(after):.0f} MB, max {max(after):.0f} MB, "
              f"last - first {after[-1] - after[0]:+.0f} MB over {(rows[-1][0] / 60 - a.warmup_min):.0f} min")
    print(f"wrote {out / 'memory.csv'} and {out / 'memory.png'}")


if __name__ == "__main__":
    main()
