"""Structured-config schemas: every key a YAML file or a CLI override may set.

Hydra merges conf/*.yaml into these dataclasses, so an unknown key or a wrong type
fails at composition. `validate()` adds the checks a type cannot express (ranges,
counts, term names) and raises ConfigError naming the key, before anything is built.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional

from omegaconf import MISSING

from terrains.config import TerrainConfig


class ConfigError(ValueError):
    """A bad configuration value; str() is one line naming the key."""

    def __init__(self, key: str, message: str):
        self.key = key
        super().__init__(f"{key}: {message}")


# --------------------------------------------------------------------------- robot


@dataclass
class RobotCfg:
    name: str = MISSING
    mjcf: str = MISSING  # path, relative to the robots/ package unless absolute
    base_body: str = MISSING
    foot_bodies: List[str] = MISSING  # leg order; the number of legs is len(foot_bodies)
    thigh_bodies: List[str] = field(default_factory=list)
    calf_bodies: List[str] = field(default_factory=list)
    joint_names: List[str] = MISSING  # action and observation order
    default_joint_pos: Dict[str, float] = MISSING  # joint-name regex -> rad ("homing" pose)
    kp: Dict[str, float] = MISSING  # joint-name regex -> N m / rad
    kd: Dict[str, float] = MISSING  # joint-name regex -> N m s / rad
    action_scale: float = 0.25
    nominal_base_height_m: float = MISSING
    init_base_height_m: float = MISSING
    termination_contact_bodies: List[str] = field(default_factory=list)
    penalized_contact_bodies: List[str] = field(default_factory=list)
    foot_radius_m: float = 0.02
    foot_box_m: Optional[Dict[str, List[float]]] = None  # task-space foot box {x, y, z: [min, max]} in the leg frame
    mapping: Optional[str] = None  # robot=custom: a YAML with the keys above for a user MJCF/URDF (docs/robots.md)
    effort_limit_nm: Optional[float] = None  # for joints the model gives no actuator (URDF): their torque limit


# --------------------------------------------------------------------------- task


@dataclass
class CommandCfg:
    lin_vel_x: List[float] = field(default_factory=lambda: [-1.0, 1.0])  # m/s, base frame
    lin_vel_y: List[float] = field(default_factory=lambda: [-1.0, 1.0])  # m/s
    ang_vel_z: List[float] = field(default_factory=lambda: [-1.0, 1.0])  # rad/s
    heading: List[float] = field(default_factory=lambda: [-math.pi, math.pi])  # rad
    heading_command: bool = True  # yaw rate from a heading error instead of sampled directly
    heading_stiffness: float = 0.5
    resampling_time_s: float = 10.0
    standing_fraction: float = 0.02  # envs commanded to stand still
    turn_in_place_fraction: float = 0.0  # envs commanded a yaw rate with zero linear velocity
    turn_in_place_min_rad_s: float = 0.0  # in-place turns get |yaw rate| >= this (capped by ang_vel_z)
    small_command_threshold: float = 0.2  # |v_xy| below this is set to zero (m/s)
    base_height: Optional[List[float]] = None  # z_ref range (m), seed 000; None: no height command


@dataclass
class ActionCfg:
    kind: str = "joint_position"  # joint_position, torque, task_space, task_space_ik, cpg (terms/actions.py)
    scale: Optional[float] = None  # joint_position: rad per unit action; None: the robot's action_scale
    clip: float = 100.0
    cartesian_kp: float = 500.0  # task_space: N/m (seed 001)
    cartesian_kd: float = 10.0  # task_space: N s/m
    cartesian_gravity_compensation: bool = False  # task_space: add MuJoCo's bias torques (seed 001: no)
    ik_iterations: int = 6  # task_space_ik, cpg: damped least-squares steps per policy step
    base_frequency_hz: float = 2.0  # cpg
    max_frequency_offset_hz: float = 1.0  # cpg: |a_f| = 1 shifts a leg's frequency by this much
    swing_height_m: float = 0.06  # cpg: foot lift at mid-swing
    residual_scale_m: float = 0.05  # cpg: foot residual per unit action


@dataclass
class ObsTermCfg:
    func: str = ""  # empty: the term's name
    scale: float = 1.0
    noise: float = 0.0  # uniform noise amplitude, in the term's unit, applied before scaling
    clip: Optional[float] = None
    params: Dict[str, Any] = field(default_factory=dict)


@dataclass
class ObsGroupCfg:
    enable_noise: bool = True
    terms: Dict[str, ObsTermCfg] = field(default_factory=dict)


@dataclass
class RewardTermCfg:
    func: str = ""  # empty: the term's name
    weight: float = 0.0
    params: Dict[str, Any] = field(default_factory=dict)


@dataclass
class TerminationTermCfg:
    func: str = ""  # empty: the term's name
    time_out: bool = False  # a time-out: PPO bootstraps instead of treating it as terminal
    params: Dict[str, Any] = field(default_factory=dict)


@dataclass
class ResetCfg:
    joint_pos_noise_rad: List[float] = field(default_factory=lambda: [-0.1, 0.1])  # added to the homing pose
    joint_vel_noise_rad_s: List[float] = field(default_factory=lambda: [-0.5, 0.5])
    base_lin_vel_noise_m_s: List[float] = field(default_factory=lambda: [-0.5, 0.5])
    base_ang_vel_noise_rad_s: List[float] = field(default_factory=lambda: [-0.5, 0.5])
    yaw_rad: List[float] = field(default_factory=lambda: [-math.pi, math.pi])
    spawn_spacing_m: float = 2.0  # on a plane, envs are laid out on a grid of this pitch


@dataclass
class TaskCfg:
    name: str = "velocity"
    episode_length_s: float = 20.0
    commands: CommandCfg = field(default_factory=CommandCfg)
    actions: ActionCfg = field(default_factory=ActionCfg)
    observations: Dict[str, ObsGroupCfg] = field(default_factory=dict)
    rewards: Dict[str, RewardTermCfg] = field(default_factory=dict)
    terminations: Dict[str, TerminationTermCfg] = field(default_factory=dict)
    reset: ResetCfg = field(default_factory=ResetCfg)
    clip_reward_at_zero: bool = False  # seed 004 / legged_gym's only_positive_rewards
    max_joint_vel_rad_s: float = 100.0  # faster than this is a simulation fault, not motion


# --------------------------------------------------------------------------- sim, terrain


@dataclass
class SimCfg:
    timestep_s: float = 0.005  # physics at 200 Hz
    decimation: int = 4  # policy at 50 Hz
    num_threads: int = 0  # 0: all cores
    solver_iterations: int = 10
    ls_iterations: int = 20
    # skip the terrain's static boxes in kinematics (one MjData per env + MuJoCo sleeping, physics unchanged,
    # 1.26x env-steps/s on the rough grid); null: on when the world has > 100 geoms (locomotion/sim.py)
    skip_static_geoms: Optional[bool] = None


@dataclass
class TerrainSchema(TerrainConfig):
    """The terrain package's TerrainConfig as the Hydra schema, every key checked, but with empty mappings:
    Hydra merges dicts key by key, so the package's default type mixture would join every preset's types."""

    proportions: Dict[str, float] = field(default_factory=dict)
    params: Dict[str, Dict[str, Any]] = field(default_factory=dict)


def _plane() -> TerrainSchema:
    return TerrainSchema(kind="plane")


@dataclass
class CurriculumCfg:
    """Env-side terrain settings (the terrain itself is `terrain`)."""

    max_init_level: int = 4  # envs start on a random level in [0, max_init_level]
    move_up_fraction: float = 0.5  # of a tile walked: up a level
    move_down_fraction: float = 0.5  # of the commanded distance not reached: down a level
    random_tile_at_reset: bool = False  # seed 001: a fresh random tile every episode, no curriculum
    spawn_jitter_m: float = 0.3  # uniform xy offset around the tile origin, inside its flat patch
    out_of_terrain_margin_m: float = 1.0  # the out_of_terrain termination fires this close to the edge


@dataclass
class RandomizationCfg:
    """Ranges [min, max] redrawn per env at reset; null turns an entry off (conf/randomization/)."""

    name: str = "none"
    friction: Optional[List[float]] = None  # contact friction coefficient (seed 001 Table 2: [0.8, 1.0])
    motor_strength: Optional[List[float]] = None  # scale of every actuator's torque limit
    added_base_mass_kg: Optional[List[float]] = None  # seed 001: [-0.94, 0.94]
    com_offset_m: Optional[List[float]] = None  # base centre-of-mass shift, each axis
    kp_scale: Optional[List[float]] = None
    kd_scale: Optional[List[float]] = None
    action_latency_steps: Optional[List[int]] = None  # delay of new targets, in physics substeps
    push_interval_s: Optional[float] = None
    push_velocity_m_s: float = 1.0


@dataclass
class EnvCfg:
    num_envs: int = 1024
    randomization: RandomizationCfg = field(default_factory=RandomizationCfg)
    curriculum: CurriculumCfg = field(default_factory=CurriculumCfg)
    robot: RobotCfg = field(default_factory=RobotCfg)
    task: TaskCfg = field(default_factory=TaskCfg)
    terrain: TerrainSchema = field(default_factory=_plane)
    sim: SimCfg = field(default_factory=SimCfg)
    seed: int = 0


# --------------------------------------------------------------------------- validation


def _check_range(key: str, value, lo_bound: float = -math.inf, hi_bound: float = math.inf):
    if value is None:
        return
    if len(value) != 2:
        raise ConfigError(key, f"expected [min, max], got {list(value)}")
    lo, hi = float(value[0]), float(value[1])
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise ConfigError(key, f"bounds must be finite, got [{lo}, {hi}]")
    if lo > hi:
        raise ConfigError(key, f"min {lo} > max {hi}")
    if lo < lo_bound or hi > hi_bound:
        raise ConfigError(key, f"[{lo}, {hi}] outside the allowed [{lo_bound}, {hi_bound}]")


def _check_positive(key: str, value, allow_zero: bool = False):
    if value is None or (value < 0 if allow_zero else value <= 0):
        raise ConfigError(key, f"must be {'>= 0' if allow_zero else '> 0'}, got {value}")


# A key into a term table (Dict[str, <term dataclass>]): groups (table, term name, field, deeper keys)
TERM_KEY = re.compile(r"((?:task\.)?(?:rewards|terminations|observations\.\w+\.terms))\.(\w+)(\.\w+)?(\..+)?")


def _check_names(key: str, names, known):
    """Each term names a known function, and its params are arguments that function takes."""
    import inspect
    for name, term in names.items():
        func = term.func or name
        if func not in known:
            raise ConfigError(f"{key}.{name}", f"unknown term {func!r}; known: {', '.join(sorted(known))}")
        sig = inspect.signature(known[func])
        if any(p.kind == p.VAR_KEYWORD for p in sig.parameters.values()):
            continue
        allowed = list(sig.parameters)[1:]  # after env
        for k in term.params:
            if k not in allowed:
                raise ConfigError(f"{key}.{name}.params.{k}",
                                  f"{func} takes no such parameter; it takes: {', '.join(allowed) or 'none'}")


ROBOT_REQUIRED = ("mjcf", "base_body", "foot_bodies", "joint_names", "default_joint_pos", "kp", "kd",
                  "nominal_base_height_m", "init_base_height_m")


def resolve_robot(cfg) -> None:
    """robot.mapping (robot=custom): merge the user's YAML into cfg.robot, key by key against RobotCfg, and
    name every required key that is still missing in one error."""
    from pathlib import Path
    from omegaconf import OmegaConf
    from omegaconf import OmegaConf as _oc
    r = cfg.robot
    if _oc.is_config(r) and _oc.is_missing(r, "mapping"):
        raise ConfigError("robot.mapping", f"robot {r.name!r} needs robot.mapping=<yaml> naming its base, feet, "
                                           "joints, homing pose and gains (docs/robots.md)")
    if r.mapping:
        path = Path(r.mapping)
        if not path.is_file():
            raise ConfigError("robot.mapping", f"file not found: {path}")
        try:
            user = OmegaConf.load(path)
            merged = OmegaConf.merge(OmegaConf.structured(RobotCfg), r, user)
        except Exception as e:
            raise ConfigError("robot.mapping", f"{path}: {str(e).splitlines()[0]}") from None
        cfg.robot = merged
        r = cfg.robot
    missing = [k for k in ROBOT_REQUIRED if OmegaConf.is_missing(r, k)] if OmegaConf.is_config(r) else []
    if missing:
        where = f" (add them to {r.mapping})" if r.mapping else " (set them, or robot.mapping=<yaml>)"
        raise ConfigError(f"robot.{missing[0]}", f"robot {r.name!r} is missing {', '.join(missing)}{where}")


def validate_terrain(terrain) -> None:
    """The terrain package's own checks, re-raised as a ConfigError keyed under `terrain.`."""
    from omegaconf import OmegaConf
    tc = OmegaConf.to_container(terrain, resolve=True) if OmegaConf.is_config(terrain) else dict(terrain)
    try:
        TerrainConfig.from_dict(tc).validate()
    except ValueError as e:  # "terrain config: <key>: <what>"
        key, _, what = str(e).removeprefix("terrain config: ").partition(": ")
        raise ConfigError(f"terrain.{key}", what or key) from None


def validate_env(cfg) -> None:
    """Checks a (composed) EnvCfg-shaped config; raises ConfigError on the first bad key."""
    from locomotion.terms import observations, rewards, terminations, actions

    _check_positive("num_envs", cfg.num_envs)
    resolve_robot(cfg)
    s = cfg.sim
    _check_positive("sim.timestep_s", s.timestep_s)
    _check_positive("sim.decimation", s.decimation)
    _check_positive("sim.num_threads", s.num_threads, allow_zero=True)
    _check_positive("sim.solver_iterations", s.solver_iterations)
    _check_positive("sim.ls_iterations", s.ls_iterations)
    t = cfg.task
    _check_positive("task.episode_length_s", t.episode_length_s)
    c = t.commands
    for k in ("lin_vel_x", "lin_vel_y", "ang_vel_z"):
        _check_range(f"task.commands.{k}", c[k])
    _check_range("task.commands.heading", c.heading, -math.pi - 1e-6, math.pi + 1e-6)
    _check_range("task.commands.base_height", c.base_height, 0.0)
    _check_positive("task.commands.resampling_time_s", c.resampling_time_s)
    for k in ("standing_fraction", "turn_in_place_fraction"):
        if not 0.0 <= c[k] <= 1.0:
            raise ConfigError(f"task.commands.{k}", f"must be in [0, 1], got {c[k]}")
    if c.turn_in_place_min_rad_s < 0:
        raise ConfigError("task.commands.turn_in_place_min_rad_s", f"must be >= 0, got {c.turn_in_place_min_rad_s}")
    r = t.reset
    for k in ("joint_pos_noise_rad", "joint_vel_noise_rad_s", "base_lin_vel_noise_m_s",
              "base_ang_vel_noise_rad_s", "yaw_rad"):
        _check_range(f"task.reset.{k}", r[k])
    _check_positive("task.reset.spawn_spacing_m", r.spawn_spacing_m)
    if t.actions.kind not in actions.ACTIONS:
        raise ConfigError("task.actions.kind", f"unknown action {t.actions.kind!r}; known: {', '.join(actions.ACTIONS)}")
    _check_positive("task.actions.clip", t.actions.clip)
    from locomotion.terms.actions import ACTIONS as _A
    term = _A[t.actions.kind]
    rz_ = cfg.randomization
    if term.physics_rate and rz_.action_latency_steps is not None:
        raise ConfigError("randomization.action_latency_steps",
                          f"not supported with task.actions.kind={t.actions.kind} (it computes torques every substep)")
    if term.torque_mode and (rz_.kp_scale is not None or rz_.kd_scale is not None):
        raise ConfigError("randomization.kp_scale", f"task.actions.kind={t.actions.kind} drives the motors "
                                                    "directly; there are no joint PD gains to randomize")
    if cfg.robot.foot_box_m is not None:
        for ax in ("x", "y", "z"):
            if ax not in cfg.robot.foot_box_m:
                raise ConfigError("robot.foot_box_m", f"needs x, y and z ranges; missing {ax!r}")
            _check_range(f"robot.foot_box_m.{ax}", cfg.robot.foot_box_m[ax])
    if "policy" not in t.observations:
        raise ConfigError("task.observations", "needs a 'policy' group")
    for group, g in t.observations.items():
        if not g.terms:
            raise ConfigError(f"task.observations.{group}.terms", "is empty")
        _check_names(f"task.observations.{group}.terms", g.terms, observations.TERMS)
        for name, term in g.terms.items():
            _check_positive(f"task.observations.{group}.terms.{name}.noise", term.noise, allow_zero=True)
    _check_names("task.rewards", t.rewards, rewards.TERMS)
    for name, term in t.rewards.items():
        if not math.isfinite(term.weight):
            raise ConfigError(f"task.rewards.{name}.weight", f"must be finite, got {term.weight}")
    _check_names("task.terminations", t.terminations, terminations.TERMS)
    rb = cfg.robot
    _check_positive("robot.action_scale", rb.action_scale)
    _check_positive("robot.nominal_base_height_m", rb.nominal_base_height_m)
    if len(rb.foot_bodies) == 0:
        raise ConfigError("robot.foot_bodies", "needs at least one foot")
    for k in ("kp", "kd"):
        for pat, v in rb[k].items():
            _check_positive(f"robot.{k}.{pat}", v, allow_zero=(k == "kd"))
    if cfg.terrain.kind not in ("plane", "grid"):
        raise ConfigError("terrain.kind", f"unknown kind {cfg.terrain.kind!r}; known: plane, grid")
    validate_terrain(cfg.terrain)
    rz = cfg.randomization
    for k in ("friction", "motor_strength", "kp_scale", "kd_scale"):
        _check_range(f"randomization.{k}", rz[k], 0.0)
    _check_range("randomization.added_base_mass_kg", rz.added_base_mass_kg)
    _check_range("randomization.com_offset_m", rz.com_offset_m)
    _check_range("randomization.action_latency_steps", rz.action_latency_steps, 0, cfg.sim.decimation)
    if rz.push_interval_s is not None:
        _check_positive("randomization.push_interval_s", rz.push_interval_s)
    cu = cfg.curriculum
    _check_positive("curriculum.max_init_level", cu.max_init_level, allow_zero=True)
    _check_positive("curriculum.move_up_fraction", cu.move_up_fraction)
    _check_positive("curriculum.move_down_fraction", cu.move_down_fraction, allow_zero=True)
    _check_positive("curriculum.spawn_jitter_m", cu.spawn_jitter_m, allow_zero=True)


# --------------------------------------------------------------------------- learning


@dataclass
class AlgoCfg:
    """rsl-rl PPO settings (conf/algo/ppo.yaml). Keys under `ppo` go to rsl_rl.algorithms.PPO verbatim."""

    name: str = "ppo"
    num_steps_per_env: int = 24
    actor_hidden_dims: List[int] = field(default_factory=lambda: [256, 128, 64])
    critic_hidden_dims: List[int] = field(default_factory=lambda: [256, 128, 64])
    activation: str = "elu"
    obs_normalization: bool = True
    init_noise_std: float = 1.0
    ppo: Dict[str, Any] = field(default_factory=dict)


@dataclass
class TrainCfg(EnvCfg):
    algo: AlgoCfg = field(default_factory=AlgoCfg)
    max_iterations: int = 200
    max_time_min: Optional[float] = None  # also stop (and save) after this much wall-clock training
    save_interval: int = 50  # checkpoint every K iterations (and at the end)
    resume: Optional[str] = None  # checkpoint to continue from (iteration, optimizer, normalizer, RNG)
    init_from: Optional[str] = None  # checkpoint whose actor/critic (and normalizers) start a new run
    torch_threads: int = 2
    device: str = "cpu"
    run_name: str = ""
    export: bool = True  # TorchScript + ONNX of the final policy into <run>/exported
    evaluate_at_end: bool = False  # run `evaluate` on the final checkpoint; train returns its metric (sweeps)
    sweep_metric: str = "lin_vel_error_m_s"  # the evaluate summary key a sweep optimizes
    video_every: int = 0  # every K iterations, record env 0 for video_length_s into <run>/videos/ (0: never)
    video_length_s: float = 4.0
    save_rank_weights: bool = False  # torchrun: every process writes rank<r>_actor.pt at the end (to check sync)


_PPO_KEYS = {"num_learning_epochs", "num_mini_batches", "clip_param", "gamma", "lam", "value_loss_coef",
             "entropy_coef", "learning_rate", "max_grad_norm", "optimizer", "use_clipped_value_loss", "schedule",
             "desired_kl", "normalize_advantage_per_mini_batch", "use_mixed_precision"}


def validate_train(cfg) -> None:
    validate_env(cfg)
    a = cfg.algo
    _check_positive("algo.num_steps_per_env", a.num_steps_per_env)
    _check_positive("algo.init_noise_std", a.init_noise_std)
    for k in ("actor_hidden_dims", "critic_hidden_dims"):
        if not a[k] or any(int(h) <= 0 for h in a[k]):
            raise ConfigError(f"algo.{k}", f"must be a non-empty list of positive sizes, got {list(a[k])}")
    for k in a.ppo:
        if k not in _PPO_KEYS:
            raise ConfigError(f"algo.ppo.{k}", f"unknown PPO setting; known: {', '.join(sorted(_PPO_KEYS))}")
    for k in ("num_learning_epochs", "num_mini_batches", "learning_rate"):
        if k in a.ppo:
            _check_positive(f"algo.ppo.{k}", a.ppo[k])
    if "num_mini_batches" in a.ppo and cfg.num_envs * a.num_steps_per_env < a.ppo["num_mini_batches"]:
        raise ConfigError("algo.ppo.num_mini_batches", "more minibatches than samples per iteration")
    _check_positive("max_iterations", cfg.max_iterations)
    if cfg.max_time_min is not None:
        _check_positive("max_time_min", cfg.max_time_min)
    _check_positive("save_interval", cfg.save_interval)
    _check_positive("torch_threads", cfg.torch_threads)
    _check_positive("video_every", cfg.video_every, allow_zero=True)
    _check_positive("video_length_s", cfg.video_length_s)
    if cfg.device != "cpu" and not cfg.device.startswith("cuda"):
        raise ConfigError("device", f"expected 'cpu' or 'cuda[:i]', got {cfg.device!r}")
    from pathlib import Path
    for key in ("resume", "init_from"):
        if cfg[key] is not None and not Path(cfg[key]).is_file():
            raise ConfigError(key, f"checkpoint not found: {cfg[key]}")
    for key in ("resume", "init_from"):
        if cfg[key] is not None:
            other = checkpoint_config(cfg[key])
            if other and other.get("robot", {}).get("name") not in (None, cfg.robot.name):
                raise ConfigError(key, f"checkpoint was trained on robot {other['robot']['name']!r}, "
                                       f"this run is robot {cfg.robot.name!r}")
    if cfg.resume is not None and cfg.init_from is not None:
        raise ConfigError("init_from", "give resume (continue a run) or init_from (start from its weights), not both")


@dataclass
class EvaluateCfg:
    checkpoint: str = MISSING  # model_<it>.pt inside a train run dir (its config.yaml is used)
    scenario: str = "velocity_grid"
    envs_per_command: int = 32
    episode_length_s: float = 20.0
    settle_s: float = 1.0  # transient after reset excluded from tracking errors
    command_scale: Optional[float] = None  # velocity grid speeds x this; None: fit to the trained vx range
    num_threads: int = 0
    torch_threads: int = 2
    output_json: Optional[str] = None  # default: <run dir>/eval_<scenario>.json
    seed: int = 1
    # terrain scenarios (locomotion/apps/scenarios.py); envs_per_command robots per row
    speed_m_s: float = 0.5  # forward command, heading held
    # stairs rollouts; null: 10 s to climb (the teacher issue's limit), episode_length_s (20 s) to descend (the
    # issue sets no time for the descent; within 10 s it is a speed test: descents take 8.4-10 s at 0.5 m/s)
    stairs_time_limit_s: Optional[float] = None
    height_noise_scale: float = 1.0  # a student's height noise: 1 as at the end of its training, 0 clean heights
    step_heights_m: List[float] = field(default_factory=lambda: [0.08, 0.12, 0.16])
    difficulties: List[float] = field(default_factory=lambda: [0.5, 1.0])  # fractal, blocks
    push_velocities_m_s: List[float] = field(default_factory=lambda: [0.5, 1.0, 1.5])
    frictions: List[float] = field(default_factory=lambda: [0.5, 0.75, 1.0, 1.25])


STAIRS_UP_TIME_LIMIT_S = 10.0  # EvaluateCfg.stairs_time_limit_s=null: the climb's limit
SCENARIOS = ("velocity_grid", "stairs_up", "stairs_down", "fractal", "blocks", "push", "friction")


def validate_evaluate(cfg) -> None:
    from pathlib import Path
    if not Path(cfg.checkpoint).is_file():
        raise ConfigError("checkpoint", f"checkpoint not found: {cfg.checkpoint}")
    if cfg.scenario not in SCENARIOS:
        raise ConfigError("scenario", f"unknown scenario {cfg.scenario!r}; known: {', '.join(SCENARIOS)}")
    _check_positive("envs_per_command", cfg.envs_per_command)
    _check_positive("episode_length_s", cfg.episode_length_s)
    _check_positive("settle_s", cfg.settle_s, allow_zero=True)
    if cfg.command_scale is not None and not 0.0 < cfg.command_scale <= 2.0:
        raise ConfigError("command_scale", f"must be in (0, 2], got {cfg.command_scale}")
    if cfg.settle_s >= cfg.episode_length_s:
        raise ConfigError("settle_s", f"must be shorter than episode_length_s ({cfg.episode_length_s})")
    _check_positive("speed_m_s", cfg.speed_m_s, allow_zero=True)
    if cfg.stairs_time_limit_s is not None:
        _check_positive("stairs_time_limit_s", cfg.stairs_time_limit_s)
    if not 0.0 <= cfg.height_noise_scale <= 5.0:
        raise ConfigError("height_noise_scale", f"must be in [0, 5], got {cfg.height_noise_scale}")
    shortest_stairs_s = cfg.stairs_time_limit_s or STAIRS_UP_TIME_LIMIT_S
    if cfg.settle_s >= shortest_stairs_s:
        raise ConfigError("settle_s", f"must be shorter than the stairs time limit ({shortest_stairs_s} s)")
    for key, lo, hi in (("step_heights_m", 0.0, 0.5), ("difficulties", 0.0, 1.0),
                        ("push_velocities_m_s", 0.0, 10.0), ("frictions", 0.0, 5.0)):
        values = list(cfg[key])
        if not values:
            raise ConfigError(key, "needs at least one value")
        bad = [v for v in values if not lo <= v <= hi]
        if bad or (key in ("step_heights_m", "frictions") and min(values) <= 0):
            raise ConfigError(key, f"values must be in {'(' if key in ('step_heights_m', 'frictions') else '['}"
                                   f"{lo}, {hi}], got {values}")


# --------------------------------------------------------------------------- distillation


@dataclass
class StudentCfg:
    """The student network (locomotion/learn/student.py)."""

    recurrent: bool = True  # GRU/LSTM belief encoder; false: the MLP ablation
    rnn_type: str = "gru"
    rnn_hidden_dim: int = 256
    rnn_num_layers: int = 1
    hidden_dims: List[int] = field(default_factory=lambda: [256, 128])  # action head
    decoder_hidden_dims: List[int] = field(default_factory=lambda: [256])  # reconstruction head
    activation: str = "elu"
    obs_normalization: bool = True
    init_noise_std: float = 0.1  # the student's exploration noise while it collects data


@dataclass
class DistillAlgoCfg:
    num_steps_per_env: int = 24
    num_learning_epochs: int = 5
    gradient_length: int = 8  # BPTT window (steps); must divide num_steps_per_env * num_learning_epochs
    learning_rate: float = 1.0e-3
    max_grad_norm: float = 1.0
    loss_type: str = "mse"
    privileged_loss_coef: float = 0.5  # seed 004 eq. 5.1
    heights_loss_coef: float = 0.5
    beta: float = 0.0  # DAgger mixing: probability of executing the teacher's action (0: off)
    beta_decay: float = 0.95  # beta *= beta_decay after every update
    use_mixed_precision: bool = False


@dataclass
class DistillCfg:
    teacher: str = MISSING  # a train run's checkpoint; robot, terrain, task and randomization come from its run
    observations: Dict[str, ObsGroupCfg] = field(default_factory=dict)  # policy (the student), teacher, reconstruction
    heights_term: str = "height_scan_feet"  # the reconstruction group's term that holds the clean heights
    student: StudentCfg = field(default_factory=StudentCfg)
    algo: DistillAlgoCfg = field(default_factory=DistillAlgoCfg)
    noise_scale_start: float = 0.0  # height-noise curriculum: scale from this ...
    noise_curriculum_iterations: int = 100  # ... to 1 over this many iterations (0: full noise at once)
    num_envs: int = 1024
    seed: int = 0
    max_iterations: int = 100000
    max_time_min: Optional[float] = 45.0
    save_interval: int = 50
    resume: Optional[str] = None
    torch_threads: int = 2
    num_threads: int = 0  # physics threads (0: all cores)
    run_name: str = ""
    export: bool = True


STUDENT_GROUPS = ("policy", "teacher", "reconstruction")  # policy: the student's own inputs


def _layout(group) -> list:
    """What fixes a group's columns: term names, functions, params, scales and clips (not noise)."""
    from omegaconf import OmegaConf
    g = OmegaConf.to_container(group, resolve=True) if OmegaConf.is_config(group) else dict(group)
    return [(name, t.get("func") or name, t.get("params") or {}, float(t.get("scale", 1.0)), t.get("clip"))
            for name, t in g["terms"].items()]


def check_teacher_layout(student_teacher_group, teacher_policy_group) -> None:
    """The `teacher` group must feed the teacher exactly the columns it was trained on."""
    mine, theirs = _layout(student_teacher_group), _layout(teacher_policy_group)
    if mine == theirs:
        return
    for i, (a, b) in enumerate(zip(mine, theirs)):
        if a != b:
            raise ConfigError(f"observations.teacher.terms.{a[0]}",
                              f"term {i} differs from the teacher's policy observation {b[0]!r} "
                              f"(func, params, scale, clip {b[1:]} vs {a[1:]})")
    longer, n = ("student config", len(mine)) if len(mine) > len(theirs) else ("teacher", len(theirs))
    raise ConfigError("observations.teacher.terms",
                      f"{len(mine)} terms, the teacher's policy group has {len(theirs)} "
                      f"(first unmatched in the {longer}: term {min(len(mine), len(theirs))} of {n})")


def validate_distill(cfg) -> None:
    from pathlib import Path
    from locomotion.terms import observations
    if not Path(cfg.teacher).is_file():
        raise ConfigError("teacher", f"checkpoint not found: {cfg.teacher}")
    teacher = checkpoint_config(cfg.teacher)
    if not teacher or "task" not in teacher:
        raise ConfigError("teacher", f"{cfg.teacher} carries no training config (not a `train` checkpoint?)")
    for g in STUDENT_GROUPS:
        if g not in cfg.observations:
            raise ConfigError("observations", f"needs a {g!r} group; has {', '.join(cfg.observations) or 'none'}")
    for g, grp in cfg.observations.items():
        _check_names(f"observations.{g}.terms", grp.terms, observations.TERMS)
    if cfg.heights_term not in cfg.observations.reconstruction.terms:
        raise ConfigError("heights_term", f"{cfg.heights_term!r} is not a term of observations.reconstruction")
    check_teacher_layout(cfg.observations.teacher, teacher["task"]["observations"]["policy"])
    _check_positive("num_envs", cfg.num_envs)
    _check_positive("max_iterations", cfg.max_iterations)
    if cfg.max_time_min is not None:
        _check_positive("max_time_min", cfg.max_time_min)
    _check_positive("save_interval", cfg.save_interval)
    _check_positive("noise_curriculum_iterations", cfg.noise_curriculum_iterations, allow_zero=True)
    if not 0.0 <= cfg.noise_scale_start <= 1.0:
        raise ConfigError("noise_scale_start", f"must be in [0, 1], got {cfg.noise_scale_start}")
    a = cfg.algo
    for k in ("num_steps_per_env", "num_learning_epochs", "gradient_length", "learning_rate"):
        _check_positive(f"algo.{k}", a[k])
    if (a.num_steps_per_env * a.num_learning_epochs) % a.gradient_length:
        raise ConfigError("algo.gradient_length", f"{a.gradient_length} must divide num_steps_per_env x "
                                                  f"num_learning_epochs = {a.num_steps_per_env * a.num_learning_epochs}")
    for k in ("privileged_loss_coef", "heights_loss_coef"):
        _check_positive(f"algo.{k}", a[k], allow_zero=True)
    if not 0.0 <= a.beta <= 1.0:
        raise ConfigError("algo.beta", f"must be in [0, 1], got {a.beta}")
    if a.loss_type not in ("mse", "huber"):
        raise ConfigError("algo.loss_type", f"unknown {a.loss_type!r}; known: mse, huber")
    st = cfg.student
    if st.rnn_type not in ("gru", "lstm"):
        raise ConfigError("student.rnn_type", f"unknown {st.rnn_type!r}; known: gru, lstm")
    _check_positive("student.init_noise_std", st.init_noise_std)
    if cfg.resume is not None and not Path(cfg.resume).is_file():
        raise ConfigError("resume", f"checkpoint not found: {cfg.resume}")


def checkpoint_config(path) -> dict:
    """The resolved config stored in one of our checkpoints ({} if it has none)."""
    import torch
    try:
        d = torch.load(str(path), map_location="cpu", weights_only=False)
    except Exception as e:
        raise ConfigError("checkpoint", f"cannot read {path}: {str(e).splitlines()[0]}") from None
    return ((d.get("infos") or {}).get("config") or {}) if isinstance(d, dict) else {}


def check_writable_dir(key: str, path: str) -> None:
    """path (or its nearest existing parent) must be a writable directory."""
    import os
    from pathlib import Path
    p = Path(path).absolute()
    while not p.exists():
        p = p.parent
    if not p.is_dir() or not os.access(p, os.W_OK | os.X_OK):
        raise ConfigError(key, f"cannot write under {p}")


@dataclass
class ReplayCfg:
    checkpoint: str = MISSING
    duration_s: float = 10.0
    num_envs: int = 4
    terrain: Optional[TerrainSchema] = None  # `terrain=<conf/terrain/name>`; None: the checkpoint's own
    command: Optional[List[float]] = None  # fixed [vx, vy, yaw rate]; None: the task's resampled commands
    rrd: bool = True
    video: bool = False
    video_width: int = 480
    video_height: int = 320
    out_dir: Optional[str] = None  # default: the checkpoint's run dir
    num_threads: int = 0
    seed: int = 2


def validate_replay(cfg) -> None:
    from pathlib import Path
    if not Path(cfg.checkpoint).is_file():
        raise ConfigError("checkpoint", f"checkpoint not found: {cfg.checkpoint}")
    _check_positive("duration_s", cfg.duration_s)
    _check_positive("num_envs", cfg.num_envs)
    if cfg.command is not None and len(cfg.command) != 3:
        raise ConfigError("command", f"expected [vx, vy, yaw_rate], got {list(cfg.command)}")
    if cfg.terrain is not None:
        validate_terrain(cfg.terrain)
    if not (cfg.rrd or cfg.video):
        raise ConfigError("rrd", "nothing to write: set rrd=true or video=true")
