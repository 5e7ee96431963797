"""Events: where and how an env restarts (randomization and pushes: randomization.py), and the event terms
a config adds (`task.events`): terms that act on the simulation rather than report on it.

An event term follows every term's protocol (registry.py): a function `f(env, **params)` the manager calls
once per step, after the physics; or a class built once with (env, **params) whose `reset(env_ids)` runs when
episodes start (after the robot is placed: a reset-time randomization), whose optional `update(env)` and
`__call__(env)` run once per step (a push). What a term returns, (N,) bool the envs it acted on, is kept
in `EventManager.last_step`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import torch

from locomotion import math as lm
from locomotion.errors import check_positive, check_range
from locomotion.math import uniform as _uniform
from locomotion.terms import registry
from locomotion.terms.manager import TermManager

TERMS: dict = {}  # the package's own events are the reset below and randomization.py; a config names its own


@dataclass
class EventTermCfg:
    func: str = ""  # empty: the term's name; a TERMS name or a dotted path (terms/registry.py)
    params: dict[str, Any] = field(default_factory=dict)


def validate_terms(terms: dict[str, EventTermCfg], key: str = "task.events") -> None:
    registry.check_terms(key, terms, TERMS)


class EventManager(TermManager):
    """Calls every event term once per step (after the physics) and resets the class terms' per-episode state."""

    def __init__(self, terms_cfg: dict[str, EventTermCfg], env):
        super().__init__(TERMS, "task.events")
        self.terms = [(name, *self.build_term(env, name, c)) for name, c in terms_cfg.items()]
        self.last_step: dict[str, Any] = {}  # name -> what the term returned this step

    def step(self, env) -> None:
        self.update(env)
        for name, func, params in self.terms:
            self.last_step[name] = func(env, **params)


@dataclass
class ResetCfg:
    joint_pos_noise_rad: list[float] = field(default_factory=lambda: [-0.1, 0.1])  # added to the homing pose
    joint_vel_noise_rad_s: list[float] = field(default_factory=lambda: [-0.5, 0.5])
    base_lin_vel_noise_m_s: list[float] = field(default_factory=lambda: [-0.5, 0.5])
    base_ang_vel_noise_rad_s: list[float] = field(default_factory=lambda: [-0.5, 0.5])
    yaw_rad: list[float] = field(default_factory=lambda: [-math.pi, math.pi])
    spawn_spacing_m: float = 2.0  # on a plane, envs are laid out on a grid of this pitch


def validate(r: ResetCfg, key: str = "task.reset") -> None:
    for k in (
        "joint_pos_noise_rad",
        "joint_vel_noise_rad_s",
        "base_lin_vel_noise_m_s",
        "base_ang_vel_noise_rad_s",
        "yaw_rad",
    ):
        check_range(f"{key}.{k}", getattr(r, k))
    check_positive(f"{key}.spawn_spacing_m", r.spawn_spacing_m)


def spawn_grid(num_envs: int, spacing_m: float) -> torch.Tensor:
    """(N, 3) origins on a square grid centred at the world origin (flat ground)."""
    side = math.ceil(math.sqrt(num_envs))
    i = torch.arange(num_envs)
    xy = torch.stack([(i // side).float(), (i % side).float()], dim=1) - (side - 1) / 2
    return torch.cat([xy * spacing_m, torch.zeros(num_envs, 1)], dim=1)


def reset_robot(env, ids: torch.Tensor):
    """qpos, qvel (n, nq), (n, nv) for envs ids: homing pose + uniform joint noise (seed 000 section 3.5),
    random yaw, small base velocity noise, standing at the spawn origin."""
    c, info, g, n = env.cfg.task.reset, env.info, env.gen, len(ids)
    qpos = torch.as_tensor(env.model.qpos0, dtype=torch.float64).repeat(n, 1)
    qvel = torch.zeros(n, env.model.nv, dtype=torch.float64)
    b, v = info.base_qpos_adr, info.base_qvel_adr
    origin = env.spawn_origins_w[ids]
    qpos[:, b : b + 3] = (origin + torch.tensor([0.0, 0.0, info.init_base_height_m])).double()
    qpos[:, b + 3 : b + 7] = lm.quat_from_yaw(_uniform(c.yaw_rad, n, g)).double()
    joint_pos = torch.as_tensor(info.default_joint_pos) + _uniform(c.joint_pos_noise_rad, (n, info.num_joints), g)
    lo, hi = torch.as_tensor(info.joint_limits).T
    qpos[:, info.qpos_adr] = torch.clamp(joint_pos.double(), lo, hi)
    qvel[:, info.qvel_adr] = _uniform(c.joint_vel_noise_rad_s, (n, info.num_joints), g).double()
    qvel[:, v : v + 3] = _uniform(c.base_lin_vel_noise_m_s, (n, 3), g).double()
    qvel[:, v + 3 : v + 6] = _uniform(c.base_ang_vel_noise_rad_s, (n, 3), g).double()
    return qpos, qvel
