"""Robot metadata resolved against its MJCF, and the scene the env simulates.

`build_scene` loads the robot's MJCF into an MjSpec, adds the ground, the
simulation options, the contact sensors the terms read, and the PD gains from
the robot config (on every joint's actuator, made a position one), then compiles
once. `RobotInfo` holds the resolved indices (qpos/qvel addresses, actuators,
bodies) every term uses.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Dict, List, Optional, Sequence

import mujoco
import numpy as np
from omegaconf import MISSING, DictConfig, OmegaConf

from locomotion.actuator import make_position_actuator
from locomotion.constants import GROUND_FRICTION
from locomotion.errors import ConfigError, check_positive, check_range

ROBOTS_DIR = Path(__file__).resolve().parent.parent / "robots"
JOINT_TRN = (int(mujoco.mjtTrn.mjTRN_JOINT), int(mujoco.mjtTrn.mjTRN_JOINTINPARENT))  # ints: model arrays hold them


@dataclass
class RobotCfg:
    name: str = MISSING
    mjcf: str = MISSING  # path, relative to the robots/ package unless absolute
    base_body: str = MISSING
    foot_bodies: List[str] = MISSING  # leg order; the number of legs is len(foot_bodies)
    thigh_bodies: List[str] = field(default_factory=list)
    calf_bodies: List[str] = field(default_factory=list)
    joint_names: List[str] = MISSING  # action and observation order
    default_joint_pos: Dict[str, float] = MISSING  # joint-name regex -> rad ("homing" pose)
    kp: Dict[str, float] = MISSING  # joint-name regex -> N m / rad
    kd: Dict[str, float] = MISSING  # joint-name regex -> N m s / rad
    action_scale: float = 0.25
    nominal_base_height_m: float = MISSING
    init_base_height_m: float = MISSING
    termination_contact_bodies: List[str] = field(default_factory=list)
    penalized_contact_bodies: List[str] = field(default_factory=list)
    foot_radius_m: float = 0.02
    foot_box_m: Optional[Dict[str, List[float]]] = None  # task-space foot box {x, y, z: [min, max]} in the leg frame
    mapping: Optional[str] = None  # robot=custom: a YAML with the keys above for a user MJCF/URDF (docs/robots.md)
    effort_limit_nm: Optional[float] = None  # for joints the model gives no actuator (URDF): their torque limit


ROBOT_REQUIRED = tuple(
    "mjcf base_body foot_bodies joint_names default_joint_pos kp kd nominal_base_height_m init_base_height_m".split()
)


def resolve_robot(cfg: DictConfig) -> None:
    """robot.mapping (robot=custom): merge the user's YAML into cfg.robot, key by key against RobotCfg, and
    name every required key that is still missing in one error."""
    r = cfg.robot
    if OmegaConf.is_config(r) and OmegaConf.is_missing(r, "mapping"):
        raise ConfigError(
            "robot.mapping",
            f"robot {r.name!r} needs robot.mapping=<yaml> naming its base, feet, "
            "joints, homing pose and gains (docs/robots.md)",
        )
    if r.mapping:
        path = Path(r.mapping)
        if not path.is_file():
            raise ConfigError("robot.mapping", f"file not found: {path}")
        try:
            user = OmegaConf.load(path)
            merged = OmegaConf.merge(OmegaConf.structured(RobotCfg), r, user)
        except Exception as e:
            raise ConfigError("robot.mapping", f"{path}: {str(e).splitlines()[0]}") from None
        cfg.robot = merged
        r = cfg.robot
    missing = [k for k in ROBOT_REQUIRED if OmegaConf.is_missing(r, k)] if OmegaConf.is_config(r) else []
    if missing:
        where = f" (add them to {r.mapping})" if r.mapping else " (set them, or robot.mapping=<yaml>)"
        raise ConfigError(f"robot.{missing[0]}", f"robot {r.name!r} is missing {', '.join(missing)}{where}")


def validate(rb: RobotCfg, key: str = "robot") -> None:
    """The values; the names are checked against the model when it is built (build_scene)."""
    check_positive(f"{key}.action_scale", rb.action_scale)
    check_positive(f"{key}.nominal_base_height_m", rb.nominal_base_height_m)
    if len(rb.foot_bodies) == 0:
        raise ConfigError(f"{key}.foot_bodies", "needs at least one foot")
    for k in ("kp", "kd"):
        for pat, v in getattr(rb, k).items():
            check_positive(f"{key}.{k}.{pat}", v, allow_zero=(k == "kd"))
    if rb.foot_box_m is not None:
        for ax in ("x", "y", "z"):
            if ax not in rb.foot_box_m:
                raise ConfigError(f"{key}.foot_box_m", f"needs x, y and z ranges; missing {ax!r}")
            check_range(f"{key}.foot_box_m.{ax}", rb.foot_box_m[ax])


def resolve_mjcf(path: str) -> Path:
    p = Path(path)
    if not p.is_absolute():
        p = ROBOTS_DIR / p
    if not p.exists():
        raise ConfigError("robot.mjcf", f"file not found: {p}")
    return p


def _require(key: str, wanted: Sequence[str], have: Sequence[str], *, what: str):
    missing = [n for n in wanted if n not in have]
    if missing:
        raise ConfigError(key, f"no {what} named {', '.join(missing)} in the model; it has: {', '.join(have)}")


def match_joint_values(key: str, patterns: Dict[str, float], joint_names: Sequence[str]) -> np.ndarray:
    """Per-joint values from {regex: value}; the first pattern that fully matches a joint wins."""
    out = np.full(len(joint_names), np.nan)
    for i, j in enumerate(joint_names):
        for pat, v in patterns.items():
            if re.fullmatch(pat, j):
                out[i] = float(v)
                break
    unmatched = [j for j, v in zip(joint_names, out, strict=True) if np.isnan(v)]
    if unmatched:
        raise ConfigError(key, f"no pattern matches joint(s) {', '.join(unmatched)}; patterns: {list(patterns)}")
    return out


@dataclass
class RobotInfo:
    """Indices into the compiled model, in the robot config's joint and leg order."""

    joint_names: List[str]
    qpos_adr: np.ndarray  # (J,) into qpos
    qvel_adr: np.ndarray  # (J,) into qvel
    actuator_ids: np.ndarray  # (J,) actuator driving joint j
    default_joint_pos: np.ndarray  # (J,) rad
    joint_limits: np.ndarray  # (J, 2) rad
    effort_limits: np.ndarray  # (J,) N m
    kp: np.ndarray
    kd: np.ndarray
    base_body_id: int
    base_qpos_adr: int  # free joint: pos (3) + quat wxyz (4)
    base_qvel_adr: int  # free joint: lin vel world (3) + ang vel body (3)
    foot_body_ids: np.ndarray  # (L,)
    foot_sensor_adr: np.ndarray  # (L,) sensordata address of [found, fx, fy, fz]
    termination_sensor_adr: np.ndarray  # (K,) sensordata address of [found]
    penalized_sensor_adr: np.ndarray  # (P,)
    total_mass_kg: float
    nominal_base_height_m: float
    init_base_height_m: float

    @property
    def num_legs(self) -> int:
        return len(self.foot_body_ids)

    @property
    def num_joints(self) -> int:
        return len(self.joint_names)


def _add_contact_sensor(spec: mujoco.MjSpec, name: str, body: str, *, force: bool) -> None:
    s = spec.add_sensor()
    s.name = name
    s.type = mujoco.mjtSensor.mjSENS_CONTACT
    s.objtype = mujoco.mjtObj.mjOBJ_BODY
    s.objname = body
    # intprm = [data bits (1 found, 2 force), reduce (3 netforce), num]
    s.intprm = np.array([3 if force else 1, 3, 1], dtype=np.int32)


def _complete_description(spec: mujoco.MjSpec, robot_cfg) -> None:
    """What a URDF (or a bare MJCF) lacks for this env: a free joint on the base, a position actuator on every
    named joint, and robot geoms that touch the terrain only (contype 1, conaffinity 0)."""
    base = spec.body(robot_cfg.base_body)
    if base is None:
        return  # build_scene's name check reports it
    if not any(j.type == mujoco.mjtJoint.mjJNT_FREE for j in base.joints):
        base.add_freejoint()
    have = {a.target for a in spec.actuators}
    for j in robot_cfg.joint_names:
        if j in have or spec.joint(j) is None:
            continue
        a = spec.add_actuator(name=j, target=j, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        a.set_to_position(kp=1.0)  # gains are set from robot.kp/kd below
        if robot_cfg.effort_limit_nm is not None:
            a.forcelimited, a.forcerange = True, [-float(robot_cfg.effort_limit_nm), float(robot_cfg.effort_limit_nm)]
    for g in spec.geoms:
        if g.contype or g.conaffinity:
            g.contype, g.conaffinity = 1, 0


def build_scene(robot_cfg: RobotCfg, sim_cfg, add_ground: Optional[Callable[[mujoco.MjSpec], object]] = None):
    """Compile robot + ground; returns (model, RobotInfo). Raises ConfigError on bad names."""
    path = resolve_mjcf(robot_cfg.mjcf)
    try:
        spec = mujoco.MjSpec.from_file(str(path))
    except Exception as e:  # MuJoCo's parser message is one line plus context
        raise ConfigError("robot.mjcf", f"{path}: {str(e).splitlines()[0]}") from None

    if path.suffix.lower() == ".urdf" or not any(a.name for a in spec.actuators):
        _complete_description(spec, robot_cfg)
    bodies = [b.name for b in spec.bodies if b.name]
    joints = [j.name for j in spec.joints if j.name and j.type != mujoco.mjtJoint.mjJNT_FREE]
    _require("robot.base_body", [robot_cfg.base_body], bodies, what="body")
    for k in ("foot_bodies", "thigh_bodies", "calf_bodies", "termination_contact_bodies", "penalized_contact_bodies"):
        _require(f"robot.{k}", list(getattr(robot_cfg, k)), bodies, what="body")
    _require("robot.joint_names", list(robot_cfg.joint_names), joints, what="joint")

    opt = spec.option
    opt.timestep = sim_cfg.timestep_s
    opt.iterations = sim_cfg.solver_iterations
    opt.ls_iterations = sim_cfg.ls_iterations
    opt.cone = mujoco.mjtCone.mjCONE_PYRAMIDAL  # elliptic cones cost 6-10x on heightfields
    if sim_cfg.gravity_m_s2 is not None:  # a changed world (seed 003's adaptation); None: the model's own
        opt.gravity = [0.0, 0.0, -float(sim_cfg.gravity_m_s2)]
    light = dict(type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, dir=[0.3, 0.3, -1.0], pos=[0, 0, 5], diffuse=[0.8] * 3)
    spec.worldbody.add_light(**light)  # for videos; physics ignores it
    # the robot's geoms have conaffinity 0; the ground must accept them
    if add_ground is None:
        plane = dict(type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 0.05], friction=list(GROUND_FRICTION))
        spec.worldbody.add_geom(name="ground", contype=1, conaffinity=1, rgba=[0.45, 0.5, 0.55, 1.0], **plane)
    else:
        add_ground(spec)

    for b in robot_cfg.foot_bodies:
        _add_contact_sensor(spec, f"contact_{b}", b, force=True)
    for b in robot_cfg.termination_contact_bodies:
        _add_contact_sensor(spec, f"term_{b}", b, force=False)
    for b in robot_cfg.penalized_contact_bodies:
        _add_contact_sensor(spec, f"pen_{b}", b, force=False)

    jn = list(robot_cfg.joint_names)
    kp = match_joint_values("robot.kp", robot_cfg.kp, jn)
    kd = match_joint_values("robot.kd", robot_cfg.kd, jn)
    default_q = match_joint_values("robot.default_joint_pos", robot_cfg.default_joint_pos, jn)
    actuated = {a.target: a for a in spec.actuators if a.trntype in JOINT_TRN}
    missing = [j for j in jn if j not in actuated]
    if missing:
        trn = [f"{a.name!r} ({a.trntype.name[6:].lower()})" for a in spec.actuators if a.trntype not in JOINT_TRN]
        why = f"; only joint actuators map to PD targets, not {', '.join(trn)}" if trn else ""
        raise ConfigError("robot.joint_names", f"joint(s) {', '.join(missing)} have no actuator in {path.name}{why}")
    for j, p, d in zip(jn, kp, kd, strict=True):
        make_position_actuator(actuated[j], p, d)

    model = spec.compile()

    def sadr(n):
        return model.sensor_adr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, n)]

    jids = np.array([model.joint(n).id for n in jn])
    act_of_joint = {model.actuator_trnid[a, 0]: a for a in range(model.nu) if model.actuator_trntype[a] in JOINT_TRN}
    base = model.body(robot_cfg.base_body).id
    if model.body_jntnum[base] < 1 or model.jnt_type[model.body_jntadr[base]] != mujoco.mjtJoint.mjJNT_FREE:
        raise ConfigError("robot.base_body", f"{robot_cfg.base_body!r} has no free joint")
    free = model.body_jntadr[base]
    limits = np.where(model.jnt_limited[jids, None].astype(bool), model.jnt_range[jids], [-np.inf, np.inf])
    effort = np.abs(model.actuator_forcerange[[act_of_joint[j] for j in jids], 1])
    effort[effort == 0] = np.inf
    info = RobotInfo(
        joint_names=jn,
        qpos_adr=model.jnt_qposadr[jids].copy(),
        qvel_adr=model.jnt_dofadr[jids].copy(),
        actuator_ids=np.array([act_of_joint[j] for j in jids]),
        default_joint_pos=default_q,
        joint_limits=limits,
        effort_limits=effort,
        kp=kp,
        kd=kd,
        base_body_id=base,
        base_qpos_adr=int(model.jnt_qposadr[free]),
        base_qvel_adr=int(model.jnt_dofadr[free]),
        foot_body_ids=np.array([model.body(b).id for b in robot_cfg.foot_bodies]),
        foot_sensor_adr=np.array([sadr(f"contact_{b}") for b in robot_cfg.foot_bodies]),
        termination_sensor_adr=np.array([sadr(f"term_{b}") for b in robot_cfg.termination_contact_bodies], dtype=int),
        penalized_sensor_adr=np.array([sadr(f"pen_{b}") for b in robot_cfg.penalized_contact_bodies], dtype=int),
        total_mass_kg=float(model.body_subtreemass[base]),
        nominal_base_height_m=float(robot_cfg.nominal_base_height_m),
        init_base_height_m=float(robot_cfg.init_base_height_m),
    )
    return model, info
