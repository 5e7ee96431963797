"""A tiny quadruped for unit tests, its MJCF inline: a 4 kg box on four legs of two pitch joints (hip, knee),
8 joints, primitive geoms and a site on each sphere foot. It registers as a user robot does (robot=custom, an
MJCF and a mapping YAML, docs/robots.md), so a unit test of a term's value, a manager, a config error, a
randomized field or a reset needs no Go1; the behaviour tests keep the Go1.

It stands at 0.36 m on its homing pose (hips 0.5 rad, knees -1.0 rad) under kp 30 N m/rad."""

from pathlib import Path

LEGS = {"fl": (0.15, 0.1), "fr": (0.15, -0.1), "hl": (-0.15, 0.1), "hr": (-0.15, -0.1)}
JOINTS = [f"{n}_{j}" for n in LEGS for j in ("hip", "knee")]
NUM_JOINTS = len(JOINTS)
NUM_LEGS = len(LEGS)

POSITION = '<position name="{j}" joint="{j}" forcerange="-20 20"/>'

MAPPING = """\
name: tiny
base_body: base
foot_bodies: [fl_foot, fr_foot, hl_foot, hr_foot]
thigh_bodies: [fl_thigh, fr_thigh, hl_thigh, hr_thigh]
calf_bodies: [fl_shin, fr_shin, hl_shin, hr_shin]
joint_names: [fl_hip, fl_knee, fr_hip, fr_knee, hl_hip, hl_knee, hr_hip, hr_knee]
default_joint_pos: {".._hip": 0.5, ".._knee": -1.0}
kp: {".*": 30.0}
kd: {".*": 0.5}
effort_limit_nm: 20.0
nominal_base_height_m: 0.36
init_base_height_m: 0.4
termination_contact_bodies: [base]
penalized_contact_bodies: [fl_thigh, fr_thigh, hl_thigh, hr_thigh, fl_shin, fr_shin, hl_shin, hr_shin]
"""


def tiny_mjcf(actuator: str = POSITION, extra: str = "") -> str:
    """The MJCF, named actuators (so none are added) from `actuator`, formatted per joint j. The shin capsule
    stops short of the foot, so a foot on the ground is not a shin contact."""
    inertial = '<inertial pos="0 0 {1}" mass="{0}" diaginertia="{2} {2} {2}"/>'
    body = [
        '<mujoco model="tiny"><compiler angle="radian"/><default><joint axis="0 1 0"/><geom contype="1" conaffinity="0"/></default>',
        f'<worldbody><body name="base" pos="0 0 0.4"><freejoint/>{inertial.format(4.0, 0, 0.04)}'
        '<geom type="box" size="0.2 0.1 0.04"/>',
    ]
    for n, (x, y) in LEGS.items():
        body += [
            f'<body name="{n}_thigh" pos="{x} {y} 0"><joint name="{n}_hip" range="-1.5 1.5"/>',
            f'{inertial.format(0.5, -0.1, 0.002)}<geom type="cylinder" size="0.02 0.09" pos="0 0 -0.1"/>',
            f'<body name="{n}_shin" pos="0 0 -0.2"><joint name="{n}_knee" range="-2.5 0"/>',
            f'{inertial.format(0.2, -0.1, 0.001)}<geom type="capsule" fromto="0 0 0 0 0 -0.15" size="0.012"/>',
            f'<body name="{n}_foot" pos="0 0 -0.2">',
            f'{inertial.format(0.05, 0, 1e-5)}<geom size="0.02"/><site name="{n}_foot"/></body></body></body>',
        ]
    acts = "".join(actuator.format(j=j) for j in JOINTS)
    return "\n".join(body + ["</body></worldbody>", extra, f"<actuator>{acts}</actuator></mujoco>"])


def write_tiny_robot(folder: Path, *, mjcf: str | None = None, mapping: str = MAPPING) -> tuple[Path, Path]:
    """tiny.xml and tiny.yaml in folder: the robot=custom pair."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "tiny.xml").write_text(tiny_mjcf() if mjcf is None else mjcf)
    (folder / "tiny.yaml").write_text(mapping)
    return folder / "tiny.xml", folder / "tiny.yaml"


def tiny_cfg(mjcf: Path, mapping: Path, **overrides):
    """make_env_cfg for the tiny robot: the default task on it, 1 sim thread, and the overrides."""
    from locomotion.envcfg import make_env_cfg

    base = {"num_envs": 8, "sim.num_threads": 1, "robot.mjcf": str(mjcf), "robot.mapping": str(mapping)}
    return make_env_cfg(robot="custom", **{**base, **overrides})
