"""`evaluate`'s schema: which scenario, how many robots per row, the rows' values."""

from __future__ import annotations

from dataclasses import dataclass, field

from omegaconf import MISSING

from locomotion.errors import ConfigError, check_choice, check_positive
from locomotion.learn import checkpoints


@dataclass
class EvaluateCfg:
    checkpoint: str = MISSING  # model_<it>.pt inside a train run dir (its config.yaml is used)
    scenario: str = "velocity_grid"
    envs_per_command: int = 32
    episode_length_s: float = 20.0
    settle_s: float = 1.0  # transient after reset excluded from tracking errors
    command_scale: float | None = None  # velocity grid speeds x this; None: fit to the trained vx range
    num_threads: int = 0
    torch_threads: int = 2
    output_json: str | None = None  # default: <run dir>/eval_<scenario>.json
    seed: int = 1
    # terrain scenarios (locomotion/eval/scenarios.py); envs_per_command robots per row
    speed_m_s: float = 0.5  # forward command, heading held
    # stairs rollouts; null: 10 s to climb (the teacher issue's limit), episode_length_s (20 s) to descend (the
    # issue sets no time for the descent; within 10 s it is a speed test: descents take 8.4-10 s at 0.5 m/s)
    stairs_time_limit_s: float | None = None
    height_noise_scale: float = 1.0  # a student's height noise: 1 as at the end of its training, 0 clean heights
    step_heights_m: list[float] = field(default_factory=lambda: [0.08, 0.12, 0.16])
    difficulties: list[float] = field(default_factory=lambda: [0.5, 1.0])  # fractal, blocks
    push_velocities_m_s: list[float] = field(default_factory=lambda: [0.5, 1.0, 1.5])
    frictions: list[float] = field(default_factory=lambda: [0.5, 0.75, 1.0, 1.25])


STAIRS_UP_TIME_LIMIT_S = 10.0  # EvaluateCfg.stairs_time_limit_s=null: the climb's limit
SCENARIOS = ("velocity_grid", "stairs_up", "stairs_down", "fractal", "blocks", "push", "friction")
_ROW_BOUNDS = {
    "step_heights_m": (0.0, 0.5, True),
    "difficulties": (0.0, 1.0, False),
    "push_velocities_m_s": (0.0, 10.0, False),
    "frictions": (0.0, 5.0, True),
}  # lo, hi, lo excluded


def validate_evaluate(cfg) -> None:
    checkpoints.require_file(cfg.checkpoint)
    check_choice("scenario", cfg.scenario, SCENARIOS, what="scenario")
    check_positive("envs_per_command", cfg.envs_per_command)
    check_positive("episode_length_s", cfg.episode_length_s)
    check_positive("settle_s", cfg.settle_s, allow_zero=True)
    if cfg.command_scale is not None and not 0.0 < cfg.command_scale <= 2.0:
        raise ConfigError("command_scale", f"must be in (0, 2], got {cfg.command_scale}")
    if cfg.settle_s >= cfg.episode_length_s:
        raise ConfigError("settle_s", f"must be shorter than episode_length_s ({cfg.episode_length_s})")
    check_positive("speed_m_s", cfg.speed_m_s, allow_zero=True)
    if cfg.stairs_time_limit_s is not None:
        check_positive("stairs_time_limit_s", cfg.stairs_time_limit_s)
    if not 0.0 <= cfg.height_noise_scale <= 5.0:
        raise ConfigError("height_noise_scale", f"must be in [0, 5], got {cfg.height_noise_scale}")
    shortest_stairs_s = cfg.stairs_time_limit_s or STAIRS_UP_TIME_LIMIT_S
    if cfg.settle_s >= shortest_stairs_s:
        raise ConfigError("settle_s", f"must be shorter than the stairs time limit ({shortest_stairs_s} s)")
    for key, (lo, hi, open_lo) in _ROW_BOUNDS.items():
        values = list(cfg[key])
        if not values:
            raise ConfigError(key, "needs at least one value")
        if any(not lo <= v <= hi for v in values) or (open_lo and min(values) <= lo):
            raise ConfigError(key, f"values must be in {'(' if open_lo else '['}{lo}, {hi}], got {values}")
