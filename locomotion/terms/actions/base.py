"""What every action term is: a map from the policy's output (N, dim) to joint targets, nothing more.

A term turns the clipped action into joint position targets (rad, tracked by the position actuators' PD) or,
with `torque_mode`, joint torques (N m, the actuators made motors). The actuator (locomotion/actuator.py)
writes those targets, steps the physics and applies latency and torque limits, the same for every kind; a
term with `physics_rate` gives it torques as a function of the state, recomputed before every substep.

A user's kind (`task.actions.kind: my_pkg.my_mod.MyAction`) subclasses ActionTerm, names its config
dataclass as `Cfg` (an ActionCfg subclass: `kind` plus the kind's own fields) and implements `process`,
`targets` (or `torques`) and `_reset`. It is built as `Cls(cfg, info=, num_envs=, robot_cfg=, model=, step_dt=)`.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from locomotion.robot import RobotInfo


@dataclass
class ActionCfg:
    """What every kind's config has: its kind, a name in ACTIONS or a dotted path to an ActionTerm subclass."""

    kind: str = "joint_position"
    # not a field: the bound of the kind's action (exported metadata reads it); joint_position makes it one
    clip = 1.0


class ActionTerm:
    """The policy output of one step (`process`) becomes joint targets (`targets`, or `torques` per substep).

    Attributes every term has: dim (the action's width), default (J,) the homing pose (rad, for joint
    observations), action and last_action (N, dim) the clipped outputs of this step and the last, clip (the
    bound `bounds` starts from), actuator_ids (J,) the actuators its targets drive, for readers of ctrl."""

    Cfg: type = ActionCfg
    torque_mode = False  # targets are joint torques (N m) and the actuators motors; else joint positions (rad)
    physics_rate = False  # torques(q, qd, bias) before every physics substep (torque_mode only)
    clip = 1.0

    def __init__(self, cfg, *, info: RobotInfo, num_envs: int, **_):
        self.info = info
        self.default = torch.as_tensor(info.default_joint_pos, dtype=torch.float32)
        self.actuator_ids = torch.as_tensor(info.actuator_ids)
        self.dim = len(info.joint_names)
        self.action = torch.zeros(num_envs, self.dim)
        self.last_action = torch.zeros(num_envs, self.dim)

    def clip_action(self, action: torch.Tensor) -> torch.Tensor:
        """The step's action clipped to +-clip; the last one kept."""
        self.last_action = self.action
        self.action = torch.clamp(action.detach().float(), -self.clip, self.clip)
        return self.action

    def process(self, action: torch.Tensor) -> None:
        raise NotImplementedError

    def targets(self) -> torch.Tensor:
        """(N, J) this step's joint targets in the robot's joint order: rad, or N m with torque_mode."""
        raise NotImplementedError

    def torques(self, q: torch.Tensor, qd: torch.Tensor, bias: torch.Tensor) -> torch.Tensor:
        """physics_rate: (N, J) joint torques for joint angles q and velocities qd (N, J) and MuJoCo's
        gravity and Coriolis torques bias (N, J), before the torque limits."""
        raise NotImplementedError

    def reset(self, ids: torch.Tensor) -> None:
        """Clear envs ids' actions and targets (the actuator holds their homing pose until the next step)."""
        self.action[ids] = 0.0
        self.last_action[ids] = 0.0
        self._reset(ids)

    def _reset(self, ids: torch.Tensor) -> None:
        """The kind's own per-env state."""

    def bounds(self) -> tuple[torch.Tensor, torch.Tensor]:
        """(dim,) low, high: past them the term clips (the range a bounded actor such as SAC's should cover)."""
        return torch.full((self.dim,), -float(self.clip)), torch.full((self.dim,), float(self.clip))
