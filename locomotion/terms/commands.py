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
    sidestep_fraction: float = 0.0  # envs commanded a lateral velocity only (vx, yaw rate 0 where the ranges allow)
    sidestep_min_m_s: float = 0.0  # sidesteps get |vy| >= this (capped by lin_vel_y)
    small_command_threshold: float = 0.2  # |v_xy| below this is set to zero (m/s)
    base_height: list[float] | None = None  # z_ref range (m), seed 000; None: no height command
    # direction bits (seed 003): the command is one of these directions at direction_speed_m_s in the episode's
    # frame (the robot's heading when the episode starts: seed 003's world axes), no yaw rate; None: velocities
    directions: list[str] | None = None  # a subset of DIRECTIONS, the bits c0-c3 in DIRECTIONS' order
    direction_speed_m_s: float = 0.3
    direction_change_prob: float = 0.0  # per policy step, a new direction (seed 003: 0.01)


DIRECTIONS = ("forward", "backward", "left", "right")  # bits c0-c3; base-frame unit vectors below
_DIRECTION_B = torch.tensor([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])


def validate(c: CommandCfg, key: str = "task.commands") -> None:
    for k in ("lin_vel_x", "lin_vel_y", "ang_vel_z"):
        check_range(f"{key}.{k}", getattr(c, k))
    check_range(f"{key}.heading", c.heading, lo_bound=-math.pi - 1e-6, hi_bound=math.pi + 1e-6)
    check_range(f"{key}.base_height", c.base_height, lo_bound=0.0)
    check_positive(f"{key}.resampling_time_s", c.resampling_time_s)
    for k in ("standing_fraction", "turn_in_place_fraction", "sidestep_fraction"):
        check_fraction(f"{key}.{k}", getattr(c, k))
    for k in ("turn_in_place_min_rad_s", "sidestep_min_m_s"):
        if getattr(c, k) < 0:
            raise ConfigError(f"{key}.{k}", f"must be >= 0, got {getattr(c, k)}")
    if c.directions is not None:
        bad = [d for d in c.directions if d not in DIRECTIONS]
        if bad or not c.directions or len(set(c.directions)) != len(c.directions):
            raise ConfigError(
                f"{key}.directions", f"needs distinct names from {', '.join(DIRECTIONS)}; got {list(c.directions)}"
            )
        check_positive(f"{key}.direction_speed_m_s", c.direction_speed_m_s)
        check_fraction(f"{key}.direction_change_prob", c.direction_change_prob)


def _signed_magnitudes(rng: list[float], min_abs: float, n: int, *, gen: torch.Generator) -> torch.Tensor:
    """n values with |v| uniform in [min_abs, largest |rng|] (min_abs capped by it) and a random sign where rng
    has both signs, then kept inside rng (a one-sided range keeps its sign): in-place turns and sidesteps."""
    lo, hi = rng
    top = max(abs(lo), abs(hi))
    mag = _uniform([min(min_abs, top), top], n, gen)
    v = torch.where(torch.rand(n, generator=gen) < 0.5, -mag, mag)
    v = torch.where((v < lo) | (v > hi), -v, v)
    return torch.clamp(v, lo, hi)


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
        # direction bits: index into DIRECTIONS (-1: none), the episode frame's yaw (the heading at its start), the
        # direction in the world (unit xy), and the envs whose frame is taken from their heading at the next update
        self.direction_index = torch.full((num_envs,), -1, dtype=torch.long)
        self.frame_yaw_rad = torch.zeros(num_envs)
        self.direction_w = torch.zeros(num_envs, 2)
        self._aim = torch.zeros(num_envs, dtype=torch.bool)
        self._choices = None if cfg.directions is None else torch.tensor([DIRECTIONS.index(d) for d in cfg.directions])

    @property
    def has_directions(self) -> bool:
        return self._choices is not None

    def _draw_directions(self, ids: torch.Tensor) -> None:
        assert self._choices is not None
        pick = torch.randint(len(self._choices), (len(ids),), generator=self.gen)
        self.direction_index[ids] = self._choices[pick]
        self.vel[ids, :2] = self.cfg.direction_speed_m_s * _DIRECTION_B[self.direction_index[ids]]
        self.vel[ids, 2] = 0.0
        self._aim_in_frame(ids)

    def _aim_in_frame(self, ids: torch.Tensor) -> None:
        """direction_w of envs ids: their direction's base-frame unit vector in their episode frame."""
        d = _DIRECTION_B[self.direction_index[ids]]
        c, s = torch.cos(self.frame_yaw_rad[ids]), torch.sin(self.frame_yaw_rad[ids])
        self.direction_w[ids] = torch.stack([c * d[:, 0] - s * d[:, 1], s * d[:, 0] + c * d[:, 1]], 1)

    def start(self, ids: torch.Tensor) -> None:
        """Envs ids begin an episode: new commands; a direction command takes the episode's frame from the
        heading at the next update."""
        self.resample(ids)
        if self.has_directions:
            self._aim[ids] = True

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
            self.vel[ids[small], 2] = _signed_magnitudes(
                c.ang_vel_z, c.turn_in_place_min_rad_s, int(small.sum()), gen=g
            )
        if c.sidestep_fraction > 0:  # (no draw otherwise: seeded runs without sidesteps stay as they were)
            side = ids[(torch.rand(n, generator=g) < c.sidestep_fraction) & ~small]
            self.vel[side, 0] = min(max(0.0, c.lin_vel_x[0]), c.lin_vel_x[1])  # 0, or the nearest the range allows
            self.vel[side, 2] = min(max(0.0, c.ang_vel_z[0]), c.ang_vel_z[1])
            self.vel[side, 1] = _signed_magnitudes(c.lin_vel_y, c.sidestep_min_m_s, len(side), gen=g)
        self.standing[ids] = torch.rand(n, generator=g) < c.standing_fraction
        self.vel[ids[self.standing[ids]]] = 0.0
        if self.has_base_height:
            self.base_height_m[ids] = _uniform(c.base_height, n, g)
        self.time_left_s[ids] = c.resampling_time_s
        if self.has_directions:
            self.standing[ids] = False
            self._draw_directions(ids)

    def update(self, dt: float, base_quat_w: torch.Tensor) -> None:
        """Count down, resample expired envs, and turn heading errors into yaw-rate commands."""
        self.time_left_s -= dt
        self.resample(torch.nonzero(self.time_left_s <= 0).flatten())
        if self.has_directions:
            change = torch.rand(len(self.vel), generator=self.gen) < self.cfg.direction_change_prob
            if change.any():
                self._draw_directions(torch.nonzero(change).flatten())
            if self._aim.any():  # a new episode's frame: the heading it starts with
                ids = torch.nonzero(self._aim).flatten()
                self.frame_yaw_rad[ids] = lm.yaw_from_quat(base_quat_w[ids])
                self._aim[ids] = False
                self._aim_in_frame(ids)
            return
        if self.cfg.heading_command:
            err = lm.wrap_to_pi(self.heading_rad - lm.yaw_from_quat(base_quat_w))
            lo, hi = self.cfg.ang_vel_z
            yaw_rate = torch.clamp(self.cfg.heading_stiffness * err, lo, hi)
            self.vel[:, 2] = torch.where(self.standing, torch.zeros_like(yaw_rate), yaw_rate)

    def set_directions(self, index: torch.Tensor, frame_yaw_rad: torch.Tensor) -> None:
        """Fix each env's direction (an index into DIRECTIONS) in the frame of yaw frame_yaw_rad (evaluation):
        no resampling until reset."""
        self.direction_index[:] = index
        self.vel[:, :2] = self.cfg.direction_speed_m_s * _DIRECTION_B[index]
        self.vel[:, 2] = 0.0
        self.time_left_s[:] = float("inf")
        self.standing[:] = False
        self.frame_yaw_rad[:] = frame_yaw_rad
        self._aim[:] = False
        self._aim_in_frame(torch.arange(len(index)))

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
