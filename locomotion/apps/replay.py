"""`replay`: run a checkpoint for T seconds on K envs and write replay_<terrain>_<time>.rrd (open it with
`rerun <file>`), optionally the .mp4 of the same name, and the .log of the run beside them, in the
checkpoint's run dir (locomotion/eval/replay.py).

    replay checkpoint=outputs/<run>/model_199.pt terrain=stairs duration_s=10 num_envs=4 video=true
"""

from __future__ import annotations

import logging
from pathlib import Path

from omegaconf import DictConfig

from locomotion.apps._cli import announce, keep_log_beside, run
from locomotion.envcfg import to_typed
from locomotion.eval.replay import validate_replay

log = logging.getLogger(__name__)


def replay(cfg: DictConfig) -> dict:
    from hydra.core.hydra_config import HydraConfig

    from locomotion.eval.replay import replay as write_replay
    from locomotion.eval.replay import replay_stem
    from locomotion.pretrained import output_dir

    typed = to_typed(cfg)
    stem = replay_stem(HydraConfig.get().runtime.choices.get("terrain"))  # the recordings and the log, one name
    keep_log_beside(Path(typed.out_dir or output_dir(typed.checkpoint)) / stem)
    paths = write_replay(typed, stem)
    steps = paths.pop("steps")
    for k, p in paths.items():
        announce(f"{k}: {p}  ({steps} steps)")
    if "rrd" in paths:
        announce(f"open it with: rerun {paths['rrd']}")
    return paths


def main():
    run("replay", replay, validate_replay)


if __name__ == "__main__":
    main()
