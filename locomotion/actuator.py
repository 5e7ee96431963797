"""The actuators, for every action kind: joint targets in, physics substeps out.

An action term (terms/actions) turns the policy's output into joint targets; this is the one place they
reach MuJoCo. Two modes, set by the term's `torque_mode`:

  position  targets are joint angles (rad); every joint's actuator is a position one whose PD
            force = kp (target - q) - kd qdot (robot.kp/kd, `make_position_actuator` at build) MuJoCo
            evaluates at the physics rate, bounded by its forcerange (the motor's effort limit)
  torque    targets are joint torques (N m), clamped to the effort limits; the actuators are motors
            (gain 1, no bias: `prepare_model`)

A term with `physics_rate` gives its torques as a function of the state, recomputed before every substep.
Latency (randomization.action_latency_steps): env i runs its first latency[i] substeps on the last step's
targets.
"""

from __future__ import annotations

from typing import Dict, Optional

import mujoco
import numpy as np
import torch

from locomotion.sim import PhysicsSim, merge_faults

# dynamics under which ctrl stays a target (a filter delays it); others are replaced
FILTERS = (mujoco.mjtDyn.mjDYN_NONE, mujoco.mjtDyn.mjDYN_FILTER, mujoco.mjtDyn.mjDYN_FILTEREXACT)


def _limited(flag, lo_hi) -> bool:
    return flag != mujoco.mjtLimited.mjLIMITED_FALSE and lo_hi[0] < lo_hi[1]


def make_position_actuator(a, kp: float, kd: float) -> None:
    """force = kp (ctrl - q) - kd qdot. A <motor>, <velocity>, <general> or geared joint actuator becomes a <position>
    with gear 1: its ctrlrange, a torque or velocity range, no longer bounds the target; its joint torque bound, gear
    x forcerange (for a motor without one, gear x gain x ctrlrange), stays as forcerange, so effort limits survive."""
    fixed, affine = a.gaintype == mujoco.mjtGain.mjGAIN_FIXED, a.biastype == mujoco.mjtBias.mjBIAS_AFFINE
    if not (fixed and affine and a.biasprm[1] != 0 and a.dyntype in FILTERS and a.gear[0] == 1):
        motor = fixed and a.biastype == mujoco.mjtBias.mjBIAS_NONE and a.dyntype == mujoco.mjtDyn.mjDYN_NONE
        if motor and not _limited(a.forcelimited, a.forcerange) and _limited(a.ctrllimited, a.ctrlrange):
            a.forcelimited, a.forcerange = mujoco.mjtLimited.mjLIMITED_TRUE, a.gainprm[0] * a.ctrlrange
        a.forcerange = np.sort(a.gear[0] * a.forcerange)
        a.set_to_position(kp=1.0)  # dynamics none: no activation (an <intvelocity>'s integrated target) remains
        off = mujoco.mjtLimited.mjLIMITED_FALSE
        a.gear, a.ctrllimited, a.actlimited = [1.0, 0, 0, 0, 0, 0], off, off
    a.gainprm[0] = kp
    a.biasprm[:3] = [0.0, -kp, -kd]


def step_with_latency(
    sim: PhysicsSim, nstep: int, latency: torch.Tensor, *, old_ctrl: torch.Tensor, new_ctrl: torch.Tensor
) -> Dict[str, torch.Tensor]:
    """Envs with latency L (substeps) run L substeps on old_ctrl, then nstep - L on new_ctrl."""
    faults = None
    if not sim.steps_subsets:  # a sim that steps every env at once: each substep, each env's ctrl of that substep
        for k in range(nstep):
            sim.ctrl[:] = torch.where((latency > k)[:, None], old_ctrl, new_ctrl)
            faults = merge_faults(faults, sim.step(1))
        assert faults is not None
        return faults
    sim.ctrl[:] = old_ctrl
    for lat in sorted(set(latency.tolist())):
        ids = torch.nonzero(latency == lat).flatten()
        if lat > 0:
            faults = merge_faults(faults, sim.step(int(lat), ids.numpy()))
        sim.ctrl[ids] = new_ctrl[ids]
        if nstep - lat > 0:
            faults = merge_faults(faults, sim.step(int(nstep - lat), ids.numpy()))
    assert faults is not None  # num_envs >= 1 and nstep >= 1: some substep ran
    return faults


class Actuator:
    """Writes an action term's targets to the robot's actuators and steps the physics."""

    def __init__(self, term, info):
        self.term = term
        self.torque_mode = bool(term.torque_mode)
        self.actuator_ids = torch.as_tensor(info.actuator_ids)
        self.qpos_adr, self.qvel_adr = info.qpos_adr, info.qvel_adr
        self.homing_rad = torch.as_tensor(info.default_joint_pos)
        self.effort_limit_nm = torch.as_tensor(info.effort_limits, dtype=torch.float32)

    def prepare_model(self, model: mujoco.MjModel) -> None:
        """Torque mode: the actuators become motors (force = ctrl); position actuators stay as built."""
        if self.torque_mode:
            ids = self.actuator_ids.numpy()
            model.actuator_gainprm[ids, 0] = 1.0
            model.actuator_biasprm[ids, :3] = 0.0

    def limit(self, tau_nm: torch.Tensor) -> torch.Tensor:
        """Joint torques clamped to the effort limits."""
        return torch.maximum(torch.minimum(tau_nm, self.effort_limit_nm), -self.effort_limit_nm)

    def reset(self, ids: torch.Tensor, ctrl: torch.Tensor) -> None:
        """Envs ids' actuators hold the homing pose until the first action (motors: zero torque)."""
        ctrl[ids] = 0.0
        if not self.torque_mode:
            ctrl[ids[:, None], self.actuator_ids] = self.homing_rad.to(ctrl.dtype)

    def _write(self, ctrl: torch.Tensor, targets: torch.Tensor) -> None:
        ctrl[:, self.actuator_ids] = targets.to(ctrl.dtype)

    def actuate(self, sim: PhysicsSim, decimation: int, latency_steps: Optional[torch.Tensor] = None) -> dict:
        """The term's targets to the actuators, then `decimation` physics substeps; returns the sim's fault
        masks. With latency_steps (N,), env i keeps its old targets for its first latency_steps[i] substeps
        (refused at validation for physics-rate terms)."""
        if self.term.physics_rate:
            return self._actuate_per_substep(sim, decimation)
        targets = self.term.targets()
        if self.torque_mode:
            targets = self.limit(targets)
        if latency_steps is None:
            self._write(sim.ctrl, targets)
            return sim.step(decimation)
        old = sim.ctrl.clone()
        self._write(sim.ctrl, targets)
        return step_with_latency(sim, decimation, latency_steps, old_ctrl=old, new_ctrl=sim.ctrl.clone())

    def _actuate_per_substep(self, sim: PhysicsSim, decimation: int) -> dict:
        faults = None
        qa, va = self.qpos_adr, self.qvel_adr
        for _ in range(decimation):
            tau = self.term.torques(sim.qpos[:, qa], sim.qvel[:, va], sim.qfrc_bias[:, va])
            self._write(sim.ctrl, self.limit(tau))
            faults = merge_faults(faults, sim.step(1))
        assert faults is not None  # decimation >= 1 (validated)
        return faults
