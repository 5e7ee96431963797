"""Action terms: a policy output (N, A) becomes joint targets (`task.actions.kind`).

  joint_position  residual joint targets around the homing pose, MuJoCo's position actuators track them
  joint_range     joint targets spanning each joint's range: a in [-1, 1] maps onto [lower, upper] (the
                  joint-space analogue of task_space's foot box: no stance bias)
  torque          joint torques, effort_limit * clip(a, -1, 1) (seed 001's first joint-space baseline)
  task_space      foot positions in per-leg boxes of the leg frame, tracked by Cartesian PD
                  tau = J^T (Kp (p_d - p) - Kd v) at the physics rate (seed 001 section 3.1)
  task_space_ik   the same foot targets, turned into joint targets by inverse kinematics at the policy rate
  cpg             a periodic foot-trajectory generator per leg whose frequency the policy modulates, plus
                  foot-position residuals, through inverse kinematics (seed 004 Table 4.1)
  cpg_joint       the same generator with joint-angle residuals: 4 frequency offsets + 12 joint residuals
                  (seed 004's 16-dim action)
  my_pkg.my_mod.MyAction (or my_pkg.my_mod:MyAction)  a user's ActionTerm subclass (base.py says what it implements)

Each kind has its own config dataclass (`Cls.Cfg`): `task.actions` is a tagged union selected by `kind`, and
a field of another kind is a one-line error naming the kind's fields. The schema's node takes any kind's
fields (no `+` needed on the command line); `validate` turns it into the kind's typed node, and a config
saved before the union (every kind's fields side by side, FLAT_FIELDS) loads as its kind's fields.

A term only maps the action to targets; the actuator (locomotion/actuator.py) steps the physics.
"""

from __future__ import annotations

import importlib
from dataclasses import fields, is_dataclass
from typing import Any

from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from locomotion.errors import ConfigError, check_bounds
from locomotion.terms.actions.base import ActionCfg, ActionTerm
from locomotion.terms.actions.cpg import CPGAction, CPGCfg, CPGJointAction, CPGJointCfg
from locomotion.terms.actions.joint import JointPositionAction, JointPositionCfg, JointRangeAction, JointRangeCfg
from locomotion.terms.actions.joint import TorqueAction, TorqueCfg
from locomotion.terms.actions.task_space import TaskSpaceAction, TaskSpaceCfg, TaskSpaceIKAction, TaskSpaceIKCfg
from locomotion.terms.actions.task_space import foot_boxes

__all__ = [
    "ACTIONS",
    "ActionCfg",
    "ActionTerm",
    "CPGAction",
    "CPGCfg",
    "CPGJointAction",
    "CPGJointCfg",
    "FLAT_FIELDS",
    "JointPositionAction",
    "JointPositionCfg",
    "JointRangeAction",
    "JointRangeCfg",
    "TaskSpaceAction",
    "TaskSpaceCfg",
    "TaskSpaceIKAction",
    "TaskSpaceIKCfg",
    "TorqueAction",
    "TorqueCfg",
    "action_cfg",
    "action_class",
    "default_node",
    "foot_boxes",
    "validate",
]

ACTIONS: dict[str, type[ActionTerm]] = {
    "joint_position": JointPositionAction,
    "joint_range": JointRangeAction,
    "torque": TorqueAction,
    "task_space": TaskSpaceAction,
    "task_space_ik": TaskSpaceIKAction,
    "cpg": CPGAction,
    "cpg_joint": CPGJointAction,
}

# The one ActionCfg every kind shared before each had its own: configs saved with it (pretrained/*/config.yaml,
# the config inside their checkpoints) carry all of these keys, whatever their kind used.
FLAT_FIELDS = (
    "kind scale clip cartesian_kp cartesian_kd cartesian_gravity_compensation ik_iterations "
    "base_frequency_hz max_frequency_offset_hz swing_height_m residual_scale_m"
).split()


def default_node() -> DictConfig:
    """The schema's `task.actions`: joint_position, open to any kind's fields (struct off, so that
    `task.actions.kind=cpg task.actions.swing_height_m=0.03` needs no `+`); `validate` checks them."""
    return OmegaConf.create({"kind": "joint_position"}, flags={"struct": False})


def action_class(kind: str, key: str = "task.actions.kind") -> type[ActionTerm]:
    """The term class `kind` names: a key of ACTIONS, or `module.path.Class` / `module.path:Class`."""
    if kind in ACTIONS:
        return ACTIONS[kind]
    module_name, _, attr = kind.partition(":") if ":" in kind else kind.rpartition(".")
    if not module_name or not attr:
        known = ", ".join(ACTIONS)
        raise ConfigError(key, f"unknown action {kind!r}; known: {known} (or a dotted path my_pkg.my_mod.MyAction)")
    try:
        module = importlib.import_module(module_name)
    except ImportError as e:
        raise ConfigError(key, f"cannot import {module_name!r} for action {kind!r}: {e}") from None
    cls = getattr(module, attr, None)
    if cls is None:
        raise ConfigError(key, f"{module_name} has no {attr!r}")
    if not (isinstance(cls, type) and issubclass(cls, ActionTerm)):
        raise ConfigError(key, f"{kind!r} is not an ActionTerm subclass (locomotion.terms.actions.ActionTerm)")
    if not (is_dataclass(cls.Cfg) and issubclass(cls.Cfg, ActionCfg)):
        raise ConfigError(key, f"{kind}.Cfg must be a dataclass subclassing locomotion.terms.actions.ActionCfg")
    if cls.physics_rate and not cls.torque_mode:
        raise ConfigError(key, f"{kind} has physics_rate without torque_mode: per-substep targets are torques")
    return cls


def _plain(node: Any, key: str) -> dict[str, Any]:
    if isinstance(node, DictConfig):
        d = OmegaConf.to_container(node, resolve=True)
    elif is_dataclass(node) and not isinstance(node, type):
        d = {f.name: getattr(node, f.name) for f in fields(node)}
    else:
        d = node
    if not isinstance(d, dict):
        raise ConfigError(key, f"expected a mapping with a kind, got {node!r}")
    return {str(k): v for k, v in d.items()}


def validate(node: Any, key: str = "task.actions") -> DictConfig:
    """The kind's typed config node (its Cfg's schema, every field checked) from any mapping with a `kind`:
    a field the kind does not take is an error naming the fields it does, unless the mapping is the flat
    form of before (all of FLAT_FIELDS), whose other kinds' fields are dropped (that code ignored them)."""
    d = _plain(node, key)
    kind = d.get("kind", ActionCfg.kind)
    if not isinstance(kind, str):
        raise ConfigError(f"{key}.kind", f"expected an action name or a dotted path, got {kind!r}")
    cls = action_class(kind, f"{key}.kind")
    allowed = [f.name for f in fields(cls.Cfg)]
    if kind in ACTIONS and set(FLAT_FIELDS) <= set(d):
        d = {k: v for k, v in d.items() if k in allowed}
    for k in d:
        if k not in allowed:
            takes = ", ".join(a for a in allowed if a != "kind") or "no fields"
            raise ConfigError(f"{key}.{k}", f"not a field of action kind {kind}; it takes: {takes}")
    try:
        typed = OmegaConf.merge(OmegaConf.structured(cls.Cfg), {**d, "kind": kind})
    except OmegaConfBaseException as e:
        where = f"{key}.{e.key}" if getattr(e, "key", None) else key
        raise ConfigError(where, str(e).splitlines()[0]) from None
    assert isinstance(typed, DictConfig)  # a merge onto a structured mapping is one
    check_bounds(typed, key)
    return typed


def action_cfg(node: Any, key: str = "task.actions") -> ActionCfg:
    """The kind's config dataclass (an ActionCfg subclass) from any mapping `validate` takes."""
    if isinstance(node, ActionCfg):
        return node
    cfg = OmegaConf.to_object(validate(node, key))
    assert isinstance(cfg, ActionCfg)  # validate's node is typed by an ActionCfg subclass
    return cfg
