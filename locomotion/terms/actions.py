"""Action terms: a policy output (N, A) becomes actuator targets written to the sim's ctrl."""
from __future__ import annotations

import torch

from locomotion.robot import RobotInfo


class JointPositionAction:
    """Residual joint positions around the homing pose (seed 000 section 3.1):
    target = q_homing + scale * clip(a); tracked by MuJoCo's position actuators at the physics rate."""

    def __init__(self, cfg, info: RobotInfo, num_envs: int, robot_action_scale: float):
        self.scale = float(cfg.scale if cfg.scale is not None else robot_action_scale)
        self.clip = float(cfg.clip)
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

    def reset(self, ids: torch.Tensor) -> None:
        self.action[ids] = 0.0
        self.last_action[ids] = 0.0
        self.target[ids] = self.default


ACTIONS = {"joint_position": JointPositionAction}
