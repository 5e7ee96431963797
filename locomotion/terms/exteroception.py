"""Observation terms of the world around the robot and of privileged state: height scans, terrain normals,
leg contacts, the randomized physics and the payload (the critic's and the teacher's inputs; the student sees
the scans through noise). observations.py's TERMS table names them with the proprioceptive terms.
"""

from __future__ import annotations

import torch

from locomotion.ground import ground_normal_w
from locomotion.sensors.height_noise import HeightNoise
from locomotion.sensors.height_scan import DEFAULT_RINGS, GridScanner, StarScanner
from locomotion.terms.randomization import PARAM_NAMES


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
        self.noise.scale = env.height_noise_scale  # the student's noise curriculum (env.set_height_noise_scale)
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


def model_params(env) -> torch.Tensor:
    """The model terms beyond randomized_params that RMA's widened ranges draw (privileged), (N, 3): the action
    latency (s), each env's mean joint friction loss (N m) and mean joint damping (N m s/rad), the MJCF's when
    an entry is off."""
    dofs = list(env.info.qvel_adr)
    out = torch.zeros(env.num_envs, 3)
    out[:, 1] = float(env.model.dof_frictionloss[dofs].mean())
    out[:, 2] = float(env.model.dof_damping[dofs].mean())
    rz = env.randomization
    if rz is None:
        return out
    physics_dt_s = env.step_dt / env.decimation
    out[:, 0] = rz.latency_steps.float() * physics_dt_s
    for col, entry in ((1, "joint_friction_loss_Nm"), (2, "joint_damping_Nms_rad")):
        if entry in rz.model_draws:
            out[:, col] = rz.model_draws[entry].mean(1)
    return out


def ground_friction(env) -> torch.Tensor:
    """The ground's friction coefficient under the robot (privileged; seed 004 Table 4.3: one value for the whole
    robot), (N, 1): the one domain randomization drew, the model's when it is off."""
    return randomized_params(env)[:, :1]


# the observation terms of this module, by name in observations.TERMS
TERMS = (
    randomized_params,
    payload_params,
    model_params,
    payload_estimate,
    height_scan_feet,
    height_scan_feet_noisy,
    height_scan_base,
    foot_normals,
    leg_contact,
    ground_friction,
)
