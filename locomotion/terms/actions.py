"""Action terms: a policy output (N, A) becomes what the sim's actuators get (`task.actions.kind`).

  joint_position  residual joint targets around the homing pose, MuJoCo's position actuators track them
  joint_range     joint targets spanning each joint's range: a in [-1, 1] maps onto [lower, upper] (the
                  joint-space analogue of task_space's foot box: no stance bias)
  torque          joint torques, effort_limit * clip(a, -1, 1) (seed 001's first joint-space baseline)
  task_space      foot positions in per-leg boxes of the leg frame, tracked by Cartesian PD
                  tau = J^T (Kp (p_d - p) - Kd v) at the physics rate (seed 001 section 3.1)
  task_space_ik   the same foot targets, turned into joint targets by inverse kinematics at the policy rate
  cpg             a periodic foot-trajectory generator per leg whose frequency the policy modulates, plus
                  foot-position residuals, through inverse kinematics (seed 004 Table 4.1)

Every term has `dim`, `default` (the homing pose, for joint observations), `action`/`last_action`,
`process(a)` once per policy step, `actuate(sim, decimation, latency_steps)` (writes the actuators and
steps the physics; returns the sim's fault masks) and `reset(ids, ctrl)`. Terms with `torque_mode` drive
the actuators as motors (gain 1, no bias: `prepare_model`); terms with `physics_rate` recompute their
torques from the state before every physics substep (`substep`).

The leg frame of leg l: origin at the leg's second joint at zero angles (the thigh joint of a quadruped,
the femur joint of the hexapod), axes of the base.

Long: five action spaces, one short class each, sharing their reset and actuation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from locomotion.errors import COUNT, NON_NEGATIVE, POSITIVE, ConfigError, bounded, check_choice
from locomotion.robot import RobotCfg, RobotInfo
from locomotion.sim import BatchSim, merge_faults


@dataclass
class ActionCfg:
    kind: str = "joint_position"  # joint_position, joint_range, torque, task_space, task_space_ik, cpg (ACTIONS below)
    scale: float | None = bounded(None, POSITIVE)  # joint_position: rad per unit action; None: the robot's action_scale
    clip: float = bounded(100.0, POSITIVE)
    cartesian_kp: float = bounded(500.0, POSITIVE)  # task_space: N/m (seed 001)
    cartesian_kd: float = bounded(10.0, NON_NEGATIVE)  # task_space: N s/m
    cartesian_gravity_compensation: bool = False  # task_space: add MuJoCo's bias torques (seed 001: no)
    ik_iterations: int = bounded(6, COUNT)  # task_space_ik, cpg: damped least-squares steps per policy step
    base_frequency_hz: float = bounded(2.0, POSITIVE)  # cpg
    max_frequency_offset_hz: float = bounded(1.0, NON_NEGATIVE)  # cpg: |a_f| = 1 shifts a leg's frequency by this much
    swing_height_m: float = bounded(0.06, POSITIVE)  # cpg: foot lift at mid-swing
    residual_scale_m: float = bounded(0.05, NON_NEGATIVE)  # cpg: foot residual per unit action


def validate(a: ActionCfg, key: str = "task.actions") -> None:
    check_choice(f"{key}.kind", a.kind, list(ACTIONS), what="action")  # the numbers: bounded fields


class ActionTerm:
    """What every action term shares: the reset of its envs' actuators and buffers."""

    torque_mode = False
    physics_rate = False
    info: RobotInfo
    actuator_ids: torch.Tensor
    dim: int
    clip: float

    def reset(self, ids: torch.Tensor, ctrl: torch.Tensor | None = None) -> None:
        """Clear envs ids' actions; with ctrl, their actuators hold the homing pose until the first action
        (motors: zero torque)."""
        if ctrl is not None:
            ctrl[ids] = 0.0
            if not self.torque_mode:
                ctrl[ids[:, None], self.actuator_ids] = torch.as_tensor(self.info.default_joint_pos).to(ctrl.dtype)
        self._reset(ids)

    def _reset(self, ids: torch.Tensor) -> None:
        raise NotImplementedError

    def bounds(self) -> tuple[torch.Tensor, torch.Tensor]:
        """(dim,) low, high: past them the term clips (the range a bounded actor such as SAC's should cover)."""
        return torch.full((self.dim,), -float(self.clip)), torch.full((self.dim,), float(self.clip))


class JointPositionAction(ActionTerm):
    """Residual joint positions around the homing pose (seed 000 section 3.1):
    target = q_homing + scale * clip(a); tracked by MuJoCo's position actuators at the physics rate."""

    torque_mode = False
    physics_rate = False

    def __init__(self, cfg: ActionCfg, *, info: RobotInfo, num_envs: int, robot_cfg: RobotCfg, **_):
        self.scale = cfg.scale if cfg.scale is not None else robot_cfg.action_scale
        self.clip = cfg.clip
        self.info = info
        self.default = torch.as_tensor(info.default_joint_pos, dtype=torch.float32)
        self.actuator_ids = torch.as_tensor(info.actuator_ids)
        self.dim = info.num_joints
        self.action = torch.zeros(num_envs, self.dim)  # the clipped policy output this step
        self.last_action = torch.zeros(num_envs, self.dim)
        self.target = self.default.expand(num_envs, -1).clone()  # rad

    def process(self, action: torch.Tensor) -> None:
        self.last_action = self.action
        self.action = torch.clamp(action.detach().float(), -self.clip, self.clip)
        self.target = self.default + self.scale * self.action

    def apply(self, ctrl: torch.Tensor) -> None:
        ctrl[:, self.actuator_ids] = self.target.to(ctrl.dtype)

    def actuate(self, sim: BatchSim, decimation: int, latency_steps: torch.Tensor | None = None) -> dict:
        """Targets to the actuators, then `decimation` physics substeps (MuJoCo runs the PD); with
        latency_steps (N,), env i keeps its old targets for its first latency_steps[i] substeps."""
        if latency_steps is None:
            self.apply(sim.ctrl)
            return sim.step(decimation)
        old = sim.ctrl.clone()
        self.apply(sim.ctrl)
        return sim.step_with_latency(decimation, latency_steps, old_ctrl=old, new_ctrl=sim.ctrl.clone())

    def prepare_model(self, model) -> None:
        """Position actuators as the robot describes them: nothing to change."""

    def bounds(self) -> tuple[torch.Tensor, torch.Tensor]:
        """The clip, tightened to the joint limits: a target past a limit asks for nothing more."""
        lim = (torch.as_tensor(self.info.joint_limits, dtype=torch.float32) - self.default[:, None]) / self.scale
        lim = torch.nan_to_num(lim, posinf=self.clip, neginf=-self.clip).clamp(-self.clip, self.clip)
        return lim[:, 0], lim[:, 1]

    def _reset(self, ids: torch.Tensor) -> None:
        self.action[ids] = 0.0
        self.last_action[ids] = 0.0
        self.target[ids] = self.default


class JointRangeAction(JointPositionAction):
    """target = centre + half_range * clip(a, -1, 1) of each joint's range: a = 0 is the middle of every range,
    not the homing pose (seed 001 does not say how its joint targets are scaled; this is the unbiased choice)."""

    bounds = ActionTerm.bounds  # +-1: the joint ranges

    def __init__(self, cfg: ActionCfg, *, info: RobotInfo, num_envs: int, robot_cfg: RobotCfg, **_):
        super().__init__(cfg, info=info, num_envs=num_envs, robot_cfg=robot_cfg)
        self.clip = 1.0
        lim = torch.as_tensor(info.joint_limits, dtype=torch.float32)
        if not torch.isfinite(lim).all():
            raise ConfigError("task.actions.kind", "joint_range needs a finite range on every joint of the robot")
        self.centre_rad, self.half_range_rad = lim.mean(1), (lim[:, 1] - lim[:, 0]) / 2

    def process(self, action: torch.Tensor) -> None:
        self.last_action = self.action
        self.action = torch.clamp(action.detach().float(), -1.0, 1.0)
        self.target = self.centre_rad + self.half_range_rad * self.action


class TorqueAction(JointPositionAction):
    """tau = effort_limit * clip(a, -1, 1), held for the whole policy step."""

    torque_mode = True
    bounds = ActionTerm.bounds  # +-1: the effort limits, not the joint limits

    def __init__(self, cfg: ActionCfg, *, info: RobotInfo, num_envs: int, robot_cfg: RobotCfg, **_):
        super().__init__(cfg, info=info, num_envs=num_envs, robot_cfg=robot_cfg)
        self.clip = 1.0
        self.limit_nm = torch.as_tensor(info.effort_limits, dtype=torch.float32)
        self.target = torch.zeros(num_envs, self.dim)  # N m

    def process(self, action: torch.Tensor) -> None:
        self.last_action = self.action
        self.action = torch.clamp(action.detach().float(), -1.0, 1.0)
        self.target = self.limit_nm * self.action

    def prepare_model(self, model) -> None:
        """The actuators become motors: force = ctrl."""
        ids = self.info.actuator_ids
        model.actuator_gainprm[ids, 0] = 1.0
        model.actuator_biasprm[ids, :3] = 0.0

    def _reset(self, ids: torch.Tensor) -> None:
        super()._reset(ids)
        self.target[ids] = 0.0


def foot_boxes(robot_cfg: RobotCfg, kin, default_q: torch.Tensor):
    """(L, 3) lower and upper corners (m) of each leg's foot box in its leg frame: robot.foot_box_m if set
    (seed 001 gives A1's), else centred on the homing foot position in x/y, with half-widths 0.5 and 0.125
    leg lengths and z from -0.825 to -0.375 leg lengths (seed 001's A1 box scaled by its 0.4 m leg)."""
    L = kin.num_legs
    if robot_cfg.foot_box_m:
        b = robot_cfg.foot_box_m
        lo = torch.tensor([b["x"][0], b["y"][0], b["z"][0]]).expand(L, 3)
        hi = torch.tensor([b["x"][1], b["y"][1], b["z"][1]]).expand(L, 3)
        return lo.clone(), hi.clone()
    home = kin.foot_pos(default_q[None])[0] - kin.hip_pos_b  # (L, 3)
    leg_len = (kin.foot_pos(torch.zeros_like(default_q[None]))[0] - kin.hip_pos_b).norm(dim=1)  # straight leg
    half = torch.stack([0.5 * leg_len, 0.125 * leg_len], 1)
    lo = torch.cat([home[:, :2] - half, -0.825 * leg_len[:, None]], 1)
    hi = torch.cat([home[:, :2] + half, -0.375 * leg_len[:, None]], 1)
    return lo, hi


class TaskSpaceAction(TorqueAction):
    """Foot positions: a in [-1, 1]^(3 L) scaled into each leg's box, tracked by Cartesian PD at the physics
    rate with per-substep Jacobians (seed 001: Kp = 500, Kd = 10)."""

    torque_mode = True
    physics_rate = True

    def __init__(self, cfg: ActionCfg, *, info: RobotInfo, num_envs: int, robot_cfg: RobotCfg, model, **_):
        from locomotion.kinematics import LegKinematics

        self.kin = LegKinematics(model, info)
        self.info = info
        self.clip = 1.0
        self.default = torch.as_tensor(info.default_joint_pos, dtype=torch.float32)
        self.actuator_ids = torch.as_tensor(info.actuator_ids)
        self.limit_nm = torch.as_tensor(info.effort_limits, dtype=torch.float32)
        self.kp, self.kd = cfg.cartesian_kp, cfg.cartesian_kd
        self.gravity_compensation = cfg.cartesian_gravity_compensation
        self.box_lo, self.box_hi = foot_boxes(robot_cfg, self.kin, self.default)
        L = self.kin.num_legs
        self.dim = 3 * L
        self.action = torch.zeros(num_envs, self.dim)
        self.last_action = torch.zeros(num_envs, self.dim)
        self.home_b = self.kin.foot_pos(self.default[None])[0]
        self.target_b = self.home_b.expand(num_envs, L, 3).clone()  # (N, L, 3) foot targets, base frame
        self.tau = torch.zeros(num_envs, len(info.qpos_adr))

    def targets_from_action(self, a: torch.Tensor) -> torch.Tensor:
        a = a.view(a.shape[0], -1, 3)
        return self.kin.hip_pos_b + self.box_lo + 0.5 * (a + 1.0) * (self.box_hi - self.box_lo)

    def process(self, action: torch.Tensor) -> None:
        self.last_action = self.action
        self.action = torch.clamp(action.detach().float(), -1.0, 1.0)
        self.target_b = self.targets_from_action(self.action)

    def substep(self, q: torch.Tensor, qd: torch.Tensor, bias: torch.Tensor | None = None) -> torch.Tensor:
        """Joint torques (N, J) for joint angles q and velocities qd (N, J), in the robot's joint order;
        with cartesian_gravity_compensation, plus bias (N, J): MuJoCo's gravity and Coriolis torques."""
        p, J = self.kin.foot_pos_and_jacobian(q.float())
        for leg, cols in enumerate(self.kin.cols):
            Jl = J[:, leg]
            v = (Jl @ qd[:, cols].float()[..., None]).squeeze(-1)
            force = self.kp * (self.target_b[:, leg] - p[:, leg]) - self.kd * v
            self.tau[:, cols] = (Jl.transpose(1, 2) @ force[..., None]).squeeze(-1)
        if self.gravity_compensation and bias is not None:
            self.tau += bias.float()
        return torch.maximum(torch.minimum(self.tau, self.limit_nm), -self.limit_nm)

    def actuate(self, sim: BatchSim, decimation: int, latency_steps: torch.Tensor | None = None) -> dict:
        """Torques recomputed from the state before every substep (latency is refused at validation)."""
        faults = None
        qa, va, ids = self.info.qpos_adr, self.info.qvel_adr, self.info.actuator_ids
        for _ in range(decimation):
            tau = self.substep(sim.qpos[:, qa], sim.qvel[:, va], sim.qfrc_bias[:, va])
            sim.ctrl[:, ids] = tau.to(sim.ctrl.dtype)
            faults = merge_faults(faults, sim.step(1))
        assert faults is not None  # decimation >= 1 (validated)
        return faults

    def _reset(self, ids: torch.Tensor) -> None:
        self.action[ids] = 0.0
        self.last_action[ids] = 0.0
        self.target_b[ids] = self.home_b


class TaskSpaceIKAction(TaskSpaceAction):
    """The same foot boxes; inverse kinematics (warm-started damped least squares) turns the targets into
    joint targets once per policy step, and the position actuators track them."""

    torque_mode = False
    physics_rate = False

    def __init__(self, cfg: ActionCfg, *, info: RobotInfo, num_envs: int, robot_cfg: RobotCfg, model, **_):
        super().__init__(cfg, info=info, num_envs=num_envs, robot_cfg=robot_cfg, model=model)
        self.iterations = cfg.ik_iterations
        self.limits = torch.as_tensor(info.joint_limits, dtype=torch.float32).clamp(-10, 10)
        self.q_target = self.default.expand(num_envs, -1).clone()

    def process(self, action: torch.Tensor) -> None:
        super().process(action)
        self.q_target = self.kin.inverse(self.target_b, self.q_target, iterations=self.iterations, limits=self.limits)

    def apply(self, ctrl: torch.Tensor) -> None:
        ctrl[:, self.actuator_ids] = self.q_target.to(ctrl.dtype)

    actuate = JointPositionAction.actuate
    prepare_model = JointPositionAction.prepare_model

    def _reset(self, ids: torch.Tensor) -> None:
        super()._reset(ids)
        self.q_target[ids] = self.default


class CPGAction(TaskSpaceIKAction):
    """A central pattern generator (seed 004 Table 4.1, after Lee et al. 2020 and Miki et al. 2022).
    Each leg's phase advances at base_frequency_hz + max_frequency_offset_hz * a_f; during the first half of
    a cycle the foot follows a swing arc of swing_height_m above its homing position, during the second it
    stays down. a = [L frequency offsets, 3 L foot residuals * residual_scale_m]; the sum goes through IK.
    With max_frequency_offset_hz = 0 the phases are locked (a fixed trot or tripod) and a is the residuals only."""

    def __init__(self, cfg: ActionCfg, *, info: RobotInfo, num_envs: int, robot_cfg: RobotCfg, model, step_dt: float):
        super().__init__(cfg, info=info, num_envs=num_envs, robot_cfg=robot_cfg, model=model)
        L = self.kin.num_legs
        self.step_dt = step_dt
        self.f0, self.df = cfg.base_frequency_hz, cfg.max_frequency_offset_hz
        self.num_freq = L if self.df > 0 else 0
        self.dim = self.num_freq + 3 * L
        self.action = torch.zeros(num_envs, self.dim)
        self.last_action = torch.zeros(num_envs, self.dim)
        self.swing_m, self.residual_m = cfg.swing_height_m, cfg.residual_scale_m
        # a trot for 4 legs (diagonal pairs in phase), a tripod for 6 (alternate legs in phase)
        self.phase0 = torch.tensor([math.pi * ((leg + (leg // 2 if L == 4 else 0)) % 2) for leg in range(L)])
        self.phase = self.phase0.expand(num_envs, L).clone()

    def process(self, action: torch.Tensor) -> None:
        self.last_action = self.action
        self.action = torch.clamp(action.detach().float(), -1.0, 1.0)
        L, F = self.kin.num_legs, self.num_freq
        freq = self.f0 + self.df * self.action[:, :F] if F else torch.full_like(self.phase, self.f0)
        self.phase = torch.remainder(self.phase + 2 * math.pi * freq * self.step_dt, 2 * math.pi)
        lift = self.swing_m * torch.clamp(torch.sin(self.phase), min=0.0)  # swing in [0, pi), stance after
        target = self.home_b + self.residual_m * self.action[:, F:].view(-1, L, 3)
        target[..., 2] += lift
        self.target_b = target
        self.q_target = self.kin.inverse(target, self.q_target, iterations=self.iterations, limits=self.limits)

    def _reset(self, ids: torch.Tensor) -> None:
        super()._reset(ids)
        self.phase[ids] = self.phase0


ACTIONS = {
    "joint_position": JointPositionAction,
    "joint_range": JointRangeAction,
    "torque": TorqueAction,
    "task_space": TaskSpaceAction,
    "task_space_ik": TaskSpaceIKAction,
    "cpg": CPGAction,
}
