"""Termination terms: func(env, **params) -> (N,) bool."""
from __future__ import annotations

import math

import torch

from locomotion import math as lm


def time_out(env) -> torch.Tensor:
    return env.episode_length_buf >= env.max_episode_length


def bad_orientation(env, max_roll_rad: float = math.radians(23), max_pitch_rad: float = math.radians(30)) -> torch.Tensor:
    """|roll| or |pitch| past its limit (seed 001 section 3.4: 23 and 30 degrees)."""
    rp = lm.roll_pitch_from_quat(env.state.base_quat_w)
    return (rp[:, 0].abs() > max_roll_rad) | (rp[:, 1].abs() > max_pitch_rad)


def base_too_low(env, min_height_m: float = 0.15) -> torch.Tensor:
    """Base below min_height_m above the ground under it (seed 000 z_min)."""
    return env.base_height_m() < min_height_m


def illegal_contact(env) -> torch.Tensor:
    """Any termination body (trunk, hips) touching the ground."""
    return env.state.termination_contact.any(dim=1)


def out_of_terrain(env) -> torch.Tensor:
    """Base within curriculum.out_of_terrain_margin_m of the terrain grid's edge (never on a plane)."""
    if env.terrain is None:
        return torch.zeros(env.num_envs, dtype=torch.bool)
    m = float(env.cfg.curriculum.out_of_terrain_margin_m)
    x0, y0 = env.terrain.x0, env.terrain.y0
    sx, sy = (float(v) for v in env.terrain.size_m)
    xy = env.state.base_pos_w[:, :2]
    return (xy[:, 0] < x0 + m) | (xy[:, 0] > x0 + sx - m) | (xy[:, 1] < y0 + m) | (xy[:, 1] > y0 + sy - m)


TERMS = {f.__name__: f for f in (time_out, bad_orientation, base_too_low, illegal_contact, out_of_terrain)}
