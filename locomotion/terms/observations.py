"""Observation terms: func(env, **params) -> (N, k) float32. Groups concatenate them (see ObservationManager)."""
from __future__ import annotations

import torch

from locomotion import math as lm


def base_lin_vel(env) -> torch.Tensor:
    return env.state.base_lin_vel_b


def base_ang_vel(env) -> torch.Tensor:
    return env.state.base_ang_vel_b


def projected_gravity(env) -> torch.Tensor:
    return env.state.projected_gravity_b


def roll_pitch(env) -> torch.Tensor:
    return lm.roll_pitch_from_quat(env.state.base_quat_w)


def base_height(env) -> torch.Tensor:
    return env.base_height_m().unsqueeze(-1)


def velocity_command(env) -> torch.Tensor:
    return env.command.vel


def base_height_command(env) -> torch.Tensor:
    return env.command.base_height_m.unsqueeze(-1)


def joint_pos(env) -> torch.Tensor:
    """Absolute joint positions (rad), as seed 000 observes them."""
    return env.state.joint_pos


def joint_pos_rel(env) -> torch.Tensor:
    """Joint positions minus the homing pose (rad)."""
    return env.state.joint_pos - env.action_term.default


def joint_vel(env) -> torch.Tensor:
    return env.state.joint_vel


def last_action(env) -> torch.Tensor:
    return env.action_term.action


def foot_contact(env) -> torch.Tensor:
    return env.state.foot_contact.float()


def foot_contact_forces(env) -> torch.Tensor:
    return env.state.foot_force_w.flatten(1)


def foot_air_time(env) -> torch.Tensor:
    return env.air_time.air_time_s


TERMS = {f.__name__: f for f in (
    base_lin_vel, base_ang_vel, projected_gravity, roll_pitch, base_height, velocity_command,
    base_height_command, joint_pos, joint_pos_rel, joint_vel, last_action, foot_contact,
    foot_contact_forces, foot_air_time)}


class ObservationManager:
    """Builds each group as clip(concat_k(term_k) + noise) * scale, float32 and finite.

    Noise amplitudes, clip bounds and scales are per-column vectors, so a group costs one
    random draw however many terms it has."""

    def __init__(self, groups_cfg, gen: torch.Generator):
        self.gen = gen
        self.groups_cfg = groups_cfg
        self.groups = {}  # name -> (terms, noise, lo, hi, scale); the vectors are built on first compute
        self.noise_enabled = True

    def _build(self, env):
        for gname, g in self.groups_cfg.items():
            terms, noise, lo, hi, scale = [], [], [], [], []
            for tname, t in g.terms.items():
                func, params = TERMS[t.func or tname], dict(t.params)
                k = func(env, **params).shape[-1]
                terms.append((tname, func, params, k))
                noise += [float(t.noise) if g.enable_noise else 0.0] * k
                c = float("inf") if t.clip is None else float(t.clip)
                lo += [-c] * k
                hi += [c] * k
                scale += [float(t.scale)] * k
            vec = lambda x: torch.tensor(x, dtype=torch.float32)
            self.groups[gname] = (terms, vec(noise), vec(lo), vec(hi), vec(scale))

    def compute(self, env) -> dict:
        if not self.groups:
            self._build(env)
        out = {}
        for gname, (terms, noise, lo, hi, scale) in self.groups.items():
            x = torch.cat([func(env, **params).float() for _, func, params, _ in terms], dim=-1)
            if self.noise_enabled and bool(noise.any()):
                x = x + noise * (2 * torch.rand(x.shape, generator=self.gen) - 1)
            x = torch.minimum(torch.maximum(x, lo), hi) * scale
            out[gname] = torch.nan_to_num(x, nan=0.0, posinf=0.0, neginf=0.0)
        return out

    def term_slices(self, group: str) -> dict:
        """name -> slice of the group's columns (for tests, export and replay)."""
        out, i = {}, 0
        for name, _, _, k in self.groups[group][0]:
            out[name] = slice(i, i + k)
            i += k
        return out
