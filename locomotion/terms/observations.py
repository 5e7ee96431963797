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


def cpg_phase(env) -> torch.Tensor:
    """sin and cos of each leg's pattern-generator phase (task.actions.kind=cpg), (N, 2 L)."""
    phase = getattr(env.action_term, "phase", None)
    if phase is None:
        raise ValueError("observation cpg_phase needs task.actions.kind=cpg")
    return torch.cat([torch.sin(phase), torch.cos(phase)], dim=1)


def foot_contact(env) -> torch.Tensor:
    return env.state.foot_contact.float()


def foot_contact_forces(env) -> torch.Tensor:
    return env.state.foot_force_w.flatten(1)


def foot_air_time(env) -> torch.Tensor:
    return env.air_time.air_time_s


def height_scan_feet(env, rings=None) -> torch.Tensor:
    """Star pattern around each foot (4 x 52 for a quadruped), ground minus foot height (m)."""
    from locomotion.sensors.height_scan import DEFAULT_RINGS, StarScanner
    key = ("star", tuple(map(tuple, rings)) if rings else None)
    scanner = env.sensors.get(key)
    if scanner is None:
        scanner = env.sensors[key] = StarScanner(rings or DEFAULT_RINGS)
    cached = env.sensors.get(("scan",) + key)
    if cached is not None and cached[0] is env.state:  # this step's scan, already taken by another term
        return cached[1]
    h = scanner.scan(env.terrain, env.state.foot_pos_w, env.state.base_quat_w)
    env.sensors[("scan",) + key] = (env.state, h)
    return h


def height_scan_feet_noisy(env, rings=None, gaussian_std_m: float = 0.02, foot_offset_std_m: float = 0.03,
                           outlier_prob: float = 0.02, outlier_m: float = 0.3, missing_prob: float = 0.05,
                           fill_m: float = 0.0) -> torch.Tensor:
    """The star scan through a real elevation map's noise (sensors/height_noise.py): what the student sees."""
    from locomotion.sensors.height_noise import HeightNoise
    clean = height_scan_feet(env, rings)
    key = ("height_noise", gaussian_std_m, foot_offset_std_m, outlier_prob, outlier_m, missing_prob, fill_m)
    noise = env.sensors.get(key)
    if noise is None:
        noise = env.sensors[key] = HeightNoise(env.num_envs, env.info.num_legs, env.gen, gaussian_std_m,
                                               foot_offset_std_m, outlier_prob, outlier_m, missing_prob, fill_m)
    return noise.apply(clean)


def height_scan_base(env, size_x_m: float = 1.6, size_y_m: float = 1.0, nx: int = 17, ny: int = 11) -> torch.Tensor:
    """Grid under the base (legged_gym's 17 x 11 over 1.6 x 1.0 m), ground minus base height (m)."""
    from locomotion.sensors.height_scan import GridScanner
    key = ("grid", size_x_m, size_y_m, nx, ny)
    scanner = env.sensors.get(key)
    if scanner is None:
        scanner = env.sensors[key] = GridScanner(size_x_m, size_y_m, nx, ny)
    return scanner.scan(env.terrain, env.state.base_pos_w, env.state.base_quat_w)


def foot_normals(env) -> torch.Tensor:
    """Terrain normals under each foot (privileged), (N, 3 L)."""
    if env.terrain is None:
        return torch.tensor([0.0, 0.0, 1.0]).repeat(env.num_envs, env.info.num_legs)
    xy = env.state.foot_pos_w[..., :2].numpy()
    return torch.from_numpy(env.terrain.normal_at(xy[..., 0], xy[..., 1])).float().flatten(1)


def leg_contact(env) -> torch.Tensor:
    """Contacts of the robot's penalized bodies, thighs then shanks for Go1 (privileged)."""
    return env.state.penalized_contact.float()


def joint_pos_rel_history(env, length: int = 3) -> torch.Tensor:
    """The last `length` joint-position residuals (seed 004: 3 x 12), newest first."""
    return env.history.get("joint_pos_rel", length)


def joint_vel_history(env, length: int = 2) -> torch.Tensor:
    return env.history.get("joint_vel", length)


def action_history(env, length: int = 2) -> torch.Tensor:
    return env.history.get("action", length)


def randomized_params(env) -> torch.Tensor:
    """The physical parameters domain randomization drew for each env (privileged), nominal when off."""
    from locomotion.terms.randomization import PARAM_NAMES
    if env.randomization is None:
        out = torch.zeros(env.num_envs, len(PARAM_NAMES))
        out[:, [1, 6, 7]] = 1.0
        out[:, 0] = float(env.model.geom_friction[:, 0].max())
        return out
    return env.randomization.params


TERMS = {f.__name__: f for f in (
    joint_pos_rel_history, joint_vel_history, action_history, randomized_params,
    height_scan_feet, height_scan_feet_noisy, height_scan_base, foot_normals, leg_contact,
    base_lin_vel, base_ang_vel, projected_gravity, roll_pitch, base_height, velocity_command,
    base_height_command, joint_pos, joint_pos_rel, joint_vel, last_action, cpg_phase, foot_contact,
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
