"""Velocity commands (vx, vy in the base frame, yaw rate) and an optional base-height reference."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import torch

from locomotion import math as lm
from locomotion.errors import ConfigError, check_fraction, check_positive, check_range
from locomotion.math import uniform as _uniform


@dataclass
class CommandCfg:
    lin_vel_x: list[float] = field(default_factory=lambda: [-1.0, 1.0])  # m/s, base frame
    lin_vel_y: list[float] = field(default_factory=lambda: [-1.0, 1.0])  # m/s
    ang_vel_z: list[float] = field(default_factory=lambda: [-1.0, 1.0])  # rad/s
    heading: list[float] = field(default_factory=lambda: [-math.pi, math.pi])  # rad
    heading_command: bool = True  # yaw rate from a heading error instead of sampled directly
    heading_stiffness: float = 0.5
    resampling_time_s: float = 10.0
    standing_fraction: float = 0.02  # envs commanded to stand still
    turn_in_place_fraction: float = 0.0  # envs commanded a yaw rate with zero linear velocity
    turn_in_place_min_rad_s: float = 0.0  # in-place turns get |yaw rate| >= this (capped by ang_vel_z)
    small_command_threshold: float = 0.2  # |v_xy| below this is set to zero (m/s)
    base_height: list[float] | None = None  # z_ref range (m), seed 000; None: no height command


def validate(c: CommandCfg, key: str = "task.commands") -> None:
    for k in ("lin_vel_x", "lin_vel_y", "ang_vel_z"):
        check_range(f"{key}.{k}", getattr(c, k))
    check_range(f"{key}.heading", c.heading, lo_bound=-math.pi - 1e-6, hi_bound=math.pi + 1e-6)
    check_range(f"{key}.base_height", c.base_height, lo_bound=0.0)
    check_positive(f"{key}.resampling_time_s", c.resampling_time_s)
    for k in ("standing_fraction", "turn_in_place_fraction"):
        check_fraction(f"{key}.{k}", getattr(c, k))
    if c.turn_in_place_min_rad_s < 0:
        raise ConfigError(f"{key}.turn_in_place_min_rad_s", f"must be >= 0, got {c.turn_in_place_min_rad_s}")


class VelocityCommand:
    """Resampled every resampling_time_s; in heading mode the yaw rate steers to a sampled heading."""

    def __init__(self, cfg: CommandCfg, num_envs: int, gen: torch.Generator):
        self.cfg = cfg
        self.gen = gen
        self.vel = torch.zeros(num_envs, 3)  # vx, vy (m/s, base frame), yaw rate (rad/s)
        self.heading_rad = torch.zeros(num_envs)
        self.standing = torch.zeros(num_envs, dtype=torch.bool)
        self.base_height_m = torch.zeros(num_envs)  # z_ref, used when cfg.base_height is set
        self.time_left_s = torch.zeros(num_envs)

    @property
    def has_base_height(self) -> bool:
        return self.cfg.base_height is not None

    def resample(self, ids: torch.Tensor) -> None:
        n, c, g = len(ids), self.cfg, self.gen
        if n == 0:
            return
        self.vel[ids, 0] = _uniform(c.lin_vel_x, n, g)
        self.vel[ids, 1] = _uniform(c.lin_vel_y, n, g)
        self.vel[ids, 2] = _uniform(c.ang_vel_z, n, g)
        self.heading_rad[ids] = _uniform(c.heading, n, g)
        small = torch.linalg.norm(self.vel[ids, :2], dim=1) < c.small_command_threshold
        small |= torch.rand(n, generator=g) < c.turn_in_place_fraction
        self.vel[ids[small], :2] = 0.0
        if c.turn_in_place_min_rad_s > 0:
            self.vel[ids[small], 2] = self._turn_rates(int(small.sum()))
        self.standing[ids] = torch.rand(n, generator=g) < c.standing_fraction
        self.vel[ids[self.standing[ids]]] = 0.0
        if self.has_base_height:
            self.base_height_m[ids] = _uniform(c.base_height, n, g)
        self.time_left_s[ids] = c.resampling_time_s

    def _turn_rates(self, n: int) -> torch.Tensor:
        """Yaw rates for in-place turns: |w| uniform in [min, largest |ang_vel_z|] (the min capped by it), with
        a random sign where the range has both signs, then kept inside the range."""
        lo, hi = self.cfg.ang_vel_z
        top = max(abs(lo), abs(hi))
        mag = _uniform([min(self.cfg.turn_in_place_min_rad_s, top), top], n, self.gen)
        w = torch.where(torch.rand(n, generator=self.gen) < 0.5, -mag, mag)
        w = torch.where((w < lo) | (w > hi), -w, w)  # a one-sided range keeps its sign
        return torch.clamp(w, lo, hi)

    def update(self, dt: float, base_quat_w: torch.Tensor) -> None:
        """Count down, resample expired envs, and turn heading errors into yaw-rate commands."""
        self.time_left_s -= dt
        self.resample(torch.nonzero(self.time_left_s <= 0).flatten())
        if self.cfg.heading_command:
            err = lm.wrap_to_pi(self.heading_rad - lm.yaw_from_quat(base_quat_w))
            lo, hi = self.cfg.ang_vel_z
            yaw_rate = torch.clamp(self.cfg.heading_stiffness * err, lo, hi)
            self.vel[:, 2] = torch.where(self.standing, torch.zeros_like(yaw_rate), yaw_rate)

    def set(self, vel: torch.Tensor, base_height_m: torch.Tensor | None = None) -> None:
        """Fix the command (evaluation): disables resampling and heading steering until reset."""
        self.vel[:] = vel
        if base_height_m is not None:
            self.base_height_m[:] = base_height_m
        self.time_left_s[:] = float("inf")
        self.standing[:] = torch.linalg.norm(vel, dim=-1) == 0

    def metrics(self, base_lin_vel_b: torch.Tensor, base_ang_vel_b: torch.Tensor) -> dict:
        """This step's mean tracking errors over all envs, for the training log."""
        err = self.vel - torch.cat([base_lin_vel_b[:, :2], base_ang_vel_b[:, 2:]], 1)
        return {
            "Metrics/lin_vel_error_m_s": torch.linalg.norm(err[:, :2], dim=1).mean().item(),
            "Metrics/ang_vel_error_rad_s": err[:, 2].abs().mean().item(),
        }
