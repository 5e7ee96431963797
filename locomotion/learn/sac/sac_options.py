"""`algo.sac_options`: what our SAC adds around stable-baselines3's own keywords (`algo.sac`): seed 003's
learning-rate schedule (section 4.2, lr_schedule.py) and its parallel branch of the policy (section 5.3,
side_branch.py)."""

from __future__ import annotations

from dataclasses import dataclass

from locomotion.errors import COUNT, bounded


@dataclass
class SacOptionsCfg:
    lr_restart_period_steps: int | None = bounded(None, COUNT)  # cosine LR, restarting every this many transitions
    side_branch_width: int | None = bounded(None, COUNT)  # a side branch this wide beside each actor hidden layer
    train_branch: str = "main"  # with a side branch: main or side learns, the other is frozen
