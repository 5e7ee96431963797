"""Observation terms of the robot's own state and its command (f(env, **params) -> (N, k) float32, a class
where a term keeps state), their config, and the one TERMS table a YAML file names them from (with the
height scans and privileged terms of exteroception.py). Any term's config may ask for its history:
`history_length: 3` is its last 3 values, newest first (observation_manager.py keeps the ring buffer).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import torch

from locomotion import math as lm
from locomotion.errors import Bound, ConfigError, check_positive
from locomotion.terms import registry
from locomotion.terms import exteroception

HISTORY = Bound(0, 50, integer=True)  # RMA's adaptation module reads 0.5-1 s of history (learn/rma.py)


@dataclass
class ObsTermCfg:
    func: str = ""  # empty: the term's name; a TERMS name or a dotted path (terms/registry.py)
    scale: float = 1.0
    noise: float = 0.0  # uniform noise amplitude, in the term's unit, applied before scaling
    clip: float | None = None
    params: dict[str, Any] = field(default_factory=dict)
    history_length: int = 0  # > 0: the term's last history_length values, newest first (seed 004: 3 x 12)


@dataclass
class ObsGroupCfg:
    enable_noise: bool = True
    terms: dict[str, ObsTermCfg] = field(default_factory=dict)

    def __post_init__(self):  # a typed config built from a stored one (a checkpoint's) names the new form
        upgrade_history_terms(self.terms)


# The history classes that preceded `history_length` (configs and checkpoints before #68): their term and
# their default length. Loading a config translates them (deploy/observations.py reads them in old exports).
LEGACY_HISTORY = {
    "joint_pos_rel_history": ("joint_pos_rel", 3),
    "joint_vel_history": ("joint_vel", 2),
    "action_history": ("last_action", 2),
    "base_ang_vel_history": ("base_ang_vel", 3),
    "projected_gravity_history": ("projected_gravity", 3),
}


def upgrade_history_terms(terms: Mapping[str, Any]) -> None:
    """In place: each term naming an old history class becomes its term with history_length (its `length`
    param, else the class's default). terms: name -> a dict, a DictConfig or an ObsTermCfg."""
    for name, t in terms.items():
        get = t.get if isinstance(t, Mapping) else lambda k, d=None, t=t: getattr(t, k, d)
        func = get("func") or name
        if func not in LEGACY_HISTORY:
            continue
        new, default = LEGACY_HISTORY[func]
        params = dict(get("params") or {})
        length = params.pop("length", default)
        for k, v in (("func", new), ("params", params), ("history_length", length)):
            if isinstance(t, Mapping):
                t[k] = v  # type: ignore[index]  # a dict or DictConfig entry
            else:
                setattr(t, k, v)


def group_layout(group) -> list:
    """What fixes a group's columns: term names, functions, params, scales, clips and histories (not noise)."""
    from omegaconf import OmegaConf

    g = OmegaConf.to_container(group, resolve=True) if OmegaConf.is_config(group) else group
    g = vars(g) if not isinstance(g, dict) else g
    terms = {n: dict(t) if isinstance(t, dict) else dict(vars(t)) for n, t in g["terms"].items()}
    upgrade_history_terms(terms)
    return [
        (
            name,
            t.get("func") or name,
            t.get("params") or {},
            float(t.get("scale", 1.0)),
            t.get("clip"),
            int(t.get("history_length") or 0),
        )
        for name, t in terms.items()
    ]


def check_same_layout(key: str, mine, theirs, *, whose: str, allow_added: bool = False) -> None:
    """Group `mine` (at key) must give a network exactly the columns of group `theirs` (a checkpoint's);
    allow_added: or those and terms of its own (init_from: they start at zero weight, learn/widen.py)."""
    a_all, b_all = group_layout(mine), group_layout(theirs)
    if allow_added:
        a_all = [a for a in a_all if a[0] in {b[0] for b in b_all}]
    if a_all == b_all:
        return
    for i, (a, b) in enumerate(zip(a_all, b_all, strict=False)):  # a length mismatch is reported below
        if a != b:
            raise ConfigError(
                f"{key}.terms.{a[0]}",
                f"term {i} differs from {whose} observation {b[0]!r} (func, params, scale, clip, history {b[1:]} vs {a[1:]})",
            )
    longer, n = ("config", len(a_all)) if len(a_all) > len(b_all) else (whose.removeprefix("the "), len(b_all))
    raise ConfigError(
        f"{key}.terms",
        f"{len(a_all)} terms, {whose} group has {len(b_all)} "
        f"(first unmatched in the {longer}: term {min(len(a_all), len(b_all))} of {n})",
    )


def validate(groups: dict[str, ObsGroupCfg], key: str = "task.observations", required=("policy",)) -> None:
    for g in required:
        if g not in groups:
            raise ConfigError(key, f"needs a {g!r} group; has {', '.join(groups) or 'none'}")
    for group, g in groups.items():
        if not g.terms:
            raise ConfigError(f"{key}.{group}.terms", "is empty")
        upgrade_history_terms(g.terms)
        registry.check_terms(f"{key}.{group}.terms", g.terms, TERMS)
        for name, term in g.terms.items():
            check_positive(f"{key}.{group}.terms.{name}.noise", term.noise, allow_zero=True)
            HISTORY.check(f"{key}.{group}.terms.{name}.history_length", term.history_length)


def base_lin_vel(env) -> torch.Tensor:
    return env.state.base_lin_vel_b


def base_ang_vel(env) -> torch.Tensor:
    return env.state.base_ang_vel_b


def projected_gravity(env) -> torch.Tensor:
    return env.state.projected_gravity_b


def roll_pitch(env) -> torch.Tensor:
    return lm.roll_pitch_from_quat(env.state.base_quat_w)


def base_height(env) -> torch.Tensor:
    return env.base_height_m().unsqueeze(-1)


def base_quat(env) -> torch.Tensor:
    """The base's orientation quaternion (w, x, y, z), world frame, w >= 0 (seed 001's observation)."""
    q = env.state.base_quat_w
    return torch.where(q[:, :1] < 0, -q, q)


class foot_pos_leg:  # noqa: N801  (a term's name is its config key)
    """Each foot's position in its leg frame (m): base axes, origin at the leg's thigh joint, the frame of
    task-space actions (seed 001's observed foot positions), legs in the robot's order."""

    def __init__(self, env):
        from locomotion.kinematics import LegKinematics

        self.hip_pos_b = LegKinematics(env.model, env.info).hip_pos_b  # (L, 3)

    def __call__(self, env) -> torch.Tensor:
        s = env.state
        n, legs = s.foot_pos_w.shape[:2]
        rel_w = (s.foot_pos_w - s.base_pos_w[:, None]).reshape(-1, 3)
        q = s.base_quat_w.repeat_interleave(legs, 0)
        return (lm.quat_rotate_inverse(q, rel_w).view(n, legs, 3) - self.hip_pos_b).flatten(1)


def velocity_command(env) -> torch.Tensor:
    return env.command.vel


def direction_bits(env) -> torch.Tensor:
    """Seed 003's control bits c0-c3 (forward, backward, left, right), one hot (task.commands.directions)."""
    if not env.command.has_directions:
        raise ValueError("observation direction_bits needs task.commands.directions")
    return torch.nn.functional.one_hot(env.command.direction_index.clamp(min=0), 4).float()


def yaw_in_episode_frame(env, steer_rad: float = 0.0) -> torch.Tensor:
    """The base's yaw against the direction commands' episode frame (rad): seed 003's yaw (its world x axis).
    steer_rad: seed 003's steering (section 5.2), the yaw the walker observes biased by -steer_rad, so that a
    walker that holds its observed yaw at 0 turns to steer_rad (benchmarks/hexapod_forward.py)."""
    yaw = lm.yaw_in_frame(env.state.base_quat_w, env.command.frame_yaw_rad)
    if steer_rad:
        yaw = lm.wrap_to_pi(yaw - steer_rad)
    return yaw.unsqueeze(-1)


def _goal(env):
    if env.goal is None:
        raise ValueError("goal observations need task.goal")
    return env.goal


def goal_position_b(env) -> torch.Tensor:
    """The goal in the base's yaw frame (m): x ahead, y to the left (seed 002's distance to the goal, as a vector)."""
    return _goal(env).to_goal_b(env.state.base_pos_w, env.state.base_quat_w)


def goal_distance(env) -> torch.Tensor:
    return torch.linalg.norm(goal_position_b(env), dim=1, keepdim=True)


def episode_time_left(env) -> torch.Tensor:
    """Seconds until the episode's time-out (a timed goal task)."""
    return ((env.max_episode_length - env.episode_length_buf) * env.step_dt).float().unsqueeze(-1)


def base_height_command(env) -> torch.Tensor:
    return env.command.base_height_m.unsqueeze(-1)


def joint_pos(env) -> torch.Tensor:
    """Absolute joint positions (rad), as seed 000 observes them."""
    return env.state.joint_pos


def joint_pos_rel(env) -> torch.Tensor:
    """Joint positions minus the homing pose (rad)."""
    return env.state.joint_pos - env.action_term.default


def joint_vel(env) -> torch.Tensor:
    return env.state.joint_vel


def last_action(env) -> torch.Tensor:
    return env.action_term.action


def cpg_phase(env) -> torch.Tensor:
    """sin and cos of each leg's pattern-generator phase (task.actions.kind=cpg or cpg_joint), (N, 2 L)."""
    phase = getattr(env.action_term, "phase", None)
    if phase is None:
        raise ValueError("observation cpg_phase needs task.actions.kind=cpg or cpg_joint")
    return torch.cat([torch.sin(phase), torch.cos(phase)], dim=1)


def foot_contact(env) -> torch.Tensor:
    return env.state.foot_contact.float()


def foot_contact_forces(env) -> torch.Tensor:
    return env.state.foot_force_w.flatten(1)


def foot_air_time(env) -> torch.Tensor:
    return env.air_time.air_time_s


TERMS = {
    f.__name__: f
    for f in (
        *exteroception.TERMS,
        foot_pos_leg,
        base_lin_vel,
        base_ang_vel,
        projected_gravity,
        roll_pitch,
        base_height,
        base_quat,
        velocity_command,
        direction_bits,
        yaw_in_episode_frame,
        goal_position_b,
        goal_distance,
        episode_time_left,
        base_height_command,
        joint_pos,
        joint_pos_rel,
        joint_vel,
        last_action,
        cpg_phase,
        foot_contact,
        foot_contact_forces,
        foot_air_time,
    )
}
