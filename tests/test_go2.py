"""robots/go2/go2.xml against Unitree's published Go2 numbers (its header cites them) and conf/robot/go2.yaml:
mass, joint ranges, torque limits, a mirror-symmetric kinematic tree. Standing under zero action: test_robots.py."""

import mujoco
import numpy as np
import pytest
import torch

from locomotion.envcfg import make_env_cfg
from locomotion.robot import build_scene, resolve_mjcf

PUBLISHED_MASS_KG = 15.0  # Unitree's Go2 specification, with battery
# joint -> (range rad, torque limit N m): the go2_description URDF's limits; the knee's 45.43 N m peak torque
PUBLISHED = {
    "hip": ((-1.0472, 1.0472), 23.7),
    "front_thigh": ((-1.5708, 3.4907), 23.7),
    "rear_thigh": ((-0.5236, 4.5379), 23.7),
    "calf": ((-2.7227, -0.83776), 45.43),
}
LEGS = ("FR", "FL", "RR", "RL")
MIRROR_LEG = {"FR": "FL", "FL": "FR", "RR": "RL", "RL": "RR"}


def published(joint: str):
    part = joint.split("_")[1]
    return PUBLISHED[part if part != "thigh" else ("front_thigh" if joint[0] == "F" else "rear_thigh")]


@pytest.fixture(scope="module")
def scene():
    cfg = make_env_cfg(robot="go2", num_envs=1)
    return cfg, *build_scene(cfg.robot, cfg.sim)


def test_the_description_compiles_and_weighs_the_published_mass_within_10_percent(scene):
    _, model, info = scene
    plain = mujoco.MjModel.from_xml_path(str(resolve_mjcf("go2/go2.xml")))
    assert plain.nu == 12 and plain.njnt == 13  # 12 joints and the free joint
    assert abs(info.total_mass_kg - PUBLISHED_MASS_KG) <= 0.1 * PUBLISHED_MASS_KG, info.total_mass_kg
    assert float(plain.body_mass.sum()) == pytest.approx(info.total_mass_kg)


def test_joint_ranges_and_torque_limits_are_the_published_ones_and_the_homing_pose_lies_inside(scene):
    cfg, model, info = scene
    assert list(info.joint_names) == list(cfg.robot.joint_names)
    assert [n[:2] for n in info.joint_names[::3]] == list(LEGS)  # leg order FR FL RR RL
    for j, name in enumerate(info.joint_names):
        (lo, hi), torque_nm = published(name)
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        assert model.jnt_range[jid].tolist() == pytest.approx([lo, hi]), name
        act = info.actuator_ids[j]
        assert model.actuator_trnid[act, 0] == jid
        assert model.actuator_forcerange[act].tolist() == pytest.approx([-torque_nm, torque_nm]), name
        assert lo < info.default_joint_pos[j] < hi, name


def _foot_positions_b(model, info, q: np.ndarray) -> np.ndarray:
    d = mujoco.MjData(model)
    d.qpos[:] = model.qpos0
    d.qpos[info.base_qpos_adr:info.base_qpos_adr + 7] = [0, 0, 0, 1, 0, 0, 0]  # base at the origin, level
    d.qpos[info.qpos_adr] = q
    mujoco.mj_kinematics(model, d)
    return d.xpos[info.foot_body_ids].copy()


def _mirror_joints(names, q: np.ndarray) -> np.ndarray:
    """The other side's leg gets this leg's angles; the hip (about the base's x) flips sign."""
    index = {n: i for i, n in enumerate(names)}
    out = np.empty_like(q)
    for i, n in enumerate(names):
        out[index[MIRROR_LEG[n[:2]] + n[2:]]] = -q[i] if n.endswith("hip_joint") else q[i]
    return out


def test_mirrored_joint_angles_put_the_feet_at_mirrored_positions(scene):
    _, model, info = scene
    names = list(info.joint_names)
    lo, hi = info.joint_limits.T
    rng = np.random.default_rng(0)
    legs = [model.body(b).name[:2] for b in info.foot_body_ids]
    flip_y = np.array([1.0, -1.0, 1.0])
    for _ in range(10):
        q = rng.uniform(lo, hi)
        feet = _foot_positions_b(model, info, q)
        mirrored = _foot_positions_b(model, info, _mirror_joints(names, q))
        for i, leg in enumerate(legs):
            np.testing.assert_allclose(mirrored[legs.index(MIRROR_LEG[leg])], feet[i] * flip_y, atol=1e-9)


def test_mirrored_bodies_carry_the_same_mass_at_mirrored_centres(scene):
    _, model, _ = scene
    for leg in ("FR", "RR"):
        for part in ("hip", "thigh", "calf", "foot"):
            a, b = model.body(f"{leg}_{part}"), model.body(f"{MIRROR_LEG[leg]}_{part}")
            assert a.mass[0] == b.mass[0]
            np.testing.assert_allclose(a.ipos * [1, -1, 1], b.ipos)
            np.testing.assert_allclose(a.inertia, b.inertia)


def test_go2_stands_2_s_under_zero_action_near_its_nominal_height():
    from tests.test_robots import still_env

    env = still_env("go2")
    for _ in range(int(2.0 / env.step_dt)):
        _, _, _, extras = env.step(torch.zeros(2, env.num_actions))
        assert not extras["terminated"].any()
    s = env.state
    assert s.foot_contact.all() and not s.penalized_contact.any() and not s.termination_contact.any()
    assert torch.allclose(s.base_pos_w[:, 2], torch.full((2,), env.info.nominal_base_height_m), atol=0.01)
