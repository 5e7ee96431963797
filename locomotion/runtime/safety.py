"""The safety layer between the policy and the motors: a soft start, joint-limit and torque clamps, an e-stop
on tilt, on a stale state, on a NaN, on the robot damping on its own, and the damping mode (kp = 0, kd > 0)
every e-stop falls back to and stays in. Arrays are in the policy's joint order.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from locomotion.deploy.scene import PhysicsOptions, build_world, resolve_physics
from locomotion.errors import ConfigError, check_positive
from locomotion.runtime.messages import ROBOT_DAMPING, LowState

SOFT_START, POLICY, DAMPING = "soft_start", "policy", "damping"


@dataclass
class SafetyCfg:
    soft_start_s: float = 2.0  # ramp from the measured pose to the homing pose for this long before the policy acts
    max_tilt_rad: float = 0.8  # e-stop: the base's z axis this far from the vertical
    max_state_age_s: float = 0.1  # e-stop: the newest state this old (the robot stopped sending, or stale stamps)
    joint_limit_margin_rad: float = 0.02  # joint targets kept this far inside the MJCF's joint ranges
    torque_limit_scale: float = 1.0  # kp (target - q) - kd qdot + tau_ff kept within this x the effort limits
    damping_kd_nm_s_rad: float = 2.0  # the damping mode's kd (kp = 0): the joints resist motion, hold nothing


def validate_safety(cfg: SafetyCfg) -> None:
    check_positive("soft_start_s", cfg.soft_start_s, allow_zero=True)
    check_positive("max_state_age_s", cfg.max_state_age_s)
    check_positive("joint_limit_margin_rad", cfg.joint_limit_margin_rad, allow_zero=True)
    check_positive("torque_limit_scale", cfg.torque_limit_scale)
    check_positive("damping_kd_nm_s_rad", cfg.damping_kd_nm_s_rad)
    if not 0 < cfg.max_tilt_rad < np.pi:
        raise ConfigError("max_tilt_rad", f"must be in (0, pi), got {cfg.max_tilt_rad}")


@dataclass
class JointLimits:
    lo_rad: np.ndarray
    hi_rad: np.ndarray
    effort_nm: np.ndarray


def export_limits(meta: dict) -> JointLimits:
    """The joint ranges of the MJCF the policy was trained with, narrowed by its target ranges, and its
    effort limits (inf where the export gives none)."""
    model, ix = build_world(meta, resolve_physics(meta, PhysicsOptions()))
    names = meta["robot"]["joint_names"]
    jids = [model.joint(j).id for j in names]
    limited = model.jnt_limited[jids].astype(bool)
    lo = np.where(limited, model.jnt_range[jids, 0], -np.inf)
    hi = np.where(limited, model.jnt_range[jids, 1], np.inf)
    effort = np.array([np.inf if e is None else float(e) for e in meta["robot"]["effort_limit_nm"]])
    return JointLimits(np.maximum(lo, ix.target_lo), np.minimum(hi, ix.target_hi), effort)


def tilt_rad(quat_wxyz: np.ndarray) -> float:
    """The angle between the base's z axis and the world's."""
    w, x, y, _ = quat_wxyz / max(np.linalg.norm(quat_wxyz), 1e-12)
    return float(np.arccos(np.clip(1 - 2 * (x * x + y * y), -1.0, 1.0)))


class Safety:
    """mode: soft_start -> policy, or damping (latched, with its one-line reason) from either."""

    def __init__(self, cfg: SafetyCfg, limits: JointLimits, *, homing_rad: np.ndarray, kp: np.ndarray,
                 kd: np.ndarray):  # fmt: skip
        self.cfg, self.limits = cfg, limits
        self.homing, self.kp, self.kd = (np.asarray(x, float) for x in (homing_rad, kp, kd))
        self.lo = limits.lo_rad + cfg.joint_limit_margin_rad
        self.hi = limits.hi_rad - cfg.joint_limit_margin_rad
        self.tau_max = limits.effort_nm * cfg.torque_limit_scale
        self.mode, self.reason = SOFT_START, ""
        self.clamped = {"joint_limit": 0, "torque": 0}  # policy ticks a clamp changed a target
        self._ramp_from: np.ndarray | None = None
        self._ramp_t0: float | None = None
        self._robot_followed = False  # the robot has applied a command of ours (its damping flag cleared)

    def estop(self, reason: str) -> None:
        if self.mode != DAMPING:
            self.mode, self.reason = DAMPING, reason

    def check(self, s: LowState, q: np.ndarray, now_s: float) -> None:
        """The e-stop rules on a state (q: its joint positions in policy order); now_s on the stamps' clock."""
        bad = s.non_finite()
        if bad:
            return self.estop(f"state: {', '.join(bad)} not finite (NaN or inf)")
        age = now_s - s.stamp_s
        if age > self.cfg.max_state_age_s:
            return self.estop(
                f"state {age:.3f} s old > max_state_age_s={self.cfg.max_state_age_s:g} "
                "(the robot stopped sending, or sends stale stamps)"
            )
        tilt = tilt_rad(s.imu_quat_wxyz)
        if tilt > self.cfg.max_tilt_rad:
            return self.estop(f"tilt {tilt:.2f} rad > max_tilt_rad={self.cfg.max_tilt_rad:g}")
        if s.flags & ROBOT_DAMPING and self._robot_followed:
            return self.estop("the robot went to damping on its own (it had no valid command in its timeout)")
        self._robot_followed |= not s.flags & ROBOT_DAMPING and self.mode != DAMPING
        if self.mode == SOFT_START and self._ramp_from is None:
            self._ramp_from = q.copy()

    def soft_start_target(self, t_s: float) -> np.ndarray:
        """The ramp's target at the loop's time t_s (smoothstep from the pose first measured to homing, from the
        first call on); mode -> policy at its end."""
        assert self._ramp_from is not None
        if self._ramp_t0 is None:
            self._ramp_t0 = t_s
        t = (t_s - self._ramp_t0) / self.cfg.soft_start_s if self.cfg.soft_start_s > 0 else 1.0
        if t >= 1.0:
            self.mode = POLICY
        u = float(np.clip(t, 0.0, 1.0))
        u = u * u * (3 - 2 * u)
        return self._ramp_from + u * (self.homing - self._ramp_from)

    def clamp(self, target: np.ndarray, q: np.ndarray, qd: np.ndarray, *, tau_ff: np.ndarray) -> np.ndarray:
        """target inside the joint ranges, and where kp (target - q) - kd qd + tau_ff would pass the torque
        limit, moved to where it meets it."""
        out = np.clip(target, self.lo, self.hi)
        lim = out != target
        ok = self.kp > 0
        slack = self.kd * qd - tau_ff
        t_lo = np.where(ok, q + (-self.tau_max + slack) / np.where(ok, self.kp, 1.0), -np.inf)
        t_hi = np.where(ok, q + (self.tau_max + slack) / np.where(ok, self.kp, 1.0), np.inf)
        clamped = np.clip(out, t_lo, t_hi)
        if self.mode == POLICY:
            self.clamped["joint_limit"] += int(lim.any())
            self.clamped["torque"] += int((clamped != out).any())
        return clamped

    def feed_forward(self, tau_ff: np.ndarray) -> np.ndarray:
        return np.clip(tau_ff, -self.tau_max, self.tau_max)
