"""Every terrain scenario of `evaluate` on one checkpoint, as markdown tables plus one JSON.

    .venv/bin/python benchmarks/eval_scenarios.py outputs/<run>/model_<it>.pt [--envs 64] [--out eval_all.json]

Rows: stairs up/down at 8, 12 and 16 cm risers, fractal and blocks at difficulty 0.5 and 1, lateral pushes of
0.5/1.0/1.5 m/s, friction 0.5-1.25 on fractal terrain (locomotion/eval/scenarios.py).
"""

import argparse
import json
import time
from pathlib import Path

import torch

from locomotion.eval import scenarios
from locomotion.learn.io.policy import load_checkpoint
from locomotion.eval.config import EvaluateCfg
from omegaconf import OmegaConf


def main():
    p = argparse.ArgumentParser()
    p.add_argument("checkpoint")
    p.add_argument("--envs", type=int, default=64)
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--scenarios", nargs="+", default=list(scenarios.TERRAIN_SCENARIOS))
    p.add_argument("--out", default=None)
    p.add_argument("--step-heights", type=float, nargs="+", default=None, help="stairs risers (m)")
    p.add_argument("--height-noise-scale", type=float, default=1.0, help="a student's height noise (0: clean)")
    p.add_argument("--stairs-time-limit", type=float, default=None, help="s (default: EvaluateCfg's)")
    p.add_argument("--physics", default="both", choices=["nominal", "training", "both"])
    p.add_argument(
        "--difficulties", type=float, nargs="+", default=None, help="fractal/blocks (default: EvaluateCfg's)"
    )
    p.add_argument("--layout-seeds", type=int, nargs="+", default=None, help="terrain seeds (default: EvaluateCfg's 5)")
    a = p.parse_args()
    torch.set_num_threads(2)
    policy, train_cfg = load_checkpoint(a.checkpoint)
    cfg = OmegaConf.structured(EvaluateCfg(checkpoint=a.checkpoint, envs_per_command=a.envs, num_threads=a.threads))
    if a.step_heights:
        cfg.step_heights_m = a.step_heights
    cfg.height_noise_scale = a.height_noise_scale
    cfg.physics = a.physics
    if a.difficulties:
        cfg.difficulties = a.difficulties
    if a.layout_seeds:
        cfg.layout_seeds = a.layout_seeds
    if a.stairs_time_limit:
        cfg.stairs_time_limit_s = a.stairs_time_limit
    results = {}
    for name in a.scenarios:
        t = time.time()
        r = scenarios.evaluate_scenario(policy, train_cfg, name, cfg=cfg)
        r["wall_s"] = round(time.time() - t, 1)
        results[name] = r
        print(scenarios.format_table(r), f"\n({r['wall_s']} s)\n", flush=True)
    out = Path(a.out or Path(a.checkpoint).parent / "eval_scenarios.json")
    out.write_text(json.dumps({"checkpoint": a.checkpoint, "results": results}, indent=2))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
