"""Task-space action terms: a in [-1, 1]^(3 L) places each foot in a box of its leg frame.

  task_space      foot targets tracked by Cartesian PD tau = J^T (Kp (p_d - p) - Kd v), recomputed before
                  every physics substep (seed 001 section 3.1)
  task_space_ik   the same foot targets, turned into joint targets by inverse kinematics at the policy rate

The leg frame of leg l: origin at the leg's second joint at zero angles (the thigh joint of a quadruped,
the femur joint of the hexapod), axes of the base.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from locomotion.errors import COUNT, NON_NEGATIVE, POSITIVE, bounded
from locomotion.robot import RobotCfg, RobotInfo
from locomotion.terms.actions.base import ActionCfg, ActionTerm


@dataclass
class TaskSpaceCfg(ActionCfg):
    kind: str = "task_space"
    cartesian_kp: float = bounded(500.0, POSITIVE)  # N/m (seed 001)
    cartesian_kd: float = bounded(10.0, NON_NEGATIVE)  # N s/m
    cartesian_gravity_compensation: bool = False  # add MuJoCo's bias torques (seed 001: no)


@dataclass
class TaskSpaceIKCfg(ActionCfg):
    kind: str = "task_space_ik"
    ik_iterations: int = bounded(6, COUNT)  # damped least-squares steps per policy step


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


class FootTargetAction(ActionTerm):
    """What the task-space kinds share: the legs' kinematics, the foot boxes and the foot targets target_b
    (N, L, 3), base frame, at the homing feet until the first action."""

    def __init__(self, cfg, *, info: RobotInfo, num_envs: int, robot_cfg: RobotCfg, model, **_):
        from locomotion.kinematics import LegKinematics

        super().__init__(cfg, info=info, num_envs=num_envs)
        self.kin = LegKinematics(model, info)
        self.box_lo, self.box_hi = foot_boxes(robot_cfg, self.kin, self.default)
        L = self.kin.num_legs
        self.dim = 3 * L
        self.action = torch.zeros(num_envs, self.dim)
        self.last_action = torch.zeros(num_envs, self.dim)
        self.home_b = self.kin.foot_pos(self.default[None])[0]
        self.target_b = self.home_b.expand(num_envs, L, 3).clone()

    def targets_from_action(self, a: torch.Tensor) -> torch.Tensor:
        a = a.view(a.shape[0], -1, 3)
        return self.kin.hip_pos_b + self.box_lo + 0.5 * (a + 1.0) * (self.box_hi - self.box_lo)

    def process(self, action: torch.Tensor) -> None:
        self.target_b = self.targets_from_action(self.clip_action(action))

    def _reset(self, ids: torch.Tensor) -> None:
        self.target_b[ids] = self.home_b


class TaskSpaceAction(FootTargetAction):
    """Foot positions: a in [-1, 1]^(3 L) scaled into each leg's box, tracked by Cartesian PD at the physics
    rate with per-substep Jacobians (seed 001: Kp = 500, Kd = 10)."""

    Cfg = TaskSpaceCfg
    torque_mode = True
    physics_rate = True

    def __init__(self, cfg: TaskSpaceCfg, *, info: RobotInfo, num_envs: int, robot_cfg: RobotCfg, model, **_):
        super().__init__(cfg, info=info, num_envs=num_envs, robot_cfg=robot_cfg, model=model)
        self.kp, self.kd = cfg.cartesian_kp, cfg.cartesian_kd
        self.gravity_compensation = cfg.cartesian_gravity_compensation
        self.tau = torch.zeros(num_envs, len(info.qpos_adr))

    def torques(self, q: torch.Tensor, qd: torch.Tensor, bias: torch.Tensor | None = None) -> torch.Tensor:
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
        return self.tau


class TaskSpaceIKAction(FootTargetAction):
    """The same foot boxes; inverse kinematics (warm-started damped least squares) turns the targets into
    joint targets once per policy step, and the position actuators track them."""

    Cfg = TaskSpaceIKCfg

    def __init__(self, cfg: TaskSpaceIKCfg, *, info: RobotInfo, num_envs: int, robot_cfg: RobotCfg, model, **_):
        super().__init__(cfg, info=info, num_envs=num_envs, robot_cfg=robot_cfg, model=model)
        self.iterations = cfg.ik_iterations
        self.limits = torch.as_tensor(info.joint_limits, dtype=torch.float32).clamp(-10, 10)
        self.q_target = self.default.expand(num_envs, -1).clone()  # rad

    def process(self, action: torch.Tensor) -> None:
        super().process(action)
        self.q_target = self.kin.inverse(self.target_b, self.q_target, iterations=self.iterations, limits=self.limits)

    def targets(self) -> torch.Tensor:
        return self.q_target

    def _reset(self, ids: torch.Tensor) -> None:
        super()._reset(ids)
        self.q_target[ids] = self.default
