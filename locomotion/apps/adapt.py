"""`adapt`: RMA's phase 2, the adaptation module of a phase-1 policy (locomotion/learn/distill/adapt.py, learn/distill/rma.py).

adapt teacher=outputs/<phase-1 run>/model_<it>.pt [max_time_min=15]
adapt teacher=... resume=outputs/<adapt run>/model_<it>.pt
"""

from __future__ import annotations

from omegaconf import DictConfig

from locomotion.apps._cli import announce, run, run_dir
from locomotion.learn.distill.adapt import adapt as adapt_module
from locomotion.learn.distill.adapt import validate_adapt


def adapt(cfg: DictConfig):
    out = adapt_module(cfg, run_dir(cfg, "adapt"))
    announce(f"run dir: {out}")  # also with verbose=0
    return out


def main():
    run("adapt", adapt, validate_adapt)


if __name__ == "__main__":
    main()
