"""The env's schema: EnvCfg composes the schemas that live beside their code, and `validate_env` adds
only the rules that span two of them. `load_env_cfg` validates once and returns the typed dataclass the
env and its terms read; `make_env_cfg` composes one from conf/ groups with Hydra's compose API (no CLI)."""

from __future__ import annotations

import dataclasses
import logging
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, cast

from omegaconf import Container, DictConfig, OmegaConf

from locomotion import robot as robot_mod
from locomotion import sim as sim_mod
from locomotion.errors import check_bounds, ConfigError, check_positive, check_range
from locomotion.robot import RobotCfg
from locomotion.sim import SimCfg
from locomotion.terms import actions, commands, curriculum, events, observations, randomization, rewards
from locomotion.terms import goals, terminations
from locomotion.terms.actions import default_node as default_action_node
from locomotion.terms.commands import CommandCfg
from locomotion.terms.curriculum import CurriculumCfg
from locomotion.terms.events import EventTermCfg, ResetCfg
from locomotion.terms.goals import GoalCfg
from locomotion.terms.observations import ObsGroupCfg
from locomotion.terms.randomization import RandomizationCfg
from locomotion.terms.rewards import RewardTermCfg
from locomotion.terms.terminations import TerminationTermCfg
from terrains.config import TerrainConfig

log = logging.getLogger(__name__)

CONF_DIR = Path(__file__).resolve().parent.parent / "conf"

# A key into a term table (dict[str, <term dataclass>]): groups (table, term name, field, deeper keys)
TERM_KEY = re.compile(
    r"((?:task\.)?(?:rewards|terminations|events|observations\.\w+\.terms)|curriculum\.terms)\.(\w+)(\.\w+)?(\..+)?"
)


@dataclass
class TaskCfg:
    name: str = "velocity"
    episode_length_s: float = 20.0
    commands: CommandCfg = field(default_factory=CommandCfg)
    goal: GoalCfg | None = None  # goal reaching (seed 002, terms/goals.py): the goal writes the velocity command
    # the kind's own config, a tagged union on `kind` (terms/actions): a node open to any kind's fields in the
    # schema, the kind's ActionCfg subclass once validated or typed
    actions: Any = field(default_factory=default_action_node)
    observations: dict[str, ObsGroupCfg] = field(default_factory=dict)
    rewards: dict[str, RewardTermCfg] = field(default_factory=dict)
    terminations: dict[str, TerminationTermCfg] = field(default_factory=dict)
    events: dict[str, EventTermCfg] = field(default_factory=dict)  # a config's own event terms (terms/events.py)
    reset: ResetCfg = field(default_factory=ResetCfg)
    clip_reward_at_zero: bool = False  # seed 004 / legged_gym's only_positive_rewards
    max_joint_vel_rad_s: float = 100.0  # faster than this is a simulation fault, not motion

    def __post_init__(self):
        if isinstance(self.actions, dict):  # typed from a config not validated here (a checkpoint's)
            self.actions = actions.action_cfg(self.actions)


@dataclass
class TerrainSchema(TerrainConfig):
    """The terrain package's TerrainConfig as the Hydra schema, every key checked, but with empty mappings:
    Hydra merges dicts key by key, so the package's default type mixture would join every preset's types."""

    proportions: dict[str, float] = field(default_factory=dict)
    params: dict[str, dict[str, Any]] = field(default_factory=dict)


def _plane() -> TerrainSchema:
    return TerrainSchema(kind="plane")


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


def terrain_config(terrain) -> TerrainConfig:
    """The terrain package's config from our schema (a dataclass or a DictConfig)."""
    if OmegaConf.is_config(terrain):
        return TerrainConfig.from_dict(to_plain_dict(terrain))
    return TerrainConfig.from_dict(dataclasses.asdict(terrain))


def validate_terrain(terrain) -> None:
    """The terrain package's own checks, re-raised as a ConfigError keyed under `terrain.`."""
    if terrain.kind not in ("plane", "grid"):
        raise ConfigError("terrain.kind", f"unknown kind {terrain.kind!r}; known: plane, grid")
    try:
        terrain_config(terrain).validate()
    except ValueError as e:  # "terrain config: <key>: <what>"
        key, _, what = str(e).removeprefix("terrain config: ").partition(": ")
        raise ConfigError(f"terrain.{key}", what or key) from None


def validate_env(cfg) -> None:
    """Checks a composed EnvCfg-shaped config (robot=custom's mapping merged in first); raises ConfigError
    on the first bad key. Each part checks itself; the rules here span two parts."""
    check_bounds(cfg)
    check_positive("num_envs", cfg.num_envs)
    robot_mod.resolve_robot(cfg)
    sim_mod.validate(cfg.sim)
    t = cfg.task
    check_positive("task.episode_length_s", t.episode_length_s)
    commands.validate(t.commands)
    goals.validate(t.goal)
    events.validate(t.reset)
    events.validate_terms(t.events)
    t.actions = actions.validate(t.actions)  # the kind's typed node
    observations.validate(t.observations)
    rewards.validate(t.rewards)
    terminations.validate(t.terminations)
    goals.check_observed(t.goal, t.observations)
    robot_mod.validate(cfg.robot)
    validate_terrain(cfg.terrain)
    randomization.validate(cfg.randomization)
    curriculum.validate(cfg.curriculum)
    # across parts: what the action term drives decides what can be randomized
    term, rz = actions.action_class(t.actions.kind), cfg.randomization
    if rz.only_where_applicable:
        off = [k for k in ("kp_scale", "kd_scale") if term.torque_mode and getattr(rz, k) is not None]
        off += ["action_latency_steps"] if term.physics_rate and rz.action_latency_steps is not None else []
        for k in off:
            setattr(rz, k, None)
        if off:
            log.info(f"randomization: {', '.join(off)} off: task.actions.kind={t.actions.kind} computes torques itself")
    check_range("randomization.action_latency_steps", rz.action_latency_steps, lo_bound=0, hi_bound=cfg.sim.decimation)
    if term.physics_rate and rz.action_latency_steps is not None:
        raise ConfigError(
            "randomization.action_latency_steps",
            f"not supported with task.actions.kind={t.actions.kind} (it computes torques every substep)",
        )
    if term.torque_mode and (rz.kp_scale is not None or rz.kd_scale is not None):
        raise ConfigError(
            "randomization.kp_scale",
            f"task.actions.kind={t.actions.kind} drives the motors directly; there are no joint PD gains to randomize",
        )


def to_typed(cfg: Container) -> Any:
    """The structured config as its dataclass (EnvCfg, TrainCfg, ...), with plain dicts and lists inside.
    Which dataclass depends on the schema the config was built on: the caller's annotation says it."""
    return OmegaConf.to_object(cfg)


def to_plain_dict(cfg: DictConfig) -> dict[str, Any]:
    """A DictConfig as plain nested dicts and lists, interpolations resolved."""
    d = OmegaConf.to_container(cfg, resolve=True)
    assert isinstance(d, dict), type(d)
    return cast("dict[str, Any]", d)  # a schema's keys are field names: str


def load_env_cfg(cfg) -> EnvCfg:
    """Validate an EnvCfg-shaped DictConfig once and return it typed (an EnvCfg passes through)."""
    if isinstance(cfg, EnvCfg):
        return cfg
    if not OmegaConf.is_config(cfg):
        raise TypeError(f"expected an EnvCfg or a DictConfig, got {type(cfg).__name__}")
    if OmegaConf.get_type(cfg) is dict:  # an untyped config (a loaded YAML): check it against the schema
        cfg = OmegaConf.merge(OmegaConf.structured(EnvCfg), cfg)
    validate_env(cfg)
    return to_typed(cfg)


ENV_SCHEMA = "env_schema"  # EnvCfg in Hydra's ConfigStore: what make_env_cfg composes the conf/ groups onto


def _compose_env(groups: dict[str, str]) -> DictConfig:
    """EnvCfg with conf/<group>/<name>.yaml merged in, in that order, by Hydra's compose API (a group file's own
    `defaults: [base, _self_]` applied as every app applies it)."""
    from hydra import compose, initialize_config_dir
    from hydra.core.config_store import ConfigStore

    cs = ConfigStore.instance()
    cs.store(name=ENV_SCHEMA, node=EnvCfg)
    cs.store(name="make_env_cfg", node={"defaults": [ENV_SCHEMA, "_self_"]})
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3", job_name="make_env_cfg"):
        cfg = compose(config_name="make_env_cfg", overrides=[f"+{group}={name}" for group, name in groups.items()])
    # unset, as OmegaConf.structured leaves it (Hydra sets it): the schema refuses unknown fields, free-form dicts grow
    OmegaConf.set_struct(cfg, None)
    return cfg


def _update(cfg: DictConfig, key: str, value) -> None:
    """OmegaConf.update(cfg, key, value, merge=True), where an entry of a mapping that the key passes through and
    the preset lacks (a new reward term, say) is merged in bare first: OmegaConf cannot create an entry of a mapping
    of dataclasses (dict[str, RewardTermCfg]) from a plain dict, but it merges one, with the dataclass's defaults."""
    parts = key.split(".")
    node: Any = cfg
    for i, part in enumerate(parts):
        if not isinstance(node, DictConfig):
            break
        last = i == len(parts) - 1
        if part not in node and OmegaConf.get_type(node) is dict and (not last or isinstance(value, dict)):
            OmegaConf.update(cfg, ".".join(parts[:i]), {part: {}}, merge=True)
        if last or part not in node:
            break
        node = node[part]
    OmegaConf.update(cfg, key, value, merge=True)


def make_env_cfg(
    robot: str = "go1",
    task: str = "velocity",
    terrain: str | None = None,
    *,
    randomization: str | None = None,
    **overrides,
):
    """EnvCfg from conf/ groups plus dotted overrides, e.g. make_env_cfg(num_envs=16, **{"sim.decimation": 2})."""
    groups = {"robot": robot, "task": task, "terrain": terrain, "randomization": randomization}
    cfg = _compose_env({group: name for group, name in groups.items() if name is not None})
    for key, value in overrides.items():
        _update(cfg, key, value)
    return cfg
