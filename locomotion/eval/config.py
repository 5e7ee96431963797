"""`evaluate`'s schema: which scenario, how many robots per row, the rows' values."""

from __future__ import annotations

from dataclasses import dataclass, field

from omegaconf import MISSING

from locomotion.errors import (
    COUNT,
    COUNT_OR_ZERO,
    NON_NEGATIVE,
    POSITIVE,
    Bound,
    ConfigError,
    bounded,
    check_bounds,
    check_choice,
)
from locomotion.learn.io import checkpoints


@dataclass
class EvaluateCfg:
    checkpoint: str = MISSING  # model_<it>.pt inside a train run dir (its config.yaml is used)
    scenario: str = "velocity_grid"  # or a user module's dotted path (docs/architecture.md: "Adding things")
    envs_per_command: int = bounded(32, COUNT)
    episode_length_s: float = bounded(20.0, POSITIVE)
    settle_s: float = bounded(1.0, NON_NEGATIVE)  # transient after reset excluded from tracking errors
    command_scale: float | None = bounded(
        None, Bound(0.0, 2.0, lo_open=True)
    )  # velocity grid speeds x this; None: fit to the trained vx range
    num_threads: int = bounded(0, COUNT_OR_ZERO)  # physics threads (0: all cores)
    torch_threads: int = bounded(2, COUNT)
    output_json: str | None = None  # default: <run dir>/eval_<scenario>.json
    seed: int = 1
    stochastic: bool = False  # a PPO policy's actions sampled as in training (its training curve's policy)
    verbose: int = bounded(1, Bound(0, 2, integer=True))  # 0: warnings only, 1: progress, 2: debug
    # terrain scenarios (locomotion/eval/scenarios.py); envs_per_command robots per row
    speed_m_s: float = bounded(0.5, NON_NEGATIVE)  # forward command, heading held
    # stairs rollouts; null: 10 s to climb (the teacher issue's limit), episode_length_s (20 s) to descend (the
    # issue sets no time for the descent; within 10 s it is a speed test: descents take 8.4-10 s at 0.5 m/s)
    stairs_time_limit_s: float | None = bounded(None, POSITIVE)
    height_noise_scale: float = bounded(
        1.0, Bound(0.0, 5.0)
    )  # a student's height noise: 1 as at the end of its training, 0 clean heights
    step_heights_m: list[float] = field(default_factory=lambda: [0.08, 0.12, 0.16])
    difficulties: list[float] = field(default_factory=lambda: [0.5, 1.0])  # fractal, blocks, gaps, stepping_stones
    push_velocities_m_s: list[float] = field(default_factory=lambda: [0.5, 1.0, 1.5])
    frictions: list[float] = field(default_factory=lambda: [0.5, 0.75, 1.0, 1.25])
    # traversal scenarios (fractal, blocks, friction): success is covering this far along the heading before any
    # end of the episode (4 m: half a tile, legged_gym's promotion distance)
    min_progress_m: float = bounded(4.0, POSITIVE)
    layout_seeds: list[int] = field(default_factory=lambda: [7, 8, 9, 10, 11])  # terrain seeds: one layout each
    # each row under nominal physics, under the policy's training randomization, or both (`randomization` is
    # a config group of train, so this key has another name); the velocity grid: nominal unless `training`
    physics: str = "both"  # nominal, training, both
    # every terrain/goal row's robots carry this payload on the base (kg; its inertia and position: the
    # RandomizationCfg defaults), under either physics pass; null: none beyond the pass's own
    payload_mass_kg: float | None = bounded(None, NON_NEGATIVE)
    # scenario=goal (a policy trained with task.goal): goals at this distance in this many directions around
    # the heading, reached within the limit; on flat ground and/or 3 x 3 tiles of pyramid_stairs, discrete_blocks
    goal_distance_m: float = bounded(3.0, POSITIVE)
    goal_time_limit_s: float = bounded(10.0, POSITIVE)
    goal_directions: int = bounded(8, COUNT)
    goal_terrains: list[str] = field(default_factory=lambda: ["flat"])
    # scenario=directions (eval/directions.py, a direction-bits policy): each bit held for episode_length_s
    direction_min_progress_m: float = bounded(2.0, POSITIVE)
    direction_max_heading_drift_deg: float = bounded(30.0, POSITIVE)
    # scenario=dynamics (eval/dynamics.py): the velocity grid with one physical parameter held per row; these
    # rows: RMA's training range's ends (conf/randomization/rma.yaml) and beyond
    # scenario=robustness (eval/robustness.py): randomized rows from this preset (conf/randomization/) and
    # widened this many times; pushes: push_velocities_m_s; the model variant: this preset
    robustness_randomization: str = "robust"
    robustness_widen: float = bounded(1.5, Bound(1.0, 5.0))
    model_variant: str = "go1_model_variant"
    dynamics: list[str] = field(
        default_factory=lambda: [
            "nominal",
            "friction=0.2",
            "friction=1.5",
            "friction=0.1",
            "motor_strength=0.7",
            "motor_strength=1.3",
            "motor_strength=0.6",
            "added_base_mass_kg=-1",
            "added_base_mass_kg=3",
            "added_base_mass_kg=5",
        ]
    )


STAIRS_UP_TIME_LIMIT_S = 10.0  # EvaluateCfg.stairs_time_limit_s=null: the climb's limit
SCENARIOS = (
    "velocity_grid",
    "stairs_up",
    "stairs_down",
    "fractal",
    "blocks",
    "push",
    "friction",
    "gaps",
    "stepping_stones",
    "goal",
    "dynamics",
    "robustness",
    "directions",
    "episodes",
)


def user_scenario(name: str):
    """A scenario of the user's, by the dotted path of a module (`my_pkg.my_scenario`) that has
    `evaluate(policy, train_cfg, cfg) -> dict` and `format_table(result) -> str`; ConfigError (one line)
    if it cannot be imported or lacks either."""
    import importlib

    if "." not in name:
        raise ConfigError(
            "scenario", f"unknown scenario {name!r}; known: {', '.join(SCENARIOS)}, or a module's dotted path"
        )
    try:
        module = importlib.import_module(name)
    except ImportError as e:
        raise ConfigError("scenario", f"{name}: cannot import it ({e}); known: {', '.join(SCENARIOS)}") from None
    missing = [f for f in ("evaluate", "format_table") if not callable(getattr(module, f, None))]
    if missing:
        raise ConfigError("scenario", f"{name}: a scenario module needs evaluate() and format_table(); lacks {missing}")
    return module


# a terrain scenario's rows: one per value of this setting (the others: per difficulty)
ROWS_FROM = {"stairs_up": "step_heights_m", "stairs_down": "step_heights_m", "push": "push_velocities_m_s"}
ROWS_FROM |= {"friction": "frictions", "goal": "goal_terrains"}


def row_count(cfg, scenario: str) -> int:
    """Rows of one physics pass of a terrain scenario."""
    return len(getattr(cfg, ROWS_FROM.get(scenario, "difficulties")))


GOAL_TERRAINS = ("flat", "pyramid_stairs", "discrete_blocks")
_ROW_BOUNDS = {
    "step_heights_m": (0.0, 0.5, True),
    "difficulties": (0.0, 1.0, False),
    "push_velocities_m_s": (0.0, 10.0, False),
    "frictions": (0.0, 5.0, True),
}  # lo, hi, lo excluded


# scenario=dynamics (eval/dynamics.py): settable per row, as [value, value] ranges of RandomizationCfg; payload_mass_kg puts a payload on the base
DYNAMICS_PARAMETERS = (
    "friction",
    "motor_strength",
    "added_base_mass_kg",
    "kp_scale",
    "kd_scale",
    "payload_mass_kg",
    "action_latency_steps",  # physics substeps, a whole number
    "joint_friction_loss_Nm",
    "joint_damping_Nms_rad",
)


def parse_dynamics_row(text: str, key: str = "dynamics") -> tuple[str, float] | None:
    """`nominal` -> None; `motor_strength=0.6` -> ("motor_strength", 0.6); anything else: a ConfigError."""
    if text == "nominal":
        return None
    name, eq, value = text.partition("=")
    if not eq or name not in DYNAMICS_PARAMETERS:
        raise ConfigError(
            key, f"{text!r}: expected nominal or <parameter>=<value>, parameters: {', '.join(DYNAMICS_PARAMETERS)}"
        )
    try:
        v = float(value)
    except ValueError:
        raise ConfigError(key, f"{text!r}: {value!r} is not a number") from None
    if v < 0 and name != "added_base_mass_kg":
        raise ConfigError(key, f"{text!r}: {name} must be >= 0")
    if name == "action_latency_steps" and not v.is_integer():
        raise ConfigError(key, f"{text!r}: action_latency_steps counts physics substeps, a whole number")
    return name, v


def validate_evaluate(cfg) -> None:
    check_bounds(cfg)
    checkpoints.run_config_node(cfg.checkpoint)  # readable, ours, and carries the config of its run
    if cfg.scenario not in SCENARIOS:
        user_scenario(cfg.scenario)
    check_choice("physics", cfg.physics, ("nominal", "training", "both"))
    if cfg.scenario == "goal":
        for t in cfg.goal_terrains:
            check_choice("goal_terrains", t, GOAL_TERRAINS, what="goal terrain")
        if not checkpoints.run_config_node(cfg.checkpoint).get("task", {}).get("goal"):
            raise ConfigError("scenario", "goal needs a policy trained with task.goal (e.g. train task=goal)")
    if cfg.scenario == "directions" and not (
        checkpoints.run_config_node(cfg.checkpoint).get("task", {}).get("commands", {}).get("directions")
    ):
        raise ConfigError("scenario", "directions needs a policy trained with task.commands.directions (seed 003)")
    if cfg.scenario == "dynamics":
        if not cfg.dynamics:
            raise ConfigError("dynamics", "needs at least one row (nominal or <parameter>=<value>)")
        for text in cfg.dynamics:
            parse_dynamics_row(str(text))
    if cfg.scenario == "robustness":
        from locomotion.eval.robustness import randomization_preset

        randomization_preset(cfg.robustness_randomization, "robustness_randomization")
        randomization_preset(cfg.model_variant, "model_variant")
        if cfg.episode_length_s < cfg.settle_s + 1.0 + 3.0 + 1.0:
            raise ConfigError("episode_length_s", "robustness pushes need >= settle_s + 5 s (a push and 3 s after it)")
    if not cfg.layout_seeds or len(set(cfg.layout_seeds)) != len(cfg.layout_seeds):
        raise ConfigError("layout_seeds", f"needs at least one seed, no repeats; got {list(cfg.layout_seeds)}")
    if cfg.settle_s >= cfg.episode_length_s:
        raise ConfigError("settle_s", f"must be shorter than episode_length_s ({cfg.episode_length_s})")
    check_stairs_up_length(cfg, EvaluateCfg.episode_length_s)
    shortest_stairs_s = cfg.stairs_time_limit_s or STAIRS_UP_TIME_LIMIT_S
    if cfg.settle_s >= shortest_stairs_s:
        raise ConfigError("settle_s", f"must be shorter than the stairs time limit ({shortest_stairs_s} s)")
    for key, (lo, hi, open_lo) in _ROW_BOUNDS.items():
        values = list(cfg[key])
        if not values:
            raise ConfigError(key, "needs at least one value")
        if any(not lo <= v <= hi for v in values) or (open_lo and min(values) <= lo):
            raise ConfigError(key, f"values must be in {'(' if open_lo else '['}{lo}, {hi}], got {values}")


def check_stairs_up_length(cfg, default_s: float) -> None:
    """stairs_up's rollout lasts stairs_time_limit_s (null: 10 s), whatever episode_length_s says: a changed
    episode_length_s there would be ignored, so it is refused, naming the key that sets the climb's time."""
    if cfg.scenario == "stairs_up" and cfg.stairs_time_limit_s is None and cfg.episode_length_s != default_s:
        raise ConfigError(
            "episode_length_s",
            f"stairs_up climbs for stairs_time_limit_s (null: {STAIRS_UP_TIME_LIMIT_S:g} s), not episode_length_s: "
            f"give stairs_time_limit_s={cfg.episode_length_s:g} instead",
        )
