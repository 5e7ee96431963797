"""Batched leg kinematics read from the compiled MuJoCo model: foot positions and Jacobians in the base
frame for (N, J) joint angles, for any robot whose legs are serial chains of hinge joints from the base.

Each leg is the chain of bodies from the base to a foot body; every body contributes its fixed offset
(body_pos, body_quat) and, if it has one, the rotation of its hinge (jnt_pos, jnt_axis). Nothing here
steps or queries MuJoCo at run time: the action terms that need per-substep Jacobians (task-space PD)
call `foot_pos_and_jacobian` between `Batch.step(nstep=1)` calls.
"""

from __future__ import annotations

import mujoco
import numpy as np
import torch


def _quat_to_mat(q: np.ndarray) -> np.ndarray:
    m = np.zeros(9)
    mujoco.mju_quat2Mat(m, np.asarray(q, dtype=np.float64))
    return m.reshape(3, 3)


def _axis_angle_mat(axis: torch.Tensor, angle: torch.Tensor) -> torch.Tensor:
    """(N, 3, 3) rotations by angle (N,) about a fixed unit axis (3,)."""
    x, y, z = axis.tolist()
    k = torch.tensor([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]], dtype=angle.dtype)
    s, c = torch.sin(angle)[:, None, None], torch.cos(angle)[:, None, None]
    eye = torch.eye(3, dtype=angle.dtype)
    return eye + s * k + (1 - c) * (k @ k)


class LegKinematics:
    """Per leg l: the links from the base to foot l, and which of the robot's joints (columns of the
    action/observation joint order) drive them."""

    def __init__(self, model: mujoco.MjModel, info, dtype=torch.float32):
        self.dtype = dtype
        col_of_qpos = {int(a): i for i, a in enumerate(info.qpos_adr)}
        self.legs = []
        for foot in info.foot_body_ids:
            chain, b = [], int(foot)
            while b != info.base_body_id:
                if b == 0:
                    raise ValueError(f"foot body {model.body(int(foot)).name!r} is not below the base body")
                chain.append(b)
                b = int(model.body_parentid[b])
            links = []
            for b in reversed(chain):
                joint = None
                for j in range(model.body_jntadr[b], model.body_jntadr[b] + model.body_jntnum[b]):
                    if model.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE:
                        raise ValueError(f"joint {model.joint(j).name!r}: leg kinematics needs hinge joints")
                    joint = (
                        col_of_qpos[int(model.jnt_qposadr[j])],
                        torch.as_tensor(model.jnt_pos[j], dtype=dtype),
                        torch.as_tensor(model.jnt_axis[j] / np.linalg.norm(model.jnt_axis[j]), dtype=dtype),
                    )
                links.append(
                    (
                        torch.as_tensor(model.body_pos[b], dtype=dtype),
                        torch.as_tensor(_quat_to_mat(model.body_quat[b]), dtype=dtype),
                        joint,
                    )
                )
            self.legs.append(links)
        self.cols = [[lk[2][0] for lk in leg if lk[2] is not None] for leg in self.legs]  # joint columns per leg
        q0 = torch.as_tensor(info.default_joint_pos, dtype=dtype)[None]
        self.hip_pos_b = self.joint_anchor(torch.zeros_like(q0), index=1)[0]  # (L, 3) leg-frame origins

    @property
    def num_legs(self) -> int:
        return len(self.legs)

    def _walk(self, q: torch.Tensor, leg: int):
        """Yields (R, p) after each link, plus the joint anchors/axes in the base frame."""
        n = q.shape[0]
        R = torch.eye(3, dtype=self.dtype).expand(n, 3, 3)
        p = torch.zeros(n, 3, dtype=self.dtype)
        anchors, axes = [], []
        for pos, rot, joint in self.legs[leg]:
            p = p + R @ pos
            R = R @ rot
            if joint is not None:
                col, jpos, axis = joint
                a = p + R @ jpos
                anchors.append(a)
                axes.append(R @ axis)
                R = R @ _axis_angle_mat(axis, q[:, col].to(self.dtype))
                p = a - R @ jpos  # the hinge turns the link about its anchor, which stays put
        return R, p, anchors, axes

    def joint_anchor(self, q: torch.Tensor, index: int) -> torch.Tensor:
        """(N, L, 3) base-frame position of each leg's joint `index` (0: hip) at angles q."""
        return torch.stack([self._walk(q, leg)[2][index] for leg in range(self.num_legs)], 1)

    def foot_pos_and_jacobian(self, q: torch.Tensor):
        """q (N, J) -> foot positions (N, L, 3) and Jacobians (N, L, 3, k) w.r.t. each leg's k joints, base frame."""
        pos, jac = [], []
        for leg in range(self.num_legs):
            _, p, anchors, axes = self._walk(q, leg)
            pos.append(p)
            jac.append(torch.stack([torch.linalg.cross(ax, p - an) for ax, an in zip(axes, anchors, strict=True)], -1))
        return torch.stack(pos, 1), torch.stack(jac, 1)

    def foot_pos(self, q: torch.Tensor) -> torch.Tensor:
        return self.foot_pos_and_jacobian(q)[0]

    def inverse(
        self,
        target_b: torch.Tensor,
        q_init: torch.Tensor,
        *,
        iterations: int = 6,
        damping: float = 1e-3,
        limits: torch.Tensor | None = None,
    ) -> torch.Tensor:
        """Damped least-squares IK: joint angles (N, J) placing each foot at target_b (N, L, 3), from q_init."""
        q = q_init.clone().to(self.dtype)
        eye = torch.eye(3, dtype=self.dtype)
        for _ in range(iterations):
            p, J = self.foot_pos_and_jacobian(q)
            err = target_b - p  # (N, L, 3)
            for leg, cols in enumerate(self.cols):
                Jl = J[:, leg]  # (N, 3, k)
                step = Jl.transpose(1, 2) @ torch.linalg.solve(
                    Jl @ Jl.transpose(1, 2) + damping * eye, err[:, leg, :, None]
                )
                q[:, cols] += step.squeeze(-1)
            if limits is not None:
                q = torch.minimum(torch.maximum(q, limits[:, 0]), limits[:, 1])
        return q
