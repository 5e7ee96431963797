"""Event terms: where and how an env restarts (randomization and pushes: randomization.py)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import torch

from locomotion import math as lm
from locomotion.errors import check_positive, check_range
from locomotion.math import uniform as _uniform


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
