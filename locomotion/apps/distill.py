"""`distill`: a DAgger student from a trained teacher (locomotion/learn/distill/distill.py).

distill teacher=outputs/<teacher run>/model_<it>.pt [max_time_min=45]
distill teacher=... resume=outputs/<distill run>/model_<it>.pt
"""

from __future__ import annotations

from omegaconf import DictConfig

from locomotion.apps._cli import announce, run, run_dir
from locomotion.learn.distill.distill import distill as distill_student
from locomotion.learn.distill.distill import validate_distill


def distill(cfg: DictConfig):
    out = distill_student(cfg, run_dir(cfg, "distill"))
    announce(f"run dir: {out}")  # also with verbose=0
    return out


def main():
    run("distill", distill, validate_distill)


if __name__ == "__main__":
    main()
