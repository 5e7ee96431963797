"""Termination terms: f(env, **params) -> (N,) bool, and the manager that splits them into terminations
and time-outs."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import torch

from locomotion import math as lm
from locomotion.sensors.odometry import StepDisplacement
from locomotion.terms import registry
from locomotion.terms.manager import TermManager


@dataclass
class TerminationTermCfg:
    func: str = ""  # empty: the term's name; a TERMS name or a dotted path (terms/registry.py)
    time_out: bool = False  # a time-out: PPO bootstraps instead of treating it as terminal
    params: dict[str, Any] = field(default_factory=dict)


def validate(terminations: dict[str, TerminationTermCfg], key: str = "task.terminations") -> None:
    registry.check_terms(key, terminations, TERMS)


def time_out(env) -> torch.Tensor:
    return env.episode_length_buf >= env.max_episode_length


def bad_orientation(
    env, max_roll_rad: float = math.radians(23), max_pitch_rad: float = math.radians(30)
) -> torch.Tensor:
    """|roll| or |pitch| past its limit (seed 001 section 3.4: 23 and 30 degrees)."""
    rp = lm.roll_pitch_from_quat(env.state.base_quat_w)
    return (rp[:, 0].abs() > max_roll_rad) | (rp[:, 1].abs() > max_pitch_rad)


def base_too_low(env, min_height_m: float = 0.15) -> torch.Tensor:
    """Base below min_height_m above the ground under it (seed 000 z_min)."""
    return env.base_height_m() < min_height_m


def base_too_high(env, max_height_m: float = 0.6) -> torch.Tensor:
    """Base above max_height_m over the ground under it (seed 002's PPO: a robot that has "elevated")."""
    return env.base_height_m() > max_height_m


def illegal_contact(env) -> torch.Tensor:
    """Any termination body (trunk, hips) touching the ground."""
    return env.state.termination_contact.any(dim=1)


def out_of_terrain(env) -> torch.Tensor:
    """Base within curriculum.out_of_terrain_margin_m of the terrain grid's edge (never on a plane)."""
    if env.terrain is None:
        return torch.zeros(env.num_envs, dtype=torch.bool)
    m = env.cfg.curriculum.out_of_terrain_margin_m
    x0, y0 = env.terrain.x0, env.terrain.y0
    sx, sy = (float(v) for v in env.terrain.size_m)
    xy = env.state.base_pos_w[:, :2]
    return (xy[:, 0] < x0 + m) | (xy[:, 0] > x0 + sx - m) | (xy[:, 1] < y0 + m) | (xy[:, 1] > y0 + sy - m)


def goal_reached(env) -> torch.Tensor:
    """The base reached its goal (task.goal.end_on_reach); configure it as a time-out: a success."""
    if env.goal is None:
        raise ValueError("termination goal_reached needs task.goal")
    return env.goal.reached


class death_wall:  # noqa: N801  (a term's name is its config key)
    """Seed 003's "death wall": a wall start_gap_m behind the robot advances at speed_m_s along the commanded
    direction (task.commands.directions); the episode ends when it catches the robot. It keeps its distance
    behind the robot when the direction changes (it is re-aimed, not moved)."""

    def __init__(self, env, start_gap_m: float = 1.0, speed_m_s: float = 0.1):
        if start_gap_m <= 0 or speed_m_s < 0:
            raise ValueError(f"death_wall needs start_gap_m > 0 and speed_m_s >= 0, got {start_gap_m}, {speed_m_s}")
        if not env.command.has_directions:
            raise ValueError("death_wall needs task.commands.directions")
        self.start_gap_m, self.speed_m_s = float(start_gap_m), float(speed_m_s)
        self.gap_m = torch.full((env.num_envs,), self.start_gap_m)  # robot minus wall, along the direction
        self.odometry = StepDisplacement(env)

    def __call__(self, env) -> torch.Tensor:
        moved = self.odometry.displacement(env)
        self.gap_m += (moved * env.command.direction_w).sum(1) - self.speed_m_s * env.step_dt
        return self.gap_m <= 0.0

    def reset(self, ids: torch.Tensor) -> None:
        self.gap_m[ids] = self.start_gap_m
        self.odometry.reset(ids)


TERMS = {
    f.__name__: f
    for f in (
        time_out,
        bad_orientation,
        base_too_low,
        base_too_high,
        illegal_contact,
        out_of_terrain,
        goal_reached,
        death_wall,
    )
}


class TerminationManager(TermManager):
    """Evaluates every termination term once per step; a faulted env ends as a time-out (nothing the
    policy did, nothing to learn from). Keeps this step's hits for the per-term log."""

    def __init__(self, terminations_cfg: dict[str, TerminationTermCfg], env):
        super().__init__(TERMS, "task.terminations")
        self.terms = []
        for name, c in terminations_cfg.items():
            call, params = self.build_term(env, name, c)
            self.terms.append((name, call, c.time_out, params))
        self.hits = torch.zeros(len(self.terms), env.num_envs, dtype=torch.bool)

    def compute(self, env, fault: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(terminated, time_outs), each (N,) bool."""
        self.update(env)
        terminated = torch.zeros(env.num_envs, dtype=torch.bool)
        time_outs = torch.zeros(env.num_envs, dtype=torch.bool)
        hits = []
        for _, func, is_time_out, params in self.terms:
            hit = func(env, **params)
            hits.append(hit)
            if is_time_out:
                time_outs |= hit
            else:
                terminated |= hit
        self.hits = torch.stack(hits) if hits else self.hits
        return terminated & ~fault, time_outs | fault

    def log(self, ids: torch.Tensor) -> dict:
        """Fraction of the ending episodes (ids) that each term ended."""
        if not len(ids):
            return {}
        ended = self.hits[:, ids].float().mean(1).tolist()
        return {f"Episode_Termination/{name}": frac for (name, *_), frac in zip(self.terms, ended, strict=True)}
