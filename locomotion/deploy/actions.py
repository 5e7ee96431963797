"""A deployed policy's action -> joint position targets, from the export's `action` block: joint_position
(homing + scale * a), task_space_ik (foot targets in each leg's box through IK, terms/actions/task_space.py)
and the pattern generators cpg / cpg_joint as terms/actions/cpg.py computes them (each leg's phase at its
frequency, a swing arc above the homing foot, damped least-squares IK), in numpy on the MuJoCo model's leg
chains, so a robot-side runtime needs neither torch nor the training env. task_space (Cartesian PD torques at
the physics rate) is refused: the runner drives position actuators."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from locomotion.errors import ConfigError

IK_DAMPING = 1e-3  # kinematics.LegKinematics.inverse's
IK_LIMIT_RAD = 10.0  # task_space.TaskSpaceIKAction clamps the joint limits to +-10 rad (unlimited joints)


def _axis_angle(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """(N, 3, 3) rotations by angle (N,) about a fixed unit axis (3,)."""
    x, y, z = axis
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    return np.eye(3) + s * k + (1 - c) * (k @ k)


class LegChains:
    """Each leg's links from the base to its foot body (offsets and hinge axes read from the model), foot
    positions and Jacobians in the base frame: kinematics.LegKinematics in numpy."""

    def __init__(self, model: mujoco.MjModel, index):
        col_of_qpos = {int(a): i for i, a in enumerate(index.qpos_adr)}
        self.legs = []
        for foot in index.foot_bodies:
            chain, b = [], int(foot)
            while b != index.base_body:
                chain.append(b)
                b = int(model.body_parentid[b])
            links = []
            for b in reversed(chain):
                joint = None
                for j in range(model.body_jntadr[b], model.body_jntadr[b] + model.body_jntnum[b]):
                    if model.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE:
                        raise ConfigError("policy", f"joint {model.joint(j).name!r}: a CPG's legs need hinge joints")
                    axis = model.jnt_axis[j] / np.linalg.norm(model.jnt_axis[j])
                    joint = (col_of_qpos[int(model.jnt_qposadr[j])], model.jnt_pos[j].copy(), axis)
                rot = np.zeros(9)
                mujoco.mju_quat2Mat(rot, model.body_quat[b])
                links.append((model.body_pos[b].copy(), rot.reshape(3, 3), joint))
            self.legs.append(links)
        self.cols = [[lk[2][0] for lk in leg if lk[2] is not None] for leg in self.legs]

    def _walk(self, q: np.ndarray, leg: int):
        n = q.shape[0]
        R, p = np.broadcast_to(np.eye(3), (n, 3, 3)), np.zeros((n, 3))
        anchors, axes = [], []
        for pos, rot, joint in self.legs[leg]:
            p = p + R @ pos
            R = R @ rot
            if joint is not None:
                col, jpos, axis = joint
                a = p + R @ jpos
                anchors.append(a)
                axes.append(R @ axis)
                R = R @ _axis_angle(axis, q[:, col])
                p = a - R @ jpos
        return p, anchors, axes

    def hip_pos_b(self) -> np.ndarray:
        """(L, 3) each leg frame's origin: its second joint's anchor at zero angles (task_space.py's)."""
        q0 = np.zeros((1, 1 + max(c for cols in self.cols for c in cols)))
        return np.stack([self._walk(q0, leg)[1][1][0] for leg in range(len(self.legs))])

    def foot_pos_and_jacobian(self, q: np.ndarray) -> tuple[np.ndarray, list[np.ndarray]]:
        """q (N, J) -> feet (N, L, 3), base frame, and per leg its Jacobian (N, 3, k)."""
        pos, jac = [], []
        for leg in range(len(self.legs)):
            p, anchors, axes = self._walk(q, leg)
            pos.append(p)
            jac.append(np.stack([np.cross(ax, p - an) for ax, an in zip(axes, anchors, strict=True)], -1))
        return np.stack(pos, 1), jac

    def inverse(self, target_b: np.ndarray, q_init: np.ndarray, *, iterations: int, limits: np.ndarray):
        """Damped least squares from q_init: joint angles (N, J) placing each foot at target_b (N, L, 3)."""
        q = q_init.copy()
        for _ in range(iterations):
            p, jac = self.foot_pos_and_jacobian(q)
            err = target_b - p
            for leg, cols in enumerate(self.cols):
                J = jac[leg]
                JT = np.swapaxes(J, 1, 2)
                step = JT @ np.linalg.solve(J @ JT + IK_DAMPING * np.eye(3), err[:, leg, :, None])
                q[:, cols] += step[..., 0]
            q = np.minimum(np.maximum(q, limits[:, 0]), limits[:, 1])
        return q


class JointPositionTargets:
    """joint_position: homing + scale * a."""

    phase = None

    def __init__(self, meta: dict, index):
        self.homing, self.scale = index.homing_rad, float(meta["action"]["scale"])

    def targets(self, a: np.ndarray) -> np.ndarray:
        return self.homing + self.scale * a

    def reset(self, i: int) -> None:
        pass


def _ik_limits(meta: dict) -> np.ndarray:
    """(J, 2) the joint ranges IK clamps to (rad; unlimited joints at +-IK_LIMIT_RAD)."""
    ranges = [
        [-math.inf if v is None and k == 0 else math.inf if v is None else v for k, v in enumerate(r)]
        for r in meta["robot"]["joint_range_rad"]
    ]
    return np.clip(np.asarray(ranges, float), -IK_LIMIT_RAD, IK_LIMIT_RAD)


class TaskSpaceIKTargets:
    """task_space_ik: a in [-1, 1]^(3 L) places each foot in its box (leg frame), IK from the last targets."""

    phase = None

    def __init__(self, meta: dict, model: mujoco.MjModel, index, *, num_robots: int):
        p = meta["action"]["params"]
        self.chains = LegChains(model, index)
        self.iterations, self.limits = int(p["ik_iterations"]), _ik_limits(meta)
        self.lo, self.hi = (np.asarray(p["foot_box_m"][k], float) for k in ("lo", "hi"))
        self.hip_b = self.chains.hip_pos_b()
        self.homing = index.homing_rad
        self.q = np.tile(self.homing, (num_robots, 1))
        if int(meta["action"]["dim"]) != 3 * len(self.chains.legs):
            raise ConfigError("policy", f"task_space_ik action of {meta['action']['dim']} columns, 3 per leg expected")

    def targets(self, a: np.ndarray) -> np.ndarray:
        a3 = a.reshape(len(a), -1, 3)
        target = self.hip_b + self.lo + 0.5 * (a3 + 1.0) * (self.hi - self.lo)
        self.q = self.chains.inverse(target, self.q, iterations=self.iterations, limits=self.limits)
        return self.q

    def reset(self, i: int) -> None:
        self.q[i] = self.homing


class CpgTargets:
    """cpg: a = [F leg-frequency offsets, 3 L foot residuals]; cpg_joint: [F offsets, J joint residuals]
    (F = L, or 0 when max_frequency_offset_hz is 0: phases locked). Phases start as a trot (4 legs) or a tripod
    (6), advance one control period per call, and reset with the robot."""

    def __init__(self, meta: dict, model: mujoco.MjModel, index, *, num_robots: int, control_dt: float):
        p = meta["action"]["params"]
        self.kind = meta["action"]["kind"]
        self.chains = LegChains(model, index)
        L = len(self.chains.legs)
        self.f0, self.df = float(p["base_frequency_hz"]), float(p["max_frequency_offset_hz"])
        self.swing_m, self.iterations = float(p["swing_height_m"]), int(p["ik_iterations"])
        self.residual = float(p["residual_scale_m"] if self.kind == "cpg" else p["joint_residual_scale_rad"])
        self.num_freq = L if self.df > 0 else 0
        self.dt = control_dt
        self.homing = index.homing_rad
        self.limits = _ik_limits(meta)
        self.home_b = self.chains.foot_pos_and_jacobian(self.homing[None])[0][0]
        self.phase0 = np.array([math.pi * ((leg + (leg // 2 if L == 4 else 0)) % 2) for leg in range(L)])
        self.phase = np.tile(self.phase0, (num_robots, 1))
        self.q_ik = np.tile(self.homing, (num_robots, 1))  # IK's warm start (rad)
        want = self.num_freq + (3 * L if self.kind == "cpg" else len(self.homing))
        if int(meta["action"]["dim"]) != want:
            raise ConfigError("policy", f"{self.kind} action of {meta['action']['dim']} columns, its legs take {want}")

    def _advance(self, a: np.ndarray) -> np.ndarray:
        F = self.num_freq
        freq = self.f0 + self.df * a[:, :F] if F else self.f0
        self.phase = np.remainder(self.phase + 2 * math.pi * freq * self.dt, 2 * math.pi)
        return self.swing_m * np.clip(np.sin(self.phase), 0.0, None)

    def targets(self, a: np.ndarray) -> np.ndarray:
        lift = self._advance(a)
        n, F = len(a), self.num_freq
        target = np.broadcast_to(self.home_b, (n, *self.home_b.shape)).copy()
        if self.kind == "cpg":
            target += self.residual * a[:, F:].reshape(n, -1, 3)
        target[..., 2] += lift
        self.q_ik = self.chains.inverse(target, self.q_ik, iterations=self.iterations, limits=self.limits)
        return self.q_ik if self.kind == "cpg" else self.q_ik + self.residual * a[:, F:]

    def reset(self, i: int) -> None:
        self.phase[i] = self.phase0
        self.q_ik[i] = self.homing


def action_targets(meta: dict, model: mujoco.MjModel, index, *, num_robots: int, control_dt: float):
    kind = meta["action"]["kind"]
    if kind == "joint_position":
        return JointPositionTargets(meta, index)
    if kind == "task_space_ik":
        return TaskSpaceIKTargets(meta, model, index, num_robots=num_robots)
    if kind in ("cpg", "cpg_joint"):
        return CpgTargets(meta, model, index, num_robots=num_robots, control_dt=control_dt)
    raise ConfigError(
        "policy",
        f"action kind {kind!r}: this runner drives joint_position, task_space_ik, cpg and "
        "cpg_joint (task_space's torques at the physics rate are the training env's alone)",
    )
