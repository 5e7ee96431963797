"""The per-step state view every term reads: computed once after physics, float32 torch."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from locomotion import math as lm
from locomotion.robot import RobotInfo
from locomotion.sim import PhysicsSim

GRAVITY_W = torch.tensor([0.0, 0.0, -1.0])


def _f32(t: torch.Tensor) -> torch.Tensor:
    """A float32 copy: the state never aliases the sim's live arrays (warp's are float32 already)."""
    return t.to(torch.float32, copy=True)


@dataclass
class EnvState:
    base_pos_w: torch.Tensor  # (N, 3) m
    base_quat_w: torch.Tensor  # (N, 4) wxyz
    base_lin_vel_w: torch.Tensor  # (N, 3) m/s
    base_lin_vel_b: torch.Tensor  # (N, 3) m/s
    base_ang_vel_b: torch.Tensor  # (N, 3) rad/s
    projected_gravity_b: torch.Tensor  # (N, 3) unit gravity direction in the base frame
    joint_pos: torch.Tensor  # (N, J) rad
    joint_vel: torch.Tensor  # (N, J) rad/s
    joint_acc: torch.Tensor  # (N, J) rad/s^2, finite difference over one policy step
    joint_torque: torch.Tensor  # (N, J) N m
    foot_pos_w: torch.Tensor  # (N, L, 3) m
    foot_force_w: torch.Tensor  # (N, L, 3) N, ground reaction on each foot
    foot_contact: torch.Tensor  # (N, L) bool
    termination_contact: torch.Tensor  # (N, K) bool
    penalized_contact: torch.Tensor  # (N, P) bool

    @staticmethod
    def read(sim: PhysicsSim, info: RobotInfo, *, prev_joint_vel: torch.Tensor | None, dt_policy: float) -> "EnvState":
        idx = _indices(info)
        qpos, qvel, sd = _f32(sim.qpos), _f32(sim.qvel), _f32(sim.sensordata)
        b, v = info.base_qpos_adr, info.base_qvel_adr
        quat = qpos[:, b + 3 : b + 7]
        lin_w = qvel[:, v : v + 3]
        joint_vel = qvel[:, idx["qvel"]]
        acc = torch.zeros_like(joint_vel) if prev_joint_vel is None else (joint_vel - prev_joint_vel) / dt_policy
        # contact sensor [found, netforce xyz]; MuJoCo reports the force on the other body
        foot = sd[:, idx["foot"]]
        both = lm.quat_rotate_inverse(quat.repeat(2, 1), torch.cat([lin_w, GRAVITY_W.expand(len(quat), 3)]))
        return EnvState(
            base_pos_w=qpos[:, b : b + 3],
            base_quat_w=quat,
            base_lin_vel_w=lin_w,
            base_lin_vel_b=both[: len(quat)],
            base_ang_vel_b=qvel[:, v + 3 : v + 6],
            projected_gravity_b=both[len(quat) :],
            joint_pos=qpos[:, idx["qpos"]],
            joint_vel=joint_vel,
            joint_acc=acc,
            joint_torque=_f32(sim.actuator_force[:, idx["act"]]),
            foot_pos_w=_f32(sim.xpos[:, idx["feet"]]),
            foot_force_w=-foot[..., 1:4],
            foot_contact=foot[..., 0] > 0,
            termination_contact=sd[:, idx["term"]] > 0,
            penalized_contact=sd[:, idx["pen"]] > 0,
        )


def _as_index(a):
    """A slice where the indices are contiguous (a view, no gather), else an index tensor."""
    a = np.asarray(a).astype(np.int64)
    if a.ndim == 1 and len(a) > 0 and np.all(np.diff(a) == 1):
        return slice(int(a[0]), int(a[-1]) + 1)
    return torch.from_numpy(a)


def _indices(info: RobotInfo) -> dict:
    """Built once per RobotInfo and kept on it: a cache keyed by id(info) handed a RobotInfo allocated at a freed
    one's address (several robots are built in one process) the old robot's indices."""
    cached = vars(info)
    if "_state_indices" not in cached:
        cached["_state_indices"] = {
            "qpos": _as_index(info.qpos_adr),
            "qvel": _as_index(info.qvel_adr),
            "act": _as_index(info.actuator_ids),
            "feet": _as_index(info.foot_body_ids),
            "foot": torch.from_numpy(info.foot_sensor_adr[:, None] + np.arange(4)),
            "term": _as_index(info.termination_sensor_adr),
            "pen": _as_index(info.penalized_sensor_adr),
        }
    return cached["_state_indices"]
