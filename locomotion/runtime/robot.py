"""The one interface the control loop drives (Robot: info, read_state(), write_command(), close()), a robot
in plain MuJoCo built from an export's metadata (MujocoBody, shared with the UDP robot process), and the
in-process implementation (MujocoRobot: physics steps one control period per command, as sim2sim does).

A real robot is one more Robot subclass around its SDK (docs/runtime.md says what each method gets/gives).
"""

from __future__ import annotations

import abc
import time
from collections import deque

import mujoco
import numpy as np

from locomotion.deploy.runner import quat_from_yaw
from locomotion.deploy.scene import PhysicsOptions, build_world, resolve_physics
from locomotion.runtime.messages import ROBOT_DAMPING, LowCommand, LowState, MessageError, RobotInfo
from locomotion.runtime.messages import pack_command, unpack_command


class Robot(abc.ABC):
    """A robot's low-level interface. info names its joints and feet in the order its messages use."""

    info: RobotInfo

    @abc.abstractmethod
    def read_state(self) -> LowState:
        """The newest state (the same one again if none came since: its stamp_s says how old it is);
        raises messages.MessageError on a packet that is not a state of this robot."""

    @abc.abstractmethod
    def write_command(self, command: LowCommand) -> None:
        """Send one command; the robot applies it until the next."""

    @abc.abstractmethod
    def close(self) -> None:
        """Release the connection (the loop has sent its last, damping, command before)."""


class MujocoBody:
    """One robot in deploy/scene.py's world: a LowCommand's PD through the scene's position actuators (their
    gains set to the command's, so the force is kp (target - q) - kd qdot, clamped at the effort limit, at
    every physics step), the feed-forward torque as an applied joint force, and its LowState."""

    def __init__(self, meta: dict, *, timestep_s: float | None = None, mjcf: str | None = None,
                 joint_map: dict | None = None):  # fmt: skip
        self.meta = meta
        self.physics = resolve_physics(meta, PhysicsOptions(timestep_s=timestep_s))
        self.model, self.index = build_world(meta, self.physics, mjcf=mjcf, joint_map=joint_map)
        self.data = mujoco.MjData(self.model)
        self.decimation = int(self.physics["decimation"])
        r, jmap = meta["robot"], dict(joint_map or {})
        names = tuple(jmap.get(j, j) for j in r["joint_names"])
        self.info = RobotInfo(str(r["name"]), names, tuple(r["foot_bodies"]), 1.0 / self.model.opt.timestep)
        self.flags = 0
        self._accel = np.zeros(6)
        self.place()

    def place(self) -> None:
        """Standing in the homing pose at the origin, still."""
        m, d, ix = self.model, self.data, self.index
        mujoco.mj_resetData(m, d)
        b = ix.base_qpos_adr
        d.qpos[b + 2] = float(self.meta["robot"]["init_base_height_m"])
        d.qpos[b + 3 : b + 7] = quat_from_yaw(0.0)
        d.qpos[ix.qpos_adr] = ix.homing_rad
        d.ctrl[ix.actuator_ids] = ix.homing_rad
        mujoco.mj_forward(m, d)

    def apply(self, c: LowCommand) -> None:
        a, m = self.index.actuator_ids, self.model
        m.actuator_gainprm[a, 0] = c.kp_nm_rad
        m.actuator_biasprm[a, 1] = -c.kp_nm_rad
        m.actuator_biasprm[a, 2] = -c.kd_nm_s_rad
        self.data.ctrl[a] = c.q_target_rad
        self.data.qfrc_applied[self.index.qvel_adr] = c.tau_ff_nm
        self.flags = ROBOT_DAMPING if c.is_damping() else 0

    def step(self, nstep: int = 1) -> None:
        mujoco.mj_step(self.model, self.data, nstep=nstep)

    def foot_contact(self) -> np.ndarray:
        d, feet = self.data, self.index.foot_bodies
        bodies = self.model.geom_bodyid[d.contact.geom[: d.ncon]] if d.ncon else np.zeros((0, 2), int)
        touching = set(bodies[bodies[:, 1] == 0, 0]) | set(bodies[bodies[:, 0] == 0, 1])
        return np.array([float(f in touching) for f in feet])

    def state(self, seq: int, stamp_s: float) -> LowState:
        m, d, ix = self.model, self.data, self.index
        b, v = ix.base_qpos_adr, ix.base_qvel_adr
        mujoco.mj_rnePostConstraint(m, d)  # cacc, what an accelerometer reads (gravity included)
        mujoco.mj_objectAcceleration(m, d, mujoco.mjtObj.mjOBJ_BODY, ix.base_body, self._accel, 1)
        quat = d.qpos[b + 3 : b + 7].copy()
        lin_w = d.qvel[v : v + 3]
        lin_b = np.zeros(3)
        mujoco.mju_rotVecQuat(lin_b, lin_w, np.array([quat[0], -quat[1], -quat[2], -quat[3]]))
        return LowState(
            joint_pos_rad=d.qpos[ix.qpos_adr].copy(),
            joint_vel_rad_s=d.qvel[ix.qvel_adr].copy(),
            joint_torque_nm=d.actuator_force[ix.actuator_ids] + d.qfrc_applied[ix.qvel_adr],
            imu_quat_wxyz=quat,
            gyro_rad_s=d.qvel[v + 3 : v + 6].copy(),
            accel_m_s2=self._accel[3:].copy(),
            lin_vel_b_m_s=lin_b,
            foot_contact=self.foot_contact(),
            stamp_s=stamp_s,
            seq=seq,
            flags=self.flags,
        )


class MujocoRobot(Robot):
    """In this process, in lockstep: each command is applied for one control period of physics (the export's
    timestep x decimation), then the next read_state sees its result, stamped when read."""

    def __init__(self, meta: dict, *, damping_kd_nm_s_rad: float = 2.0, **body_options):
        self.body = MujocoBody(meta, **body_options)
        self.damping_kd_nm_s_rad = damping_kd_nm_s_rad  # what a bad command gets instead
        self.info = self.body.info
        self.seq = 0
        self.commands: deque[LowCommand] = deque(maxlen=5000)  # the newest commands received, for tests

    def read_state(self) -> LowState:
        self.seq += 1
        return self.body.state(self.seq, time.monotonic())

    def write_command(self, command: LowCommand) -> None:
        """command checked as the wire format checks it: a bad one damps the joints, then raises MessageError."""
        n = len(self.info.joint_names)
        try:
            command = unpack_command(pack_command(command), n)
        except MessageError:
            self.body.apply(LowCommand.damping(n, self.damping_kd_nm_s_rad))
            raise
        self.commands.append(command)
        self.body.apply(command)
        self.body.step(self.body.decimation)

    def close(self) -> None:
        pass
