"""`replay`: run a checkpoint for T seconds on K envs and write replay.rrd (open with `rerun replay.rrd`)
and optionally replay.mp4 (locomotion/eval/replay.py).

    replay checkpoint=outputs/<run>/model_199.pt terrain=stairs duration_s=10 num_envs=4 video=true
"""

from __future__ import annotations

import logging

from omegaconf import DictConfig

from locomotion.apps._cli import run
from locomotion.envcfg import to_typed
from locomotion.eval.replay import validate_replay

log = logging.getLogger(__name__)


def replay(cfg: DictConfig) -> dict:
    from locomotion.eval.replay import replay as write_replay

    paths = write_replay(to_typed(cfg))
    steps = paths.pop("steps")
    for k, p in paths.items():
        log.info(f"{k}: {p}  ({steps} steps)")
    if "rrd" in paths:
        log.info(f"open it with: rerun {paths['rrd']}")
    return paths


def main():
    run("replay", replay, validate_replay)


if __name__ == "__main__":
    main()
