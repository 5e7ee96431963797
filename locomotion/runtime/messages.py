"""The robot's low-level messages as fixed-size binary packets: a state (robot -> runtime) and a command
(runtime -> robot), each a header (magic, joint count, sequence number, timestamp) and float64 arrays in
the robot's joint order; a hello / info / bye exchange names the robot once.

Units and frames: joints in rad, rad/s, N m; the IMU's orientation a unit quaternion (w, x, y, z) of the
base in a z-up world; gyro (rad/s) and accelerometer (m/s^2, the specific force: +9.81 up at rest) in the
base frame; lin_vel_b the state estimator's base velocity (m/s, base frame); contacts 0/1 per foot;
stamp_s on the runtime host's time.monotonic() clock (CLOCK_MONOTONIC, shared by every process on it).
"""

from __future__ import annotations

import json
import struct
from dataclasses import dataclass

import numpy as np

STATE_MAGIC, COMMAND_MAGIC = b"LRS1", b"LRC1"
HELLO, BYE, INFO_MAGIC = b"LRH1", b"LRB1", b"LRI1"
# magic, joints, feet, flags (bit 0: the robot is damping on its own), sequence number, timestamp (s)
STATE_HEADER = struct.Struct("<4sHHIQd")
# magic, joints, 0, sequence number, the state's sequence number and stamp (s) it was computed from
COMMAND_HEADER = struct.Struct("<4sHHQQd")
ROBOT_DAMPING = 1


class MessageError(ValueError):
    """A packet that is not the message it should be; str() is one line."""


@dataclass
class LowState:
    joint_pos_rad: np.ndarray  # (J,)
    joint_vel_rad_s: np.ndarray  # (J,)
    joint_torque_nm: np.ndarray  # (J,)
    imu_quat_wxyz: np.ndarray  # (4,) base orientation in the world
    gyro_rad_s: np.ndarray  # (3,) base frame
    accel_m_s2: np.ndarray  # (3,) base frame, specific force
    lin_vel_b_m_s: np.ndarray  # (3,) the state estimator's base velocity, base frame
    foot_contact: np.ndarray  # (F,) 0/1
    stamp_s: float
    seq: int
    flags: int = 0

    ARRAYS = ("joint_pos_rad", "joint_vel_rad_s", "joint_torque_nm", "imu_quat_wxyz", "gyro_rad_s", "accel_m_s2",
              "lin_vel_b_m_s", "foot_contact")  # fmt: skip

    def non_finite(self) -> list[str]:
        """The fields holding a NaN or an infinity."""
        bad = [k for k in self.ARRAYS if not np.all(np.isfinite(getattr(self, k)))]
        return bad + (["stamp_s"] if not np.isfinite(self.stamp_s) else [])


@dataclass
class LowCommand:
    """Per joint: torque = kp (q_target - q) - kd qdot + tau_ff, applied by the robot at its own rate."""

    q_target_rad: np.ndarray  # (J,)
    kp_nm_rad: np.ndarray
    kd_nm_s_rad: np.ndarray
    tau_ff_nm: np.ndarray
    seq: int = 0
    state_seq: int = 0  # the state this command answers (latency is measured from its stamp)
    state_stamp_s: float = 0.0

    ARRAYS = ("q_target_rad", "kp_nm_rad", "kd_nm_s_rad", "tau_ff_nm")

    @staticmethod
    def damping(num_joints: int, kd_nm_s_rad: float) -> LowCommand:
        z = np.zeros(num_joints)
        return LowCommand(z, z.copy(), np.full(num_joints, float(kd_nm_s_rad)), z.copy())

    def is_damping(self) -> bool:
        return bool(np.all(self.kp_nm_rad == 0) and np.all(self.kd_nm_s_rad > 0) and np.all(self.tau_ff_nm == 0))


def state_size(num_joints: int, num_feet: int) -> int:
    return STATE_HEADER.size + 8 * (3 * num_joints + 13 + num_feet)


def command_size(num_joints: int) -> int:
    return COMMAND_HEADER.size + 8 * 4 * num_joints


def pack_state(s: LowState) -> bytes:
    j, f = len(s.joint_pos_rad), len(s.foot_contact)
    body = np.concatenate([np.asarray(getattr(s, k), np.float64).ravel() for k in LowState.ARRAYS])
    return STATE_HEADER.pack(STATE_MAGIC, j, f, s.flags, s.seq, s.stamp_s) + body.tobytes()


def unpack_state(packet: bytes, num_joints: int, num_feet: int) -> LowState:
    """The state in packet, which must be one for num_joints joints and num_feet feet."""
    if len(packet) < STATE_HEADER.size or packet[:4] != STATE_MAGIC:
        raise MessageError(f"state message: {len(packet)} bytes starting {packet[:4]!r}, not a state ({STATE_MAGIC!r})")
    _, j, f, flags, seq, stamp = STATE_HEADER.unpack_from(packet)
    if (j, f) != (num_joints, num_feet):
        raise MessageError(f"state message for {j} joints and {f} feet, the robot has {num_joints} and {num_feet}")
    want = state_size(j, f)
    if len(packet) != want:
        raise MessageError(f"state message: {len(packet)} bytes, {want} expected for {j} joints and {f} feet")
    x = np.frombuffer(packet, np.float64, offset=STATE_HEADER.size)
    sizes = [j, j, j, 4, 3, 3, 3, f]
    parts = np.split(x, np.cumsum(sizes)[:-1])
    return LowState(*(p.copy() for p in parts), stamp_s=stamp, seq=seq, flags=flags)


def pack_command(c: LowCommand) -> bytes:
    j = len(c.q_target_rad)
    body = np.concatenate([np.asarray(getattr(c, k), np.float64).ravel() for k in LowCommand.ARRAYS])
    if len(body) != 4 * j:
        raise MessageError(f"command: arrays of {[len(getattr(c, k)) for k in LowCommand.ARRAYS]} values, not 4 x {j}")
    return COMMAND_HEADER.pack(COMMAND_MAGIC, j, 0, c.seq, c.state_seq, c.state_stamp_s) + body.tobytes()


def unpack_command(packet: bytes, num_joints: int) -> LowCommand:
    if len(packet) < COMMAND_HEADER.size or packet[:4] != COMMAND_MAGIC:
        raise MessageError(f"command message: {len(packet)} bytes starting {packet[:4]!r}, not a command")
    _, j, _, seq, state_seq, state_stamp = COMMAND_HEADER.unpack_from(packet)
    if j != num_joints:
        raise MessageError(f"command for {j} joints, the robot has {num_joints}")
    if len(packet) != command_size(j):
        raise MessageError(f"command message: {len(packet)} bytes, {command_size(j)} expected for {j} joints")
    parts = np.split(np.frombuffer(packet, np.float64, offset=COMMAND_HEADER.size).copy(), 4)
    c = LowCommand(*parts, seq=seq, state_seq=state_seq, state_stamp_s=state_stamp)
    if not all(np.all(np.isfinite(p)) for p in parts) or np.any(c.kp_nm_rad < 0) or np.any(c.kd_nm_s_rad < 0):
        raise MessageError("command holds a NaN, an infinity or a negative gain")
    return c


@dataclass(frozen=True)
class RobotInfo:
    """What the robot says it is, once: its name (the export's robot.name), joints and feet in its order."""

    name: str
    joint_names: tuple[str, ...]
    foot_names: tuple[str, ...]
    state_rate_hz: float

    def pack(self) -> bytes:
        d = {"name": self.name, "joints": list(self.joint_names), "feet": list(self.foot_names),
             "state_rate_hz": self.state_rate_hz}  # fmt: skip
        return INFO_MAGIC + json.dumps(d).encode()

    @staticmethod
    def unpack(packet: bytes) -> RobotInfo:
        if packet[:4] != INFO_MAGIC:
            raise MessageError(f"robot info: a packet starting {packet[:4]!r}, not {INFO_MAGIC!r}")
        try:
            d = json.loads(packet[4:])
            return RobotInfo(str(d["name"]), tuple(d["joints"]), tuple(d["feet"]), float(d["state_rate_hz"]))
        except (ValueError, KeyError, TypeError) as e:
            raise MessageError(f"robot info: not the expected JSON ({e})") from None
