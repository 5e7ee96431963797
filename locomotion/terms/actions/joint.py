"""Joint-space action terms: one action per joint, in the robot's joint order.

joint_position  residual joint targets around the homing pose
joint_range     joint targets spanning each joint's range: a in [-1, 1] maps onto [lower, upper]
torque          joint torques, effort_limit * clip(a, -1, 1) (seed 001's first joint-space baseline)
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from locomotion.errors import POSITIVE, ConfigError, bounded
from locomotion.robot import RobotCfg, RobotInfo
from locomotion.terms.actions.base import ActionCfg, ActionTerm


@dataclass
class JointPositionCfg(ActionCfg):
    kind: str = "joint_position"
    scale: float | None = bounded(None, POSITIVE)  # rad per unit action; None: the robot's action_scale
    clip: float = bounded(100.0, POSITIVE)


@dataclass
class JointRangeCfg(ActionCfg):
    kind: str = "joint_range"


@dataclass
class TorqueCfg(ActionCfg):
    kind: str = "torque"


class JointPositionAction(ActionTerm):
    """Residual joint positions around the homing pose (seed 000 section 3.1):
    target = q_homing + scale * clip(a); tracked by MuJoCo's position actuators at the physics rate."""

    Cfg = JointPositionCfg

    def __init__(self, cfg: JointPositionCfg, *, info: RobotInfo, num_envs: int, robot_cfg: RobotCfg, **_):
        super().__init__(cfg, info=info, num_envs=num_envs)
        self.scale = cfg.scale if cfg.scale is not None else robot_cfg.action_scale
        self.clip = cfg.clip
        self.target = self.default.expand(num_envs, -1).clone()  # rad

    def process(self, action: torch.Tensor) -> None:
        self.target = self.default + self.scale * self.clip_action(action)

    def targets(self) -> torch.Tensor:
        return self.target

    def bounds(self) -> tuple[torch.Tensor, torch.Tensor]:
        """The clip, tightened to the joint limits: a target past a limit asks for nothing more."""
        lim = (torch.as_tensor(self.info.joint_limits, dtype=torch.float32) - self.default[:, None]) / self.scale
        lim = torch.nan_to_num(lim, posinf=self.clip, neginf=-self.clip).clamp(-self.clip, self.clip)
        return lim[:, 0], lim[:, 1]

    def _reset(self, ids: torch.Tensor) -> None:
        self.target[ids] = self.default


class JointRangeAction(ActionTerm):
    """target = centre + half_range * clip(a, -1, 1) of each joint's range: a = 0 is the middle of every range,
    not the homing pose (seed 001 does not say how its joint targets are scaled; this is the unbiased choice)."""

    Cfg = JointRangeCfg

    def __init__(self, cfg: JointRangeCfg, *, info: RobotInfo, num_envs: int, **_):
        super().__init__(cfg, info=info, num_envs=num_envs)
        lim = torch.as_tensor(info.joint_limits, dtype=torch.float32)
        if not torch.isfinite(lim).all():
            raise ConfigError("task.actions.kind", "joint_range needs a finite range on every joint of the robot")
        self.centre_rad, self.half_range_rad = lim.mean(1), (lim[:, 1] - lim[:, 0]) / 2
        self.target = self.default.expand(num_envs, -1).clone()  # rad

    def process(self, action: torch.Tensor) -> None:
        self.target = self.centre_rad + self.half_range_rad * self.clip_action(action)

    def targets(self) -> torch.Tensor:
        return self.target

    def _reset(self, ids: torch.Tensor) -> None:
        self.target[ids] = self.default


class TorqueAction(ActionTerm):
    """tau = effort_limit * clip(a, -1, 1), held for the whole policy step."""

    Cfg = TorqueCfg
    torque_mode = True

    def __init__(self, cfg: TorqueCfg, *, info: RobotInfo, num_envs: int, **_):
        super().__init__(cfg, info=info, num_envs=num_envs)
        self.limit_nm = torch.as_tensor(info.effort_limits, dtype=torch.float32)
        self.target = torch.zeros(num_envs, self.dim)  # N m

    def process(self, action: torch.Tensor) -> None:
        self.target = self.limit_nm * self.clip_action(action)

    def targets(self) -> torch.Tensor:
        return self.target

    def _reset(self, ids: torch.Tensor) -> None:
        self.target[ids] = 0.0
