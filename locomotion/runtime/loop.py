"""The fixed-rate control loop: every control period (the export's), read the robot's state, run the safety
checks, build the policy's observation (deploy/observations.py) and run it (deploy/policy.py), and write
one command. Ticks are placed on deadlines t0 + k * period (time.perf_counter), a late tick is counted and
the missed ones skipped; whatever ends the loop (its duration, an e-stop, an exception, Ctrl-C), its last
command is damping.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from locomotion.deploy.observations import ObservationBuilder, RayHeights, quat_rotate_inverse
from locomotion.deploy.policy import OnnxPolicy
from locomotion.errors import ConfigError
from locomotion.runtime.messages import LowCommand, LowState, MessageError
from locomotion.runtime.robot import Robot
from locomotion.runtime.safety import DAMPING, POLICY, SOFT_START, Safety, SafetyCfg, export_limits

# what a robot's own sensors give (no world model: no height map, no goal in the world)
RUNTIME_TERMS = (
    "base_lin_vel base_ang_vel projected_gravity roll_pitch velocity_command joint_pos joint_pos_rel joint_vel "
    "last_action joint_pos_rel_history joint_vel_history action_history base_ang_vel_history projected_gravity_history"
).split()
GRAVITY_W = np.array([[0.0, 0.0, -1.0]])
END = "the run's end"  # the reason of a run that ended by its duration, not an e-stop


def control_period_s(meta: dict) -> float:
    p = meta["physics"]
    return float(p.get("control_period_s") or float(p["timestep_s"]) * int(p["decimation"]))


def joint_order(meta: dict, robot_joints) -> np.ndarray:
    """Index into the robot's joints of each policy joint; a joint the robot lacks is a ConfigError."""
    have = {j: i for i, j in enumerate(robot_joints)}
    missing = [j for j in meta["robot"]["joint_names"] if j not in have]
    if missing:
        raise ConfigError(
            "robot",
            f"the robot has no joint {', '.join(missing)} that the policy drives (its joints: {', '.join(robot_joints)})",
        )
    return np.array([have[j] for j in meta["robot"]["joint_names"]], int)


def check_policy(meta: dict, builder: ObservationBuilder) -> None:
    if meta["action"]["kind"] != "joint_position":
        raise ConfigError("policy", f"action kind {meta['action']['kind']!r}: the runtime drives joint_position")
    bad = [t["func"] for t in builder.terms if t["func"] not in RUNTIME_TERMS]
    if bad:
        raise ConfigError(
            "policy",
            f"observation term(s) {', '.join(bad)} need more than the robot's own sensors; "
            f"the runtime builds: {', '.join(RUNTIME_TERMS)}",
        )


@dataclass
class LoopReport:
    mode: str = SOFT_START  # the mode it ended in: damping, always (the reason says why)
    reason: str = ""
    ticks: int = 0
    policy_ticks: int = 0
    late_ticks: int = 0  # ticks that started a period or more after their deadline (the missed ones skipped)
    reused_states: int = 0  # ticks that found no new state since the last (a dropped or late packet)
    max_state_age_s: float = 0.0
    damping_at_s: float | None = None  # since the loop's start, when it went to damping (None: at its end)
    clamped: dict = field(default_factory=dict)
    period_error_s: list = field(default_factory=list)  # each tick's start minus its deadline
    compute_s: list = field(default_factory=list)  # read to write, per tick


class ControlLoop:
    """policy on robot, behind a Safety; command: (vx m/s, vy m/s, yaw rate rad/s), the base frame."""

    def __init__(self, policy: OnnxPolicy, robot: Robot, safety: SafetyCfg, *, command=(0.0, 0.0, 0.0)):
        meta = policy.meta
        r = meta["robot"]
        if robot.info.name != r["name"]:
            raise ConfigError("policy", f"an export for the robot {r['name']!r}; this robot is {robot.info.name!r}")
        self.order = joint_order(meta, robot.info.joint_names)
        self.obs = ObservationBuilder(meta, 1, RayHeights(None))
        check_policy(meta, self.obs)
        self.policy, self.robot, self.meta = policy, robot, meta
        self.period_s = control_period_s(meta)
        self.command = np.asarray(command, float)[None]
        self.homing = np.asarray(r["homing_pose_rad"], float)
        self.kp, self.kd = np.asarray(r["kp_nm_per_rad"], float), np.asarray(r["kd_nm_s_per_rad"], float)
        self.scale, self.clip = float(meta["action"]["scale"]), float(meta["action"]["clip"])
        self.safety = Safety(safety, export_limits(meta), homing_rad=self.homing, kp=self.kp, kd=self.kd)
        self.action = np.zeros((1, policy.action_dim))
        self.report = LoopReport()
        self._seq, self._last_state_seq = 0, -1
        self._started = True  # the policy's episode begins at its first tick

    def _policy_state(self, s: LowState, q: np.ndarray, qd: np.ndarray) -> dict:
        quat = s.imu_quat_wxyz[None]
        return {
            "base_pos_w": np.zeros((1, 3)),
            "base_quat_w": quat,
            "base_lin_vel_b": s.lin_vel_b_m_s[None],
            "base_ang_vel_b": s.gyro_rad_s[None],
            "projected_gravity_b": quat_rotate_inverse(quat, GRAVITY_W),
            "joint_pos": q[None],
            "joint_vel": qd[None],
        }

    def _policy_target(self, s: LowState, q: np.ndarray, qd: np.ndarray) -> np.ndarray | None:
        ps = self._policy_state(s, q, qd)
        if self._started:
            self.policy.start(1)
            self.action[:] = 0.0
        self.obs.update_histories(ps, self.action, np.array([self._started]))
        self._started = False
        a = np.asarray(self.policy(self.obs.compute(ps, self.command, self.action)), float)
        if not np.all(np.isfinite(a)):
            self.safety.estop("the policy gave a NaN action")
            return None
        self.action = np.clip(a, -self.clip, self.clip)
        return self.homing + self.scale * self.action[0]

    def _command(self, target: np.ndarray | None, s: LowState | None) -> LowCommand:
        """The robot-order command: the policy's joints from target (None: damping), any other joint damped."""
        n = len(self.robot.info.joint_names)
        c = LowCommand.damping(n, self.safety.cfg.damping_kd_nm_s_rad)
        if target is not None and s is not None and self.safety.mode != DAMPING:
            c.q_target_rad[self.order], c.kp_nm_rad[self.order], c.kd_nm_s_rad[self.order] = target, self.kp, self.kd
            c.state_seq, c.state_stamp_s = s.seq, s.stamp_s  # a damping command answers no state: no latency
        self._seq += 1
        c.seq = self._seq
        return c

    def tick(self, loop_t_s: float) -> None:
        """One control period; loop_t_s: its deadline since the loop's start (what the soft start ramps on)."""
        t0 = time.perf_counter()
        s = None
        try:
            s = self.robot.read_state()
        except MessageError as e:
            self.safety.estop(str(e))
        target = None
        if s is not None and self.safety.mode != DAMPING:
            q, qd = s.joint_pos_rad[self.order], s.joint_vel_rad_s[self.order]
            now = time.monotonic()
            self._account(s, now)
            self.safety.check(s, q, now)
            if self.safety.mode == SOFT_START:
                target = self.safety.soft_start_target(loop_t_s)
            if self.safety.mode == POLICY:
                target = self._policy_target(s, q, qd)
                self.report.policy_ticks += 1
            if target is not None and self.safety.mode != DAMPING:
                target = self.safety.clamp(target, q, qd, tau_ff=np.zeros_like(q))
        self.robot.write_command(self._command(target, s))
        self.report.compute_s.append(time.perf_counter() - t0)
        self.report.ticks += 1

    def _account(self, s: LowState, now: float) -> None:
        r = self.report
        r.reused_states += int(s.seq == self._last_state_seq)
        self._last_state_seq = s.seq
        age = now - s.stamp_s
        if np.isfinite(age):
            r.max_state_age_s = max(r.max_state_age_s, age)

    def run(self, duration_s: float, *, paced: bool = True) -> LoopReport:
        """Ticks for duration_s (damping from an e-stop on), then one last damping command; the robot closed.
        paced=False: duration_s / period ticks back to back (a lockstep simulated robot: simulated time)."""
        r, period = self.report, self.period_s
        try:
            t0, k = time.perf_counter(), 0
            while True:
                deadline = t0 + k * period
                now = time.perf_counter()
                if paced and now < deadline:
                    time.sleep(deadline - now)
                    now = time.perf_counter()
                if (now - t0 >= duration_s) if paced else k * period >= duration_s - 1e-9:
                    break
                if paced:
                    r.period_error_s.append(now - deadline)
                    behind = int((now - deadline) // period)
                    if behind > 0:
                        r.late_ticks += 1
                        k += behind
                self.tick(k * period)
                if self.safety.mode == DAMPING and r.damping_at_s is None:
                    r.damping_at_s = now - t0 if paced else k * period
                k += 1
            self.safety.estop(f"{END} (duration_s={duration_s:g})")
        finally:
            self.safety.estop("stopped by an error")  # an exception or Ctrl-C: its own traceback follows
            try:
                self.robot.write_command(self._command(None, None))
            finally:
                self.robot.close()
            r.mode, r.reason, r.clamped = self.safety.mode, self.safety.reason, dict(self.safety.clamped)
        return r
