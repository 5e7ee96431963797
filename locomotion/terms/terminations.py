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


TERMS = {f.__name__: f for f in (time_out, bad_orientation, base_too_low, illegal_contact)}
