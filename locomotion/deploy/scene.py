"""The plain-MuJoCo world a deployed policy runs in, built from its metadata and an MJCF of the robot.

The MJCF's own actuators are replaced by one position actuator per policy joint with the metadata's kp, kd
and effort limit (force = kp (target - q) - kd qdot, clamped), so a vendor model with motors, other gains
or other actuator names drives the same way. Joints and bodies are found by name (joint_map / body_map
rename ours to the MJCF's). The physics options come from the metadata unless given.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from locomotion.constants import GROUND_FRICTION
from locomotion.deploy.robot_files import OTHER_MODEL_HINT, check_model
from locomotion.errors import ConfigError

ROBOTS_DIR = Path(__file__).resolve().parents[2] / "robots"
CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}
INTEGRATORS = {
    "euler": mujoco.mjtIntegrator.mjINT_EULER,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "rk4": mujoco.mjtIntegrator.mjINT_RK4,
}


@dataclass
class PhysicsOptions:
    """None: the policy's training value (its metadata)."""

    timestep_s: float | None = None
    decimation: int | None = None  # None: keep the training control period (timestep x decimation)
    solver_iterations: int | None = None
    ls_iterations: int | None = None
    cone: str | None = None  # pyramidal, elliptic
    integrator: str | None = None  # euler, implicitfast, implicit, rk4
    friction: float | None = None  # the ground's sliding friction


@dataclass
class RobotIndex:
    """Addresses in the compiled model, in the policy's joint and leg order."""

    qpos_adr: np.ndarray
    qvel_adr: np.ndarray
    actuator_ids: np.ndarray
    base_body: int
    base_qpos_adr: int
    base_qvel_adr: int
    foot_bodies: np.ndarray
    termination_bodies: np.ndarray
    homing_rad: np.ndarray
    target_lo: np.ndarray
    target_hi: np.ndarray


def resolve_physics(meta: dict, opts: PhysicsOptions) -> dict:
    """The physics this run uses: the metadata's, with opts' values over it; the control period is kept when
    only the timestep changes."""
    p = dict(meta["physics"])
    period = float(p["timestep_s"]) * int(p["decimation"])
    if opts.timestep_s is not None:
        p["timestep_s"] = float(opts.timestep_s)
        p["decimation"] = max(1, int(round(period / p["timestep_s"])))
        if abs(p["decimation"] * p["timestep_s"] - period) > 1e-9:
            raise ConfigError("timestep_s", f"{opts.timestep_s} does not divide the control period {period} s")
    if opts.decimation is not None:
        p["decimation"] = int(opts.decimation)
    for k in ("solver_iterations", "ls_iterations", "cone", "integrator"):
        if getattr(opts, k) is not None:
            p[k] = getattr(opts, k)
    if p["cone"] not in CONES:
        raise ConfigError("cone", f"unknown cone {p['cone']!r}; known: {', '.join(CONES)}")
    if p["integrator"] not in INTEGRATORS:
        raise ConfigError("integrator", f"unknown integrator {p['integrator']!r}; known: {', '.join(INTEGRATORS)}")
    p["ground_friction"] = list(p.get("ground_friction") or GROUND_FRICTION)
    if opts.friction is not None:
        p["ground_friction"][0] = float(opts.friction)
    return p


def robot_mjcf(meta: dict, mjcf: str | None, hint: str = OTHER_MODEL_HINT) -> Path:
    """mjcf, else the policy's own model, checked against the hashes its export recorded (robot_files.py)."""
    path = Path(mjcf) if mjcf else ROBOTS_DIR / meta["robot"]["mjcf"]
    if not path.is_file():
        raise ConfigError("mjcf", f"file not found: {path}")
    if not mjcf:
        check_model(meta["robot"], path, hint)
    return path


def build_world(
    meta: dict,
    physics: dict,
    *,
    mjcf: str | None = None,
    joint_map: dict | None = None,
    body_map: dict | None = None,
    terrain=None,
) -> tuple[mujoco.MjModel, RobotIndex]:
    """The compiled robot + ground (a plane, or terrain: a terrains.TerrainGrid) and its index."""
    path = robot_mjcf(meta, mjcf)
    try:
        spec = mujoco.MjSpec.from_file(str(path))
    except Exception as e:
        raise ConfigError("mjcf", f"{path}: {str(e).splitlines()[0]}") from None
    r = meta["robot"]
    jmap, bmap = dict(joint_map or {}), dict(body_map or {})
    joints = [jmap.get(j, j) for j in r["joint_names"]]
    have = {j.name for j in spec.joints if j.name}
    missing = [j for j in joints if j not in have]
    if missing:
        raise ConfigError(
            "mjcf", f"{path.name} has no joint {', '.join(missing)} that the policy drives (joint_map= renames)"
        )
    bodies = {b.name for b in spec.bodies if b.name}
    wanted = [r["base_body"], *r["foot_bodies"], *r["termination_contact_bodies"]]
    missing = [b for b in (bmap.get(b, b) for b in wanted) if b not in bodies]
    if missing:
        raise ConfigError(
            "mjcf", f"{path.name} has no body {', '.join(missing)} that the policy needs (body_map= renames)"
        )
    base = spec.body(bmap.get(r["base_body"], r["base_body"]))
    if not any(j.type == mujoco.mjtJoint.mjJNT_FREE for j in base.joints):
        base.add_freejoint()

    for a in list(spec.actuators):
        spec.delete(a)
    for j, kp, kd, effort in zip(joints, r["kp_nm_per_rad"], r["kd_nm_s_per_rad"], r["effort_limit_nm"], strict=True):
        a = spec.add_actuator(name=f"pd_{j}", target=j, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        a.set_to_position(kp=float(kp), kv=float(kd))
        if effort is not None:
            a.forcelimited, a.forcerange = mujoco.mjtLimited.mjLIMITED_TRUE, [-float(effort), float(effort)]

    opt = spec.option
    opt.timestep = float(physics["timestep_s"])
    opt.iterations = int(physics["solver_iterations"])
    opt.ls_iterations = int(physics["ls_iterations"])
    opt.cone = CONES[physics["cone"]]
    opt.integrator = INTEGRATORS[physics["integrator"]]
    spec.worldbody.add_light(type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, dir=[0.3, 0.3, -1.0], pos=[0, 0, 5])
    friction = list(physics["ground_friction"])
    if terrain is None:
        plane = dict(type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 0.05], friction=friction)
        spec.worldbody.add_geom(name="ground", contype=1, conaffinity=1, rgba=[0.45, 0.5, 0.55, 1.0], **plane)
    else:
        terrain.add_to_spec(spec, friction=friction)
    model = spec.compile()

    jids = [model.joint(j).id for j in joints]
    act = np.array([model.actuator(f"pd_{j}").id for j in joints])
    free = next(
        i
        for i in range(model.njnt)
        if model.jnt_type[i] == mujoco.mjtJoint.mjJNT_FREE and model.jnt_bodyid[i] == model.body(base.name).id
    )
    lo = np.full(len(joints), -np.inf)
    hi = np.full(len(joints), np.inf)
    ranges: list = r.get("target_range_rad") or [None] * len(joints)
    for i, rng in enumerate(ranges):
        if rng is not None:
            lo[i], hi[i] = float(rng[0]), float(rng[1])
    idx = RobotIndex(
        qpos_adr=model.jnt_qposadr[jids].copy(),
        qvel_adr=model.jnt_dofadr[jids].copy(),
        actuator_ids=act,
        base_body=model.body(base.name).id,
        base_qpos_adr=int(model.jnt_qposadr[free]),
        base_qvel_adr=int(model.jnt_dofadr[free]),
        foot_bodies=np.array([model.body(bmap.get(b, b)).id for b in r["foot_bodies"]]),
        termination_bodies=np.array([model.body(bmap.get(b, b)).id for b in r["termination_contact_bodies"]], int),
        homing_rad=np.asarray(r["homing_pose_rad"], float),
        target_lo=lo,
        target_hi=hi,
    )
    return model, idx


def terrain_only_model(terrain) -> mujoco.MjModel:
    """The terrain alone, for ray-cast heights: a ray cannot hit the robot's own legs."""
    spec = mujoco.MjSpec()
    terrain.add_to_spec(spec)
    return spec.compile()
