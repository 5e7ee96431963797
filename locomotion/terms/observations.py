"""Observation terms: f(env, **params) -> (N, k) float32, or classes for the stateful ones (histories,
height scans). Groups concatenate them (see ObservationManager).

Long: every observation term and the manager that assembles the groups, as rewards.py and
terminations.py hold theirs: a term's name in a YAML file is a name in this one file.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import torch

from locomotion import math as lm
from locomotion.ground import ground_normal_w
from locomotion.errors import ConfigError, check_positive
from locomotion.sensors.height_noise import HeightNoise
from locomotion.sensors.height_scan import DEFAULT_RINGS, GridScanner, StarScanner
from locomotion.terms import registry
from locomotion.terms.randomization import PARAM_NAMES


@dataclass
class ObsTermCfg:
    func: str = ""  # empty: the term's name; a TERMS name or module.path:name (terms/registry.py)
    scale: float = 1.0
    noise: float = 0.0  # uniform noise amplitude, in the term's unit, applied before scaling
    clip: float | None = None
    params: dict[str, Any] = field(default_factory=dict)


@dataclass
class ObsGroupCfg:
    enable_noise: bool = True
    terms: dict[str, ObsTermCfg] = field(default_factory=dict)


def group_layout(group) -> list:
    """What fixes a group's columns: term names, functions, params, scales and clips (not noise)."""
    from omegaconf import OmegaConf

    g = OmegaConf.to_container(group, resolve=True) if OmegaConf.is_config(group) else group
    g = vars(g) if not isinstance(g, dict) else g
    terms = {n: (t if isinstance(t, dict) else vars(t)) for n, t in g["terms"].items()}
    return [
        (name, t.get("func") or name, t.get("params") or {}, float(t.get("scale", 1.0)), t.get("clip"))
        for name, t in terms.items()
    ]


def check_same_layout(key: str, mine, theirs, *, whose: str, allow_added: bool = False) -> None:
    """Group `mine` (at key) must give a network exactly the columns of group `theirs` (a checkpoint's);
    allow_added: or those and terms of its own (init_from: they start at zero weight, learn/widen.py)."""
    a_all, b_all = group_layout(mine), group_layout(theirs)
    if allow_added:
        a_all = [a for a in a_all if a[0] in {b[0] for b in b_all}]
    if a_all == b_all:
        return
    for i, (a, b) in enumerate(zip(a_all, b_all, strict=False)):  # a length mismatch is reported below
        if a != b:
            raise ConfigError(
                f"{key}.terms.{a[0]}",
                f"term {i} differs from {whose} observation {b[0]!r} (func, params, scale, clip {b[1:]} vs {a[1:]})",
            )
    longer, n = ("config", len(a_all)) if len(a_all) > len(b_all) else (whose.removeprefix("the "), len(b_all))
    raise ConfigError(
        f"{key}.terms",
        f"{len(a_all)} terms, {whose} group has {len(b_all)} "
        f"(first unmatched in the {longer}: term {min(len(a_all), len(b_all))} of {n})",
    )


def validate(groups: dict[str, ObsGroupCfg], key: str = "task.observations", required=("policy",)) -> None:
    for g in required:
        if g not in groups:
            raise ConfigError(key, f"needs a {g!r} group; has {', '.join(groups) or 'none'}")
    for group, g in groups.items():
        if not g.terms:
            raise ConfigError(f"{key}.{group}.terms", "is empty")
        registry.check_terms(f"{key}.{group}.terms", g.terms, TERMS)
        for name, term in g.terms.items():
            check_positive(f"{key}.{group}.terms.{name}.noise", term.noise, allow_zero=True)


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


def base_quat(env) -> torch.Tensor:
    """The base's orientation quaternion (w, x, y, z), world frame, w >= 0 (seed 001's observation)."""
    q = env.state.base_quat_w
    return torch.where(q[:, :1] < 0, -q, q)


class foot_pos_leg:  # noqa: N801  (a term's name is its config key)
    """Each foot's position in its leg frame (m): base axes, origin at the leg's thigh joint, the frame of
    task-space actions (seed 001's observed foot positions), legs in the robot's order."""

    def __init__(self, env):
        from locomotion.kinematics import LegKinematics

        self.hip_pos_b = LegKinematics(env.model, env.info).hip_pos_b  # (L, 3)

    def __call__(self, env) -> torch.Tensor:
        s = env.state
        n, legs = s.foot_pos_w.shape[:2]
        rel_w = (s.foot_pos_w - s.base_pos_w[:, None]).reshape(-1, 3)
        q = s.base_quat_w.repeat_interleave(legs, 0)
        return (lm.quat_rotate_inverse(q, rel_w).view(n, legs, 3) - self.hip_pos_b).flatten(1)


def velocity_command(env) -> torch.Tensor:
    return env.command.vel


def direction_bits(env) -> torch.Tensor:
    """Seed 003's control bits c0-c3 (forward, backward, left, right), one hot (task.commands.directions)."""
    if not env.command.has_directions:
        raise ValueError("observation direction_bits needs task.commands.directions")
    return torch.nn.functional.one_hot(env.command.direction_index.clamp(min=0), 4).float()


def yaw_in_episode_frame(env) -> torch.Tensor:
    """The base's yaw against the direction commands' episode frame (rad): seed 003's yaw (its world x axis)."""
    return lm.yaw_in_frame(env.state.base_quat_w, env.command.frame_yaw_rad).unsqueeze(-1)


def _goal(env):
    if env.goal is None:
        raise ValueError("goal observations need task.goal")
    return env.goal


def goal_position_b(env) -> torch.Tensor:
    """The goal in the base's yaw frame (m): x ahead, y to the left (seed 002's distance to the goal, as a vector)."""
    return _goal(env).to_goal_b(env.state.base_pos_w, env.state.base_quat_w)


def goal_distance(env) -> torch.Tensor:
    return torch.linalg.norm(goal_position_b(env), dim=1, keepdim=True)


def episode_time_left(env) -> torch.Tensor:
    """Seconds until the episode's time-out (a timed goal task)."""
    return ((env.max_episode_length - env.episode_length_buf) * env.step_dt).float().unsqueeze(-1)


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


class height_scan_feet:  # noqa: N801  (a term's name is its config key)
    """Star pattern around each foot (4 x 52 for a quadruped), ground minus foot height (m). One instance
    serves every group that names it with the same params, and scans once per step."""

    def __init__(self, env, rings=None):
        self.scanner = StarScanner(rings or DEFAULT_RINGS)
        self._last: tuple[object, torch.Tensor | None] = (None, None)  # (the EnvState scanned, its heights)

    def __call__(self, env) -> torch.Tensor:
        state, heights = self._last
        if state is not env.state or heights is None:
            heights = self.scanner.scan(env.terrain, env.state.foot_pos_w, env.state.base_quat_w)
            self._last = (env.state, heights)
        return heights


class height_scan_feet_noisy:  # noqa: N801
    """The star scan through a real elevation map's noise (sensors/height_noise.py): what the student sees.
    Its per-foot offsets are redrawn when an episode starts."""

    def __init__(
        self,
        env,
        *,
        rings=None,
        gaussian_std_m: float = 0.02,
        foot_offset_std_m: float = 0.03,
        outlier_prob: float = 0.02,
        outlier_m: float = 0.3,
        missing_prob: float = 0.05,
        fill_m: float = 0.0,
    ):
        self.clean = env.obs_manager.instance(height_scan_feet, {} if rings is None else {"rings": rings})
        self.noise = HeightNoise(
            env.num_envs,
            env.info.num_legs,
            env.gen,
            gaussian_std_m=gaussian_std_m,
            foot_offset_std_m=foot_offset_std_m,
            outlier_prob=outlier_prob,
            outlier_m=outlier_m,
            missing_prob=missing_prob,
            fill_m=fill_m,
        )

    def __call__(self, env) -> torch.Tensor:
        return self.noise.apply(self.clean(env))

    def reset(self, ids: torch.Tensor) -> None:
        self.noise.reset(ids)


class height_scan_base:  # noqa: N801
    """Grid under the base (legged_gym's 17 x 11 over 1.6 x 1.0 m), ground minus base height (m)."""

    def __init__(self, env, *, size_x_m: float = 1.6, size_y_m: float = 1.0, nx: int = 17, ny: int = 11):
        self.scanner = GridScanner(size_x_m=size_x_m, size_y_m=size_y_m, nx=nx, ny=ny)

    def __call__(self, env) -> torch.Tensor:
        return self.scanner.scan(env.terrain, env.state.base_pos_w, env.state.base_quat_w)


def foot_normals(env) -> torch.Tensor:
    """Terrain normals under each foot (privileged), (N, 3 L)."""
    return ground_normal_w(env.terrain, env.state.foot_pos_w[..., :2]).flatten(1)


def leg_contact(env) -> torch.Tensor:
    """Contacts of the robot's penalized bodies, thighs then shanks for Go1 (privileged)."""
    return env.state.penalized_contact.float()


class _History:
    """The last `length` values of one per-step quantity, newest first (seed 004 Table 4.1: 3 x 12 joint
    positions, 2 x 12 velocities and actions). An env that starts an episode has a history of its first
    state; `update` runs once per step, after the resets."""

    MAX_LEN = 50  # RMA's adaptation module reads 0.5-1 s of history (learn/rma.py)

    def __init__(self, env, length: int = 3):
        if not 1 <= length <= self.MAX_LEN:
            raise ValueError(f"history length must be in [1, {self.MAX_LEN}], got {length}")
        self.length = length
        self.buffer = self.current(env).unsqueeze(1).repeat(1, length, 1)

    def current(self, env) -> torch.Tensor:
        raise NotImplementedError

    def update(self, env, reset_ids: torch.Tensor) -> None:
        cur = self.current(env)
        self.buffer[:] = torch.cat([cur.unsqueeze(1), self.buffer[:, :-1]], dim=1)
        if len(reset_ids):
            self.buffer[reset_ids] = cur[reset_ids].unsqueeze(1)

    def fill(self, env, ids: torch.Tensor) -> None:
        """Envs ids start over: their whole history is their current value; the others' stay as they are."""
        self.buffer[ids] = self.current(env)[ids].unsqueeze(1)

    def __call__(self, env) -> torch.Tensor:
        """(N, length * D): steps t, t-1, ..., newest first."""
        return self.buffer.flatten(1)


class joint_pos_rel_history(_History):  # noqa: N801
    """The last `length` joint-position residuals (seed 004: 3 x 12), newest first."""

    def current(self, env) -> torch.Tensor:
        return env.state.joint_pos - env.action_term.default


class joint_vel_history(_History):  # noqa: N801
    def __init__(self, env, length: int = 2):
        super().__init__(env, length)

    def current(self, env) -> torch.Tensor:
        return env.state.joint_vel


class action_history(_History):  # noqa: N801
    def __init__(self, env, length: int = 2):
        super().__init__(env, length)

    def current(self, env) -> torch.Tensor:
        return env.action_term.action


class base_ang_vel_history(_History):  # noqa: N801
    def current(self, env) -> torch.Tensor:
        return env.state.base_ang_vel_b


class projected_gravity_history(_History):  # noqa: N801
    def current(self, env) -> torch.Tensor:
        return env.state.projected_gravity_b


def randomized_params(env) -> torch.Tensor:
    """The physical parameters domain randomization drew for each env (privileged), nominal when off."""
    if env.randomization is None:
        out = torch.zeros(env.num_envs, len(PARAM_NAMES))
        out[:, [1, 6, 7]] = 1.0
        out[:, 0] = float(env.model.geom_friction[:, 0].max())
        return out
    return env.randomization.params


def payload_params(env) -> torch.Tensor:
    """The payload on the base (privileged): mass (kg), diagonal inertia (kg m^2), position in the base frame (m)."""
    if env.randomization is None or env.cfg.randomization.payload_mass_kg is None:
        return torch.zeros(env.num_envs, 7)
    return env.randomization.payload


class payload_estimate:  # noqa: N801  (a term's name is its config key)
    """The payload's mass and diagonal inertia as a robot would estimate them (seed 004 section 6.2): each value
    times (1 + noise_fraction U(-1, 1)), the error drawn once per episode (an estimate is biased, not jittery)."""

    def __init__(self, env, noise_fraction: float = 0.1):
        if not 0 <= noise_fraction < 1:
            raise ValueError(f"noise_fraction must be in [0, 1), got {noise_fraction}")
        self.noise_fraction, self.gen = float(noise_fraction), env.gen
        self.error = torch.ones(env.num_envs, 4)
        self.reset(torch.arange(env.num_envs))  # built at the first observation, after the first episodes began

    def __call__(self, env) -> torch.Tensor:
        return payload_params(env)[:, :4] * self.error

    def reset(self, ids: torch.Tensor) -> None:
        self.error[ids] = 1 + self.noise_fraction * (2 * torch.rand(len(ids), 4, generator=self.gen) - 1)


TERMS = {
    f.__name__: f
    for f in (
        joint_pos_rel_history,
        joint_vel_history,
        action_history,
        base_ang_vel_history,
        projected_gravity_history,
        randomized_params,
        payload_params,
        payload_estimate,
        height_scan_feet,
        height_scan_feet_noisy,
        height_scan_base,
        foot_pos_leg,
        foot_normals,
        leg_contact,
        base_lin_vel,
        base_ang_vel,
        projected_gravity,
        roll_pitch,
        base_height,
        base_quat,
        velocity_command,
        direction_bits,
        yaw_in_episode_frame,
        goal_position_b,
        goal_distance,
        episode_time_left,
        base_height_command,
        joint_pos,
        joint_pos_rel,
        joint_vel,
        last_action,
        cpg_phase,
        foot_contact,
        foot_contact_forces,
        foot_air_time,
    )
}


class ObservationManager:
    """Builds each group as clip(concat_k(term_k) + noise) * scale, float32 and finite.

    Noise amplitudes, clip bounds and scales are per-column vectors, so a group costs one random draw
    however many terms it has. Class terms are built on the first compute (their shapes need a state),
    one instance per (term, params) shared by every group that names it, and reset by the manager."""

    def __init__(self, groups_cfg: dict[str, ObsGroupCfg], gen: torch.Generator):
        self.gen = gen
        self.groups_cfg = groups_cfg
        self.groups = {}  # name -> (terms, noise, lo, hi, scale); the vectors are built on first compute
        self._bias: dict = {}  # name -> [(columns, bias function)]
        self.instances = {}  # (term, params) -> the class term's one instance
        self._updating, self._resetting = [], []  # the instances with update / reset, found once at build
        self.noise_enabled = True
        # term function name -> () -> (N, k) per-episode sensor bias (the IMU's: DomainRandomization.imu_bias),
        # added with the noise to the groups that enable noise; set by the env before the first compute
        self.sensor_bias: dict = {}
        self._env = None

    def instance(self, func, params: dict):
        """The shared instance of class term func with params (built on first request)."""
        key = (func, repr(sorted(params.items())))
        if key not in self.instances:
            self.instances[key] = func(self._env, **params)
        return self.instances[key]

    def _build(self, env) -> None:
        self._env = env
        for gname, g in self.groups_cfg.items():
            terms, noise, lo, hi, scale = [], [], [], [], []
            for tname, t in g.terms.items():
                func = registry.resolve(TERMS, t.func or tname, f"task.observations.{gname}.terms.{tname}")
                params = dict(t.params)
                if isinstance(func, type):
                    func, params = self.instance(func, params), {}
                k = func(env, **params).shape[-1]
                terms.append((tname, func, params, k))
                noise += [t.noise if g.enable_noise else 0.0] * k
                c = float("inf") if t.clip is None else t.clip
                lo += [-c] * k
                hi += [c] * k
                scale += [t.scale] * k
            vec = lambda x: torch.tensor(x, dtype=torch.float32)
            self.groups[gname] = (terms, vec(noise), vec(lo), vec(hi), vec(scale))
            self._bias[gname] = self._bias_slices(g, terms)
        self._updating = [t for t in self.instances.values() if hasattr(t, "update")]
        self._resetting = [t for t in self.instances.values() if hasattr(t, "reset")]

    def _bias_slices(self, g, terms) -> list:
        """(columns, bias function) of the group's terms that carry a sensor bias."""
        out, i = [], 0
        for _, func, _, k in terms:
            name = getattr(func, "__name__", type(func).__name__)
            if g.enable_noise and name in self.sensor_bias:
                out.append((slice(i, i + k), self.sensor_bias[name]))
            i += k
        return out

    def update(self, env, reset_ids: torch.Tensor) -> None:
        """Once per step, after the resets and before compute: class terms with state advance (histories)."""
        if not self.groups:
            self._build(env)
        for term in self._updating:
            term.update(env, reset_ids)

    def fill(self, env, ids: torch.Tensor) -> None:
        """Envs ids restarted outside a step: their histories start from their current state, nothing else moves."""
        for term in self._updating:
            term.fill(env, ids)

    def reset(self, ids: torch.Tensor) -> None:
        """Per-episode state of the class terms (the height noise's offsets) for envs ids."""
        for term in self._resetting:
            term.reset(ids)

    def compute(self, env) -> dict:
        if not self.groups:
            self._build(env)
        out = {}
        for gname, (terms, noise, lo, hi, scale) in self.groups.items():
            x = torch.cat([func(env, **params).float() for _, func, params, _ in terms], dim=-1)
            if self.noise_enabled and bool(noise.any()):
                x = x + noise * (2 * torch.rand(x.shape, generator=self.gen) - 1)
            if self.noise_enabled:
                for cols, bias in self._bias[gname]:
                    x[:, cols] += bias()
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

    def set_height_noise_scale(self, scale: float) -> None:
        """Every noisy height scan at this scale (the student's noise curriculum; 0: clean heights)."""
        for term in self.instances.values():
            if isinstance(term, height_scan_feet_noisy):
                term.noise.scale = float(scale)
