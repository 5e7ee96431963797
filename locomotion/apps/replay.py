"""`replay`: run a checkpoint for T seconds on K envs and write replay.rrd (open with `rerun replay.rrd`)
and optionally replay.mp4 (locomotion/eval/replay.py).

    replay checkpoint=outputs/<run>/model_199.pt terrain=stairs duration_s=10 num_envs=4 video=true
"""

from __future__ import annotations

from omegaconf import DictConfig

from locomotion.apps._cli import run
from locomotion.envcfg import to_typed
from locomotion.eval.replay import validate_replay


def replay(cfg: DictConfig) -> dict:
    from locomotion.eval.replay import replay as write_replay

    paths = write_replay(to_typed(cfg))
    steps = paths.pop("steps")
    for k, p in paths.items():
        print(f"{k}: {p}  ({steps} steps)", flush=True)
    if "rrd" in paths:
        print(f"open it with: rerun {paths['rrd']}", flush=True)
    return paths


def main():
    run("replay", replay, validate_replay)


if __name__ == "__main__":
    main()
