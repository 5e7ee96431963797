"""Reward terms: func(env, **params) -> (N,). The env sums weight * term * dt.

legged_gym's velocity set first, then seed 000's set, seed 003's R0-R3 and seed 002's goal terms. Penalties
are written as positive quantities; their weights in conf/task/*.yaml are negative.

Long: every reward term and the manager, as observations.py and terminations.py hold theirs: a term's name in
a YAML file is a name in this one file.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import torch

from locomotion import math as lm
from locomotion.errors import ConfigError
from locomotion.ground import ground_height_m
from locomotion.sensors.odometry import StepDisplacement
from locomotion.terms import registry
from locomotion.terms.manager import TermManager


@dataclass
class RewardTermCfg:
    func: str = ""  # empty: the term's name; a TERMS name or a dotted path (terms/registry.py)
    weight: float = 0.0
    params: dict[str, Any] = field(default_factory=dict)


MAX_WEIGHT = (
    1e5  # past this the summed reward overflows or drowns every other term (seed 003 uses 10833 on metres per step)
)


def validate(rewards: dict[str, RewardTermCfg], key: str = "task.rewards") -> None:
    registry.check_terms(key, rewards, TERMS)
    for name, term in rewards.items():
        if not (math.isfinite(term.weight) and abs(term.weight) <= MAX_WEIGHT):
            raise ConfigError(
                f"{key}.{name}.weight", f"must be in [-{MAX_WEIGHT:g}, {MAX_WEIGHT:g}], got {term.weight}"
            )


# --- tracking ---------------------------------------------------------------------------
def tracking_lin_vel(env, sigma: float = 0.25) -> torch.Tensor:
    """exp(-|v_xy,cmd - v_xy|^2 / sigma), base frame; 1 at zero error."""
    err = torch.sum((env.command.vel[:, :2] - env.state.base_lin_vel_b[:, :2]) ** 2, dim=1)
    return torch.exp(-err / sigma)


def tracking_ang_vel(env, sigma: float = 0.25) -> torch.Tensor:
    """exp(-(w_z,cmd - w_z)^2 / sigma); 1 at zero error."""
    err = (env.command.vel[:, 2] - env.state.base_ang_vel_b[:, 2]) ** 2
    return torch.exp(-err / sigma)


# --- base motion ------------------------------------------------------------------------
def lin_vel_z(env) -> torch.Tensor:
    """v_z^2 of the base (base frame), the vertical-velocity penalty of legged_gym and seed 000."""
    return env.state.base_lin_vel_b[:, 2] ** 2


def ang_vel_xy(env) -> torch.Tensor:
    return torch.sum(env.state.base_ang_vel_b[:, :2] ** 2, dim=1)


def orientation(env) -> torch.Tensor:
    """|g_xy|^2 of the projected gravity: zero when the base is level."""
    return torch.sum(env.state.projected_gravity_b[:, :2] ** 2, dim=1)


def roll_pitch(env) -> torch.Tensor:
    """roll^2 + pitch^2 (seed 000 section 3.3.7)."""
    return torch.sum(lm.roll_pitch_from_quat(env.state.base_quat_w) ** 2, dim=1)


def base_height(env, target_m: float | None = None) -> torch.Tensor:
    """(z - target)^2; target defaults to the robot's nominal height."""
    target = env.info.nominal_base_height_m if target_m is None else target_m
    return (env.base_height_m() - target) ** 2


def base_height_to_ref(env) -> torch.Tensor:
    """(z - z_ref)^2 to the commanded base height (seed 000 section 3.3.3)."""
    return (env.base_height_m() - env.command.base_height_m) ** 2


# --- joints and actuators ---------------------------------------------------------------
def torques(env) -> torch.Tensor:
    return torch.sum(env.state.joint_torque**2, dim=1)


def dof_acc(env) -> torch.Tensor:
    return torch.sum(env.state.joint_acc**2, dim=1)


def dof_vel(env) -> torch.Tensor:
    return torch.sum(env.state.joint_vel**2, dim=1)


def action_rate(env) -> torch.Tensor:
    """|a_t - a_{t-1}|^2."""
    a = env.action_term
    return torch.sum((a.action - a.last_action) ** 2, dim=1)


def pose_similarity(env) -> torch.Tensor:
    """|q - q_default|^2 (seed 000 section 3.3.4)."""
    return torch.sum((env.state.joint_pos - env.action_term.default) ** 2, dim=1)


def dof_pos_limits(env, soft_ratio: float = 0.9) -> torch.Tensor:
    """How far joints go past a soft limit (soft_ratio of the range, about its middle), rad."""
    lo, hi = env.joint_limits[:, 0], env.joint_limits[:, 1]
    mid, half = (lo + hi) / 2, (hi - lo) / 2 * soft_ratio
    q = env.state.joint_pos
    return torch.sum((mid - half - q).clamp(min=0) + (q - mid - half).clamp(min=0), dim=1)


def stand_still(env, command_threshold: float = 0.1) -> torch.Tensor:
    """|q - q_default|_1 while the command is (near) zero."""
    still = torch.linalg.norm(env.command.vel, dim=1) < command_threshold
    return torch.sum(torch.abs(env.state.joint_pos - env.action_term.default), dim=1) * still


# --- feet and contacts ------------------------------------------------------------------
def feet_air_time(
    env, *, target_s: float = 0.5, command_threshold: float = 0.1, include_yaw: bool = True
) -> torch.Tensor:
    """sum over feet touching down this step of (swing time - target_s); only while commanded to move.

    With include_yaw, a turn-in-place command counts as moving (legged_gym gates on v_xy only,
    which leaves no reason to step while turning on the spot)."""
    at = env.air_time
    r = torch.sum((at.last_air_time_s - target_s) * at.first_contact, dim=1)
    cmd = env.command.vel if include_yaw else env.command.vel[:, :2]
    return r * (torch.linalg.norm(cmd, dim=1) > command_threshold)


def feet_clearance(env, target_m: float = 0.08, command_threshold: float = 0.1) -> torch.Tensor:
    """Mean over swinging feet of min(foot height above the ground under it / target_m, 1), while commanded
    to move: pays for lifting the feet over a step edge instead of scuffing (rough-terrain teacher)."""
    foot = env.state.foot_pos_w
    ground = ground_height_m(env.terrain, foot[..., :2])
    clearance = (foot[..., 2] - env.cfg.robot.foot_radius_m - ground).clamp(min=0.0) / target_m
    swing = (~env.state.foot_contact).float()
    r = (clearance.clamp(max=1.0) * swing).mean(dim=1)
    return r * (torch.linalg.norm(env.command.vel[:, :2], dim=1) > command_threshold)


def feet_stumble(env, ratio: float = 5.0) -> torch.Tensor:
    """1 where any foot's horizontal ground force exceeds ratio x its vertical force: the foot is pushing into
    a riser or a block's side instead of standing on it (legged_gym's stumble term; a penalty weight)."""
    f = env.state.foot_force_w
    return torch.any(torch.linalg.norm(f[..., :2], dim=-1) > ratio * f[..., 2].abs(), dim=1).float()


def feet_below_platform(
    env, margin_m: float = 0.03, tile_types: Sequence[str] = ("gaps", "stepping_stones")
) -> torch.Tensor:
    """Number of feet more than margin_m below the platform the robot spawned on, on tiles of tile_types (a
    foot stepping into a pit between platforms or stones; a penalty weight). 0 elsewhere and off a grid."""
    cur = env.curriculum
    if cur is None:
        return torch.zeros(env.num_envs)
    on_type = cur.columns_of(tile_types)[cur.col]  # (N,)
    sole_z = env.state.foot_pos_w[..., 2] - env.cfg.robot.foot_radius_m  # (N, feet)
    below = sole_z < env.spawn_origins_w[:, 2:3] - margin_m
    return below.sum(dim=1).float() * on_type


def collision(env) -> torch.Tensor:
    """Number of penalized bodies (thighs and shanks for Go1) touching anything."""
    return torch.sum(env.state.penalized_contact.float(), dim=1)


class direction_progress(StepDisplacement):  # noqa: N801  (a term's name is its config key)
    """Seed 003's R0 as a rate: progress past last step's position along the commanded world direction (m/s).
    The manager's weight x dt makes it weight x metres per step, the seed's w0 R0."""

    def __call__(self, env) -> torch.Tensor:
        return (self.displacement(env) * env.command.direction_w).sum(1) / env.step_dt


class direction_sideways(StepDisplacement):  # noqa: N801
    """Seed 003's R1 as a rate: |movement across the commanded direction| (m/s), a penalty weight."""

    def __call__(self, env) -> torch.Tensor:
        d = env.command.direction_w
        across = torch.stack([-d[:, 1], d[:, 0]], 1)
        return (self.displacement(env) * across).sum(1).abs() / env.step_dt


def yaw_rotation(env) -> torch.Tensor:
    """Seed 003's R2: |yaw rate| of the base (rad/s), a penalty weight."""
    return env.state.base_ang_vel_b[:, 2].abs()


def heading_in_episode_frame(env) -> torch.Tensor:
    """Squared yaw against the direction commands' episode frame (rad^2), a penalty weight: holds the heading
    a direction bit is walked in (yaw_rotation only slows a turn; this undoes the drift)."""
    return torch.square(lm.yaw_in_frame(env.state.base_quat_w, env.command.frame_yaw_rad))


def mechanical_power(env) -> torch.Tensor:
    """sum_i |omega_i tau_i| (W); weight x dt makes it the energy per step. The absolute reading of seed 003's
    R3 (docs/benchmarks.md section 22 ran it); the seed writes it signed, sum_i omega_i tau_i dt: `joint_power`."""
    return (env.state.joint_vel * env.state.joint_torque).abs().sum(1)


class goal_progress:  # noqa: N801  (a term's name is its config key)
    """Seed 002's progress reward: how much closer to the goal the base came this step, as a rate (m/s); a new
    goal or a new episode starts from zero."""

    def __init__(self, env):
        self.prev = torch.zeros(env.num_envs)
        self.fresh = torch.ones(env.num_envs, dtype=torch.bool)

    def __call__(self, env) -> torch.Tensor:
        g = env.goal
        dist = torch.linalg.norm(g.goal_w - env.state.base_pos_w[:, :2], dim=1)
        fresh = self.fresh | g.reached  # a reached goal was redrawn: its distance is a new one
        r = torch.where(fresh, torch.zeros_like(dist), (self.prev - dist) / env.step_dt)
        self.prev, self.fresh = dist, torch.zeros_like(self.fresh)
        return r

    def reset(self, ids: torch.Tensor) -> None:
        self.fresh[ids] = True


def lin_vel_x_error(env) -> torch.Tensor:
    """Seed 001's r_velocity: |v_x - v_target| (m/s), base frame, v_target the command's vx; a penalty weight."""
    return (env.state.base_lin_vel_b[:, 0] - env.command.vel[:, 0]).abs()


def quat_error(env) -> torch.Tensor:
    """Seed 001's r_orientation: ||q - identity|| of the base's quaternion (q and -q are one orientation:
    the nearer of the two); 0 level and facing the world's x axis."""
    q = env.state.base_quat_w
    one = torch.tensor([1.0, 0.0, 0.0, 0.0])
    return torch.minimum(torch.linalg.norm(q - one, dim=1), torch.linalg.norm(q + one, dim=1))


def joint_power(env) -> torch.Tensor:
    """Seed 001's r_energy and seed 003's R3: sum_i tau_i qdot_i (W), signed as written (a joint braking gives
    it back)."""
    return (env.state.joint_torque * env.state.joint_vel).sum(1)


def speed_target(env) -> torch.Tensor:
    """Seed 001's r_alive: the episode's target speed v_target (the command's vx, m/s) for every step alive."""
    return env.command.vel[:, 0]


def forward_speed(env) -> torch.Tensor:
    """Seed 002's forward reward: the base's forward speed when positive (m/s)."""
    return env.state.base_lin_vel_b[:, 0].clamp(min=0.0)


def upright(env) -> torch.Tensor:
    """Seed 002's upright reward: cosine of the base's tilt (1 upright, 0 on its side, -1 upside down)."""
    return -env.state.projected_gravity_b[:, 2]


def goal_reached(env) -> torch.Tensor:
    """1 on the step the base reaches its goal."""
    return env.goal.reached.float()


def action_l2(env) -> torch.Tensor:
    """Sum of squared actions (seed 002's -0.001 sum(a^2))."""
    return torch.sum(env.action_term.action**2, dim=1)


def termination(env) -> torch.Tensor:
    """1 for envs that terminated (not timed out) this step. A penalty weight; the manager adds it after
    clip_reward_at_zero, so a fall costs its weight x dt whatever the step's other terms."""
    return env.terminated.float()


TERMS = {
    f.__name__: f
    for f in (
        tracking_lin_vel,
        tracking_ang_vel,
        lin_vel_z,
        ang_vel_xy,
        orientation,
        roll_pitch,
        base_height,
        base_height_to_ref,
        torques,
        dof_acc,
        dof_vel,
        action_rate,
        pose_similarity,
        dof_pos_limits,
        stand_still,
        feet_air_time,
        feet_clearance,
        feet_stumble,
        feet_below_platform,
        collision,
        direction_progress,
        direction_sideways,
        yaw_rotation,
        heading_in_episode_frame,
        mechanical_power,
        goal_progress,
        lin_vel_x_error,
        quat_error,
        joint_power,
        speed_target,
        forward_speed,
        upright,
        goal_reached,
        action_l2,
        termination,
    )
}


# Seed 002 / 003 terms ---------------------------------------------------------------------------------------
def roll_pitch_step(env) -> torch.Tensor:
    """Seed 003's R2, roll-and-pitch reading (its section 5.1 "non-zero roll and pitch punishment"):
    |roll| + |pitch| of the base (rad) on each step, as a rate (/ dt) so that weight x dt is w2 x radians per
    step; a penalty weight. The yaw-rate reading is `yaw_rotation`."""
    return lm.roll_pitch_from_quat(env.state.base_quat_w).abs().sum(1) / env.step_dt


def forward_vel(env) -> torch.Tensor:
    """Seed 002's PPO forward_vel: the base's forward speed, signed (m/s, base frame)."""
    return env.state.base_lin_vel_b[:, 0]


def height_m(env) -> torch.Tensor:
    """Seed 002's PPO height: the base's height above the ground under it (m)."""
    return env.base_height_m()


def distance_to_goal(env) -> torch.Tensor:
    """Seed 002's PPO distance_to_target: the base's horizontal distance to its goal (m), a penalty weight."""
    return torch.linalg.norm(env.goal.goal_w - env.state.base_pos_w[:, :2], dim=1)


def backward_speed(env) -> torch.Tensor:
    """Seed 002's PPO backward_penalty, read as the backward speed: max(0, -v_x) (m/s), a penalty weight."""
    return (-env.state.base_lin_vel_b[:, 0]).clamp(min=0.0)


def speed_over_limit(env, max_speed_m_s: float = 1.0) -> torch.Tensor:
    """How far the base's horizontal speed is over a rated top speed: max(0, |v_xy| - max_speed_m_s)^2
    ((m/s)^2), a penalty weight (the goal task's speed limit: conf/experiment/goal_speed_limit.yaml)."""
    return (torch.linalg.norm(env.state.base_lin_vel_b[:, :2], dim=1) - max_speed_m_s).clamp(min=0.0) ** 2


TERMS.update(
    {
        f.__name__: f
        for f in (roll_pitch_step, forward_vel, height_m, distance_to_goal, backward_speed, speed_over_limit)
    }
)


class RewardManager(TermManager):
    """sum_k weight_k * term_k * dt, with per-term episode sums for the log."""

    def __init__(self, rewards_cfg: dict[str, RewardTermCfg], env, clip_at_zero: bool):
        super().__init__(TERMS, "task.rewards")
        self.dt = env.step_dt
        self.clip_at_zero = clip_at_zero
        self.terms = []
        for name, t in rewards_cfg.items():
            if t.weight != 0.0:
                call, params = self.build_term(env, name, t)
                # legged_gym adds the termination penalty after the clip: clipped, a fall would cost nothing
                # on a step whose other terms are negative anyway
                self.terms.append((name, call, float(t.weight), params, call is termination))
        self.episode_sums = {name: torch.zeros(env.num_envs) for name, *_ in self.terms}
        self.last_step = {}  # name -> (N,) weighted contribution this step (for logging/replay)

    def compute(self, env) -> torch.Tensor:
        self.update(env)
        total = torch.zeros(env.num_envs)
        after_clip = torch.zeros(env.num_envs)
        for name, func, weight, params, after in self.terms:
            r = torch.nan_to_num(func(env, **params).float()) * weight * self.dt
            self.last_step[name] = r
            if after:
                after_clip += r
            else:
                total += r
        if self.clip_at_zero:
            total = total.clamp(min=0.0)
        total += after_clip
        for name in self.episode_sums:
            self.episode_sums[name] += self.last_step[name]
        return total

    def reset(self, ids: torch.Tensor, episode_length_s: float | None = None) -> dict:
        """Mean episode sum per second of each term over the envs being reset (with episode_length_s), then
        zero them; class terms reset their per-episode state."""
        log = {}
        for name, s in self.episode_sums.items():
            if len(ids) and episode_length_s is not None:
                log[f"Episode_Reward/{name}"] = (s[ids].mean() / episode_length_s).item()
            s[ids] = 0.0
        super().reset(ids)
        return log


# Seed 000 / 001 / 004 terms ------------------------------------------------------------------------------
def lateral_vel_yaw_rate_sq(env) -> torch.Tensor:
    """Seed 001 section 4.2's r_orientation for the roll-pitch observation, eq. (4): |v_y^2| + |omega_z^2|,
    base frame (m^2/s^2 + rad^2/s^2); a penalty weight (-alpha, alpha = 0.2 the seed's best). The seed calls
    omega_z "the body's yaw"; its sources ([10], [15]) penalize the yaw rate, as here."""
    s = env.state
    return s.base_lin_vel_b[:, 1] ** 2 + s.base_ang_vel_b[:, 2] ** 2


TERMS.update({f.__name__: f for f in (lateral_vel_yaw_rate_sq,)})
