"""The cpg action terms: a periodic foot-trajectory generator per leg whose frequency the policy modulates,
through inverse kinematics (seed 004 Table 4.1), plus residuals: foot positions (`cpg`) or joint angles
(`cpg_joint`, the seed's 16-dim action: 4 leg-frequency offsets, 12 joint targets)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from locomotion.errors import NON_NEGATIVE, POSITIVE, bounded
from locomotion.robot import RobotCfg, RobotInfo
from locomotion.terms.actions.task_space import TaskSpaceIKAction, TaskSpaceIKCfg


@dataclass
class _PatternCfg(TaskSpaceIKCfg):
    """The pattern generator's fields, shared by the two CPG kinds (not a kind itself)."""

    base_frequency_hz: float = bounded(2.0, POSITIVE)
    max_frequency_offset_hz: float = bounded(1.0, NON_NEGATIVE)  # |a_f| = 1 shifts a leg's frequency by this much
    swing_height_m: float = bounded(0.06, POSITIVE)  # foot lift at mid-swing


@dataclass
class CPGCfg(_PatternCfg):
    kind: str = "cpg"
    residual_scale_m: float = bounded(0.05, NON_NEGATIVE)  # foot residual per unit action


@dataclass
class CPGJointCfg(_PatternCfg):
    kind: str = "cpg_joint"
    joint_residual_scale_rad: float = bounded(0.25, NON_NEGATIVE)  # joint residual per unit action


class CPGAction(TaskSpaceIKAction):
    """A central pattern generator (seed 004 Table 4.1, after Lee et al. 2020 and Miki et al. 2022).
    Each leg's phase advances at base_frequency_hz + max_frequency_offset_hz * a_f; during the first half of
    a cycle the foot follows a swing arc of swing_height_m above its homing position, during the second it
    stays down. a = [L frequency offsets, 3 L foot residuals * residual_scale_m]; the sum goes through IK.
    With max_frequency_offset_hz = 0 the phases are locked (a fixed trot or tripod) and a is the residuals only."""

    Cfg = CPGCfg

    def __init__(self, cfg: CPGCfg, *, info: RobotInfo, num_envs: int, robot_cfg: RobotCfg, model, step_dt: float, **_):
        super().__init__(cfg, info=info, num_envs=num_envs, robot_cfg=robot_cfg, model=model)
        self._init_phases(cfg, num_envs, step_dt, residual_dim=3 * self.kin.num_legs)
        self.residual_m = cfg.residual_scale_m

    def _init_phases(self, cfg: _PatternCfg, num_envs: int, step_dt: float, *, residual_dim: int) -> None:
        L = self.kin.num_legs
        self.step_dt = step_dt
        self.f0, self.df = cfg.base_frequency_hz, cfg.max_frequency_offset_hz
        self.num_freq = L if self.df > 0 else 0
        self.dim = self.num_freq + residual_dim
        self.action = torch.zeros(num_envs, self.dim)
        self.last_action = torch.zeros(num_envs, self.dim)
        self.swing_m = cfg.swing_height_m
        # a trot for 4 legs (diagonal pairs in phase), a tripod for 6 (alternate legs in phase)
        self.phase0 = torch.tensor([math.pi * ((leg + (leg // 2 if L == 4 else 0)) % 2) for leg in range(L)])
        self.phase = self.phase0.expand(num_envs, L).clone()

    def advance(self, a: torch.Tensor) -> torch.Tensor:
        """Each leg's phase one policy step on at its modulated frequency; the feet's lift (N, L), m."""
        F = self.num_freq
        freq = self.f0 + self.df * a[:, :F] if F else torch.full_like(self.phase, self.f0)
        self.phase = torch.remainder(self.phase + 2 * math.pi * freq * self.step_dt, 2 * math.pi)
        return self.swing_m * torch.clamp(torch.sin(self.phase), min=0.0)  # swing in [0, pi), stance after

    def process(self, action: torch.Tensor) -> None:
        a = self.clip_action(action)
        L, F = self.kin.num_legs, self.num_freq
        lift = self.advance(a)
        target = self.home_b + self.residual_m * a[:, F:].view(-1, L, 3)
        target[..., 2] += lift
        self.target_b = target
        self.q_target = self.kin.inverse(target, self.q_target, iterations=self.iterations, limits=self.limits)

    def _reset(self, ids: torch.Tensor) -> None:
        super()._reset(ids)
        self.phase[ids] = self.phase0


class CPGJointAction(CPGAction):
    """Seed 004's action (Table 4.1's 2 x 16 action history): the same pattern generator's foot arcs through
    IK, plus joint-angle residuals. a = [L frequency offsets, J joint residuals * joint_residual_scale_rad];
    the joint targets are IK(home + lift) + the residuals."""

    Cfg = CPGJointCfg

    def __init__(
        self, cfg: CPGJointCfg, *, info: RobotInfo, num_envs: int, robot_cfg: RobotCfg, model, step_dt: float, **_
    ):
        TaskSpaceIKAction.__init__(self, cfg, info=info, num_envs=num_envs, robot_cfg=robot_cfg, model=model)
        self._init_phases(cfg, num_envs, step_dt, residual_dim=len(info.joint_names))
        self.residual_rad = cfg.joint_residual_scale_rad
        self.q_ik = self.q_target.clone()  # the pattern's joint angles (rad), IK's warm start

    def process(self, action: torch.Tensor) -> None:
        a = self.clip_action(action)
        target = self.home_b.expand(a.shape[0], -1, -1).clone()
        target[..., 2] += self.advance(a)
        self.target_b = target
        self.q_ik = self.kin.inverse(target, self.q_ik, iterations=self.iterations, limits=self.limits)
        self.q_target = self.q_ik + self.residual_rad * a[:, self.num_freq :]

    def _reset(self, ids: torch.Tensor) -> None:
        super()._reset(ids)
        self.q_ik[ids] = self.default
