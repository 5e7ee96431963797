"""Proprioceptive history (seed 004 Table 4.1): the last few joint-position residuals, joint
velocities and actions, newest first. Buffers hold MAX_LEN steps; terms take the first k."""
from __future__ import annotations

import torch

MAX_LEN = 5


class History:
    def __init__(self, env):
        self.buffers = {name: self._current(env, name).unsqueeze(1).repeat(1, MAX_LEN, 1)
                        for name in ("joint_pos_rel", "joint_vel", "action")}

    @staticmethod
    def _current(env, name: str) -> torch.Tensor:
        if name == "joint_pos_rel":
            return env.state.joint_pos - env.action_term.default
        if name == "joint_vel":
            return env.state.joint_vel
        return env.action_term.action

    def push(self, env, reset_ids: torch.Tensor) -> None:
        """Shift in this step's values; envs that just reset start with a history of their first state."""
        for name, buf in self.buffers.items():
            cur = self._current(env, name)
            buf[:] = torch.cat([cur.unsqueeze(1), buf[:, :-1]], dim=1)
            if len(reset_ids):
                buf[reset_ids] = cur[reset_ids].unsqueeze(1)

    def get(self, name: str, length: int) -> torch.Tensor:
        """(N, length * D): steps t, t-1, ..., newest first."""
        if not 1 <= length <= MAX_LEN:
            raise ValueError(f"history length must be in [1, {MAX_LEN}], got {length}")
        return self.buffers[name][:, :length].flatten(1)
