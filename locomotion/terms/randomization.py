"""Domain randomization through per-sim model fields (mujoco.batch `expand`), redrawn at reset,
plus random pushes and action latency. Each entry is a range in conf/randomization/*.yaml; null
switches it off, and `randomization=none` switches all of them off.

The drawn values are kept per env (`params`, the privileged `randomized_params` observation):
friction coefficient, motor strength scale, added base mass (kg), base CoM offset (m, xyz),
kp scale, kd scale. The model's other parts (link masses and inertias, joint friction loss, damping and
armature, per-joint motor strength) and the IMU's bias are drawn per env too (`joint_params`, `imu_bias`)
and not observed: a real robot's state estimator does not know them.

Long: every randomization entry, its checks and the one class that writes them into the per-sim model, as
rewards.py holds every reward term: a new entry is added in one place.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

import torch

from locomotion.errors import ConfigError, check_positive, check_range
from locomotion.math import uniform as _uniform

PARAM_NAMES = (
    "friction",
    "motor_strength",
    "added_base_mass_kg",
    "com_offset_x_m",
    "com_offset_y_m",
    "com_offset_z_m",
    "kp_scale",
    "kd_scale",
)


@dataclass
class RandomizationCfg:
    """Ranges [min, max] redrawn per env at reset; null turns an entry off (conf/randomization/)."""

    name: str = "none"
    friction: list[float] | None = None  # contact friction coefficient (seed 001 Table 2: [0.8, 1.0])
    motor_strength: list[float] | None = None  # scale of every actuator's torque limit
    added_base_mass_kg: list[float] | None = None  # seed 001: [-0.94, 0.94]
    com_offset_m: list[float] | None = None  # base centre-of-mass shift, each axis
    kp_scale: list[float] | None = None
    kd_scale: list[float] | None = None
    action_latency_steps: list[int] | None = None  # delay of new targets, in physics substeps
    push_interval_s: float | None = None
    push_velocity_m_s: float = 1.0
    # a payload on the base (seed 004 section 6.2): a mass with a diagonal inertia at a point of the base frame;
    # the base's mass, CoM and inertia become the combined body's (`payload_params`, `payload_estimate` observe it)
    payload_mass_kg: list[float] | None = None  # e.g. Go1 [0, 5]
    payload_inertia_kg_m2: list[float] = field(default_factory=lambda: [0.001, 0.01])  # each diagonal entry
    payload_x_m: list[float] = field(default_factory=lambda: [-0.1, 0.1])  # where it sits, base frame
    payload_y_m: list[float] = field(default_factory=lambda: [-0.05, 0.05])
    payload_z_m: list[float] = field(default_factory=lambda: [0.06, 0.06])
    # the robot's model beyond the base (seed 000 section 5.1): one draw per body or joint and env
    link_mass_scale: list[float] | None = None  # every robot body but the base (the base: added_base_mass_kg)
    link_inertia_scale: list[float] | None = None  # the same bodies' rotational inertia
    joint_friction_loss_Nm: list[float] | None = None  # each actuated joint's dry friction (replaces the MJCF's)
    joint_damping_Nms_rad: list[float] | None = None  # each actuated joint's viscous damping (replaces it)
    joint_armature_scale: list[float] | None = None  # each actuated joint's rotor inertia, a scale of the MJCF's
    joint_armature_kg_m2: list[float] | None = None  # or a value that replaces it (one of the two)
    motor_strength_per_joint: bool = False  # motor_strength drawn per joint instead of one scale per robot
    # the IMU's per-episode bias, added where the policy's observation noise is (off in evaluation)
    imu_gyro_bias_rad_s: list[float] | None = None  # each axis of base_ang_vel
    imu_gravity_bias: list[float] | None = None  # each axis of projected_gravity (unit vector)
    # true: gains and latency are switched off (one log line) for action kinds that compute torques themselves
    # (torque, task_space, ...), so a preset serves every action space; false: such a config is refused
    only_where_applicable: bool = False


def validate(rz: RandomizationCfg, key: str = "randomization") -> None:
    """Each range on its own; the latency's bound (the decimation) is checked with the env."""
    for k in ("friction", "motor_strength", "kp_scale", "kd_scale"):
        check_range(f"{key}.{k}", getattr(rz, k), lo_bound=0.0)
    for k in ("link_mass_scale", "link_inertia_scale", "joint_armature_scale"):
        check_range(f"{key}.{k}", getattr(rz, k), lo_bound=0.0)
        if getattr(rz, k) is not None and float(getattr(rz, k)[0]) <= 0:
            raise ConfigError(f"{key}.{k}", f"a scale must be > 0, got {list(getattr(rz, k))}")
    for k in ("joint_friction_loss_Nm", "joint_damping_Nms_rad", "joint_armature_kg_m2"):
        check_range(f"{key}.{k}", getattr(rz, k), lo_bound=0.0)
    if rz.joint_armature_scale is not None and rz.joint_armature_kg_m2 is not None:
        raise ConfigError(f"{key}.joint_armature_kg_m2", "give joint_armature_scale or joint_armature_kg_m2, not both")
    check_range(f"{key}.imu_gyro_bias_rad_s", rz.imu_gyro_bias_rad_s)
    check_range(f"{key}.imu_gravity_bias", rz.imu_gravity_bias)
    check_range(f"{key}.added_base_mass_kg", rz.added_base_mass_kg)
    check_range(f"{key}.com_offset_m", rz.com_offset_m)
    check_range(f"{key}.action_latency_steps", rz.action_latency_steps, lo_bound=0)
    if rz.push_interval_s is not None:
        check_positive(f"{key}.push_interval_s", rz.push_interval_s)
    check_range(f"{key}.payload_mass_kg", rz.payload_mass_kg, lo_bound=0.0)
    check_range(f"{key}.payload_inertia_kg_m2", rz.payload_inertia_kg_m2, lo_bound=0.0)
    for k in ("payload_x_m", "payload_y_m", "payload_z_m"):
        check_range(f"{key}.{k}", getattr(rz, k))


# entry -> (model field, whether its draws are per robot body (else per actuated joint), scale (else value))
MODEL_FIELDS = {
    "link_mass_scale": ("body_mass", True, True),
    "link_inertia_scale": ("body_inertia", True, True),
    "joint_friction_loss_Nm": ("dof_frictionloss", False, False),
    "joint_damping_Nms_rad": ("dof_damping", False, False),
    "joint_armature_scale": ("dof_armature", False, True),
    "joint_armature_kg_m2": ("dof_armature", False, False),
}


def is_active(rz: RandomizationCfg) -> bool:
    """Any entry on."""
    return any(
        getattr(rz, k) is not None
        for k in (
            "friction",
            "motor_strength",
            "added_base_mass_kg",
            "com_offset_m",
            "kp_scale",
            "kd_scale",
            "action_latency_steps",
            "push_interval_s",
            "payload_mass_kg",
            *MODEL_FIELDS,
            "imu_gyro_bias_rad_s",
            "imu_gravity_bias",
        )
    )


def combine_payload(mass, com, inertia_b, *, m_p, r_p, inertia_p):
    """The base and a payload as one body: (mass (n,), CoM (n, 3), principal inertia (n, 3), iquat (n, 4)).
    mass/com: the base's, inertia_b (3, 3) its inertia tensor about its CoM in the body frame; the payload
    m_p (n,) at r_p (n, 3) with diagonal inertia_p (n, 3). Parallel-axis theorem, then principal axes."""
    total = mass + m_p
    c = (mass[:, None] * com + m_p[:, None] * r_p) / total[:, None]

    def shift(m, d):  # m (|d|^2 E - d d^T)
        return m[:, None, None] * (np.einsum("ni,ni->n", d, d)[:, None, None] * np.eye(3) - d[:, :, None] * d[:, None])

    j = inertia_b[None] + shift(mass, com - c) + np.eye(3) * inertia_p[:, None] + shift(m_p, r_p - c)
    w, v = np.linalg.eigh(j)
    v[:, :, 2] *= np.sign(np.linalg.det(v))[:, None]  # a rotation, not a reflection
    q = np.zeros((len(total), 4))
    for i in range(len(total)):
        mujoco.mju_mat2Quat(q[i], v[i].flatten())
    return total, c, w, q


class DomainRandomization:
    def __init__(self, cfg: RandomizationCfg, env):
        self.cfg, self.env = cfg, env
        n, m, info = env.num_envs, env.model, env.info
        self.params = torch.zeros(n, len(PARAM_NAMES))
        self.params[:, [1, 6, 7]] = 1.0  # unit scales
        self.params[:, 0] = float(m.geom_friction[:, 0].max())  # nominal: MuJoCo mixes a pair's friction by max
        sim = env.sim
        self._act = info.actuator_ids
        self._base = info.base_body_id
        self._nominal = {
            "forcerange": m.actuator_forcerange[self._act].copy(),
            "gain": m.actuator_gainprm[self._act, 0].copy(),
            "bias": m.actuator_biasprm[self._act, :3].copy(),
            "mass": float(m.body_mass[self._base]),
            "ipos": m.body_ipos[self._base].copy(),
            "inertia": _inertia_tensor(m.body_inertia[self._base], m.body_iquat[self._base]),
        }
        c = cfg
        self._fields = {}
        if c.friction is not None:
            self._fields["geom_friction"] = sim.expand("geom_friction")
        if c.motor_strength is not None:
            self._fields["actuator_forcerange"] = sim.expand("actuator_forcerange")
        if c.kp_scale is not None or c.kd_scale is not None:
            self._fields["actuator_gainprm"] = sim.expand("actuator_gainprm")
            self._fields["actuator_biasprm"] = sim.expand("actuator_biasprm")
        if c.added_base_mass_kg is not None:
            self._fields["body_mass"] = sim.expand("body_mass")
        if c.com_offset_m is not None:
            self._fields["body_ipos"] = sim.expand("body_ipos")
        if c.payload_mass_kg is not None:
            for name in ("body_mass", "body_ipos", "body_inertia", "body_iquat"):
                if name not in self._fields:
                    self._fields[name] = sim.expand(name)
        # the robot's bodies but the base (the terrain's boxes are the world's), and its actuated joints' dofs
        self._links = np.flatnonzero((m.body_rootid == m.body_rootid[self._base]) & (np.arange(m.nbody) != self._base))
        self._dofs = np.asarray(info.qvel_adr)
        # per env: each MODEL_FIELDS entry's draws (scale per link, or value per joint), for tests and logs;
        # each entry's columns and, for scales, the MJCF's values of them
        self.model_draws: dict[str, torch.Tensor] = {}
        self._model_cols: dict[str, tuple] = {}
        for entry, (name, per_body, _) in MODEL_FIELDS.items():
            if getattr(c, entry) is None:
                continue
            if name not in self._fields:
                self._fields[name] = sim.expand(name)
            cols = self._links if per_body else self._dofs
            self._model_cols[entry] = (cols, getattr(m, name)[cols].copy())
            self.model_draws[entry] = torch.ones(n, len(cols))
        if c.motor_strength is not None:
            self.model_draws["motor_strength"] = torch.ones(n, len(self._act))
        self.imu_bias = torch.zeros(n, 6)  # gyro (rad/s) xyz, then projected gravity xyz
        self.payload = torch.zeros(n, 7)  # mass (kg), diagonal inertia (kg m^2), position in the base frame (m)
        self.latency_steps = torch.zeros(n, dtype=torch.long)
        self.push_timer_s = torch.zeros(n)

    def reset(self, ids: torch.Tensor) -> None:
        """Draw new physical parameters for envs ids and write them into their per-sim model fields."""
        if len(ids) == 0:
            return
        c, g, n, f, nom = self.cfg, self.env.gen, len(ids), self._fields, self._nominal
        idx = ids.numpy()
        if c.friction is not None:
            mu = _uniform(c.friction, n, g)
            self.params[ids, 0] = mu
            f["geom_friction"][idx, :, 0] = mu.numpy()[:, None]  # every geom: MuJoCo mixes pairs by max
        if c.motor_strength is not None:
            per_joint = len(self._act) if c.motor_strength_per_joint else 1
            s = torch.stack([_uniform(c.motor_strength, n, g) for _ in range(per_joint)], 1)  # (n, J or 1)
            self.params[ids, 1] = s.mean(1)
            self.model_draws["motor_strength"][ids] = s.expand(n, len(self._act))
            f["actuator_forcerange"][idx[:, None], self._act] = nom["forcerange"][None] * s.numpy()[:, :, None]
        if c.added_base_mass_kg is not None:
            dm = _uniform(c.added_base_mass_kg, n, g)
            self.params[ids, 2] = dm
            f["body_mass"][idx, self._base] = nom["mass"] + dm.numpy()
        if c.com_offset_m is not None:
            off = torch.stack([_uniform(c.com_offset_m, n, g) for _ in range(3)], 1)
            self.params[ids, 3:6] = off
            f["body_ipos"][idx, self._base] = nom["ipos"][None] + off.numpy()
        if c.kp_scale is not None or c.kd_scale is not None:
            kp = _uniform(c.kp_scale, n, g) if c.kp_scale is not None else torch.ones(n)
            kd = _uniform(c.kd_scale, n, g) if c.kd_scale is not None else torch.ones(n)
            self.params[ids, 6], self.params[ids, 7] = kp, kd
            gain = nom["gain"][None] * kp.numpy()[:, None]
            f["actuator_gainprm"][idx[:, None], self._act, 0] = gain
            f["actuator_biasprm"][idx[:, None], self._act, 1] = -gain
            f["actuator_biasprm"][idx[:, None], self._act, 2] = nom["bias"][None, :, 2] * kd.numpy()[:, None]
        self._draw_model(ids)
        if c.payload_mass_kg is not None:
            self._draw_payload(ids)
        for entry, rng in (("gyro", c.imu_gyro_bias_rad_s), ("gravity", c.imu_gravity_bias)):
            if rng is not None:
                cols = slice(0, 3) if entry == "gyro" else slice(3, 6)
                self.imu_bias[ids, cols] = torch.stack([_uniform(rng, n, g) for _ in range(3)], 1)
        if "body_mass" in f or "body_ipos" in f or "body_inertia" in f:
            self.env.sim.set_const(idx)  # derived inertia quantities follow the new mass/CoM
        if c.action_latency_steps is not None:
            lo, hi = int(c.action_latency_steps[0]), int(c.action_latency_steps[1])
            self.latency_steps[ids] = torch.randint(lo, hi + 1, (n,), generator=g)
        if c.push_interval_s is not None:
            self.push_timer_s[ids] = c.push_interval_s

    def _draw_model(self, ids: torch.Tensor) -> None:
        """Link masses and inertias and joint armature (scales of the MJCF's), joint friction loss and damping
        (values that replace the MJCF's), one draw per link or joint and env."""
        idx = ids.numpy()
        for entry, (cols, nominal) in self._model_cols.items():
            name, _, scale = MODEL_FIELDS[entry]
            d = torch.stack([_uniform(getattr(self.cfg, entry), len(ids), self.env.gen) for _ in cols], 1)
            self.model_draws[entry][ids] = d
            v = d.numpy().reshape(d.shape + (1,) * (nominal.ndim - 1))  # body_inertia: its 3 moments scale together
            self._fields[name][idx[:, None], cols] = nominal[None] * v if scale else v

    def _draw_payload(self, ids: torch.Tensor) -> None:
        c, g, n, f, nom = self.cfg, self.env.gen, len(ids), self._fields, self._nominal
        assert c.payload_mass_kg is not None
        idx = ids.numpy()
        m_p = _uniform(c.payload_mass_kg, n, g)
        inertia_p = torch.stack([_uniform(c.payload_inertia_kg_m2, n, g) for _ in range(3)], 1)
        r_p = torch.stack([_uniform(r, n, g) for r in (c.payload_x_m, c.payload_y_m, c.payload_z_m)], 1)
        self.payload[ids] = torch.cat([m_p[:, None], inertia_p, r_p], 1)
        mass = np.asarray(
            f["body_mass"][idx, self._base] if c.added_base_mass_kg is not None else np.full(n, nom["mass"])
        )
        com = np.asarray(
            f["body_ipos"][idx, self._base] if c.com_offset_m is not None else np.tile(nom["ipos"], (n, 1))
        )
        total, com2, w, q = combine_payload(
            mass.astype(float),
            com.astype(float),
            nom["inertia"],
            m_p=m_p.double().numpy(),
            r_p=r_p.double().numpy(),
            inertia_p=inertia_p.double().numpy(),
        )
        f["body_mass"][idx, self._base] = total
        f["body_ipos"][idx, self._base] = com2
        f["body_inertia"][idx, self._base] = w
        f["body_iquat"][idx, self._base] = q

    def push(self, dt: float) -> None:
        """Every push_interval_s, add a random horizontal velocity (m/s) to the base."""
        if self.cfg.push_interval_s is None:
            return
        self.push_timer_s -= dt
        due = torch.nonzero(self.push_timer_s <= 0).flatten()
        if len(due) == 0:
            return
        v = self.env.info.base_qvel_adr
        kick = self.cfg.push_velocity_m_s * (2 * torch.rand(len(due), 2, generator=self.env.gen) - 1)
        self.env.sim.qvel[due, v : v + 2] += kick.double()
        self.push_timer_s[due] = self.cfg.push_interval_s


def _inertia_tensor(principal, iquat) -> np.ndarray:
    """A body's inertia tensor about its CoM in the body frame, from MuJoCo's principal moments and frame."""
    r = np.zeros(9)
    mujoco.mju_quat2Mat(r, np.asarray(iquat, float))
    r = r.reshape(3, 3)
    return r @ np.diag(principal) @ r.T
