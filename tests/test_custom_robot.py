"""A user robot: robot=custom with an MJCF/URDF and a YAML mapping (docs/robots.md)."""
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest
import torch

from locomotion.errors import ConfigError
from locomotion.env import LocomotionEnv
from locomotion.envcfg import make_env_cfg
from tests.tiny_robot import MAPPING, POSITION, tiny_mjcf

ROOT = Path(__file__).resolve().parents[1]


def tiny_urdf() -> str:
    """A 7 kg quadruped with two pitch joints per leg; feet are fixed links (kept: fusestatic="false")."""
    legs = {"fl": (0.15, 0.1), "fr": (0.15, -0.1), "hl": (-0.15, 0.1), "hr": (-0.15, -0.1)}
    inertia = '<inertia ixx="{0}" iyy="{0}" izz="{0}" ixy="0" ixz="0" iyz="0"/>'
    parts = ['<robot name="tiny">', '<mujoco><compiler fusestatic="false" discardvisual="true"/></mujoco>',
             f'<link name="base"><inertial><mass value="4.0"/>{inertia.format(0.04)}</inertial>'
             '<collision><geometry><box size="0.4 0.2 0.08"/></geometry></collision></link>']
    for n, (x, y) in legs.items():
        parts += [
            f'<link name="{n}_thigh"><inertial><origin xyz="0 0 -0.1"/><mass value="0.5"/>{inertia.format(0.002)}'
            '</inertial><collision><origin xyz="0 0 -0.1"/><geometry><cylinder radius="0.02" length="0.18"/>'
            '</geometry></collision></link>',
            f'<joint name="{n}_hip" type="revolute"><parent link="base"/><child link="{n}_thigh"/>'
            f'<origin xyz="{x} {y} 0"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="20" velocity="20"/></joint>',
            f'<link name="{n}_shin"><inertial><origin xyz="0 0 -0.1"/><mass value="0.2"/>{inertia.format(0.001)}'
            '</inertial></link>',
            f'<joint name="{n}_knee" type="revolute"><parent link="{n}_thigh"/><child link="{n}_shin"/>'
            '<origin xyz="0 0 -0.2"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="0" effort="20" velocity="20"/></joint>',
            f'<link name="{n}_foot"><inertial><mass value="0.05"/>{inertia.format(1e-5)}</inertial>'
            '<collision><geometry><sphere radius="0.02"/></geometry></collision></link>',
            f'<joint name="{n}_foot_fixed" type="fixed"><parent link="{n}_shin"/><child link="{n}_foot"/>'
            '<origin xyz="0 0 -0.2"/></joint>']
    return "\n".join(parts + ["</robot>"])


@pytest.fixture
def robot_files(tmp_path):
    (tmp_path / "tiny.urdf").write_text(tiny_urdf())
    (tmp_path / "tiny.yaml").write_text(MAPPING)
    return tmp_path / "tiny.urdf", tmp_path / "tiny.yaml"


def custom_cfg(urdf, mapping, **overrides):
    still = {"task.reset.joint_pos_noise_rad": [0, 0], "task.reset.joint_vel_noise_rad_s": [0, 0],
             "task.reset.base_lin_vel_noise_m_s": [0, 0], "task.reset.base_ang_vel_noise_rad_s": [0, 0]}
    return make_env_cfg(robot="custom", num_envs=2, **{"sim.num_threads": 1, "robot.mjcf": str(urdf),
                                                       "robot.mapping": str(mapping), **still, **overrides})


def test_a_urdf_robot_gets_a_free_base_position_actuators_and_stands(robot_files):
    env = LocomotionEnv(custom_cfg(*robot_files))
    m = env.model
    assert env.num_actions == 8 and env.info.num_legs == 4
    assert env.info.total_mass_kg == pytest.approx(7.0)
    assert list(m.actuator_forcerange[env.info.actuator_ids, 1]) == [20.0] * 8
    robot_geoms = [g for g in range(m.ngeom) if m.geom_bodyid[g] != 0]
    assert all(m.geom_contype[g] == 1 and m.geom_conaffinity[g] == 0 for g in robot_geoms)  # terrain only
    for _ in range(100):
        _, _, _, ex = env.step(torch.zeros(2, 8))
        assert not ex["terminated"].any()
    assert env.state.foot_contact.all()
    assert env.state.base_pos_w[:, 2].mean().item() == pytest.approx(0.36, abs=0.02)


def test_a_missing_foot_name_is_named_with_the_bodies_the_model_has(robot_files, tmp_path):
    urdf, mapping = robot_files
    mapping.write_text(MAPPING.replace("hl_foot", "hl_fot"))
    with pytest.raises(ConfigError, match=r"^robot.foot_bodies: no body named hl_fot in the model; it has: .*hl_foot"):
        LocomotionEnv(custom_cfg(urdf, mapping))


def test_missing_mapping_keys_are_listed_in_one_error(robot_files):
    urdf, mapping = robot_files
    mapping.write_text("\n".join(l for l in MAPPING.splitlines() if not l.startswith(("kp", "nominal"))))
    with pytest.raises(ConfigError, match=r"^robot.kp: robot 'tiny' is missing kp, nominal_base_height_m \(add them to "):
        LocomotionEnv(custom_cfg(urdf, mapping))


def test_custom_robot_without_a_mapping_fails_on_the_command_line(robot_files, tmp_path):
    urdf, _ = robot_files
    p = subprocess.run([sys.executable, "-m", "locomotion.apps.train", "robot=custom", f"robot.mjcf={urdf}",
                        f"hydra.run.dir={tmp_path}/run"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert p.returncode == 2
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: robot.base_body: robot 'custom' is missing base_body, "
                                                   "foot_bodies, joint_names"), p.stderr
    assert "robot.mapping=<yaml>" in lines[0]


def test_a_typo_in_the_mapping_names_the_key(robot_files):
    urdf, mapping = robot_files
    mapping.write_text(MAPPING.replace("kd:", "kdd:"))
    with pytest.raises(ConfigError, match=r"^robot.mapping: .*kdd"):
        LocomotionEnv(custom_cfg(urdf, mapping))


OTHERS = {  # each bounds the joint torque at 20 N m; their ctrlrange is a torque or velocity range, not a target's
    "motor": '<motor name="{j}" joint="{j}" gear="10" ctrlrange="-2 2"/>',
    "velocity": '<velocity name="{j}" joint="{j}" kv="1" ctrlrange="-0.2 0.2" forcerange="-20 20"/>',
    "intvelocity": '<intvelocity name="{j}" joint="{j}" kp="5" actrange="-3 3" forcerange="-20 20"/>',
}


def mjcf_env(tmp_path, actuator: str, *, name: str = "tiny"):
    (tmp_path / f"{name}.xml").write_text(tiny_mjcf(actuator))
    (tmp_path / "tiny.yaml").write_text(MAPPING)
    return LocomotionEnv(custom_cfg(tmp_path / f"{name}.xml", tmp_path / "tiny.yaml"))


@pytest.mark.parametrize("kind", list(OTHERS))
def test_a_joint_actuator_of_another_kind_becomes_the_position_one_and_stands_like_it(tmp_path, kind):
    """Before, the gains went into gainprm/biasprm whatever the gain and bias types: a motor pushed a constant
    gear x kp x target torque with no feedback and lost its footing, an intvelocity integrated the targets and sank,
    a velocity's ctrlrange clamped them."""
    envs = [mjcf_env(tmp_path, POSITION, name="pos"), mjcf_env(tmp_path, OTHERS[kind])]
    for env in envs:
        for _ in range(100):
            _, _, _, ex = env.step(torch.zeros(2, 8))
            assert not ex["terminated"].any()
        s = env.state
        assert s.foot_contact.all() and s.base_pos_w[:, 2].mean().item() == pytest.approx(0.36, abs=0.02)
        assert torch.allclose(s.joint_pos, torch.as_tensor(env.info.default_joint_pos).float(), atol=0.1)  # kp 30 sags
        assert list(env.info.effort_limits) == [20.0] * 8
    assert torch.allclose(envs[0].state.joint_pos, envs[1].state.joint_pos, atol=1e-6)  # the same PD


def test_a_converted_motor_applies_kp_target_error_minus_kd_velocity(tmp_path):
    env = mjcf_env(tmp_path, OTHERS["motor"])
    m, info = env.model, env.info
    d = mujoco.MjData(m)
    d.qpos[info.base_qpos_adr + 2] = 0.4
    d.qpos[info.qpos_adr] = info.default_joint_pos
    d.ctrl[info.actuator_ids] = info.default_joint_pos + 0.1  # a target the ctrlrange (-2, 2) would not clamp anyway
    for _ in range(50):
        mujoco.mj_step(m, d)
    mujoco.mj_forward(m, d)
    q, qd = d.qpos[info.qpos_adr], d.qvel[info.qvel_adr]
    pd_nm = info.kp * (d.ctrl[info.actuator_ids] - q) - info.kd * qd
    assert np.abs(qd).max() > 0.05 and np.abs(pd_nm).max() < 20  # moving (the kd term counts), under the limit
    np.testing.assert_allclose(d.actuator_force[info.actuator_ids], pd_nm, rtol=1e-9, atol=1e-9)
    assert list(m.actuator_gear[info.actuator_ids, 0]) == [1.0] * 8 and not m.actuator_ctrllimited.any()


def test_a_tendon_actuator_on_a_mapped_joint_is_refused_in_one_line(tmp_path):
    tendon = '<tendon><fixed name="fl_knee_t"><joint joint="fl_knee" coef="1"/></fixed></tendon>'
    motors = tiny_mjcf(OTHERS["motor"], tendon).replace(
        '<motor name="fl_knee" joint="fl_knee"', '<motor name="fl_knee_t" tendon="fl_knee_t"'
    )
    (tmp_path / "tiny.xml").write_text(motors)
    (tmp_path / "tiny.yaml").write_text(MAPPING)
    with pytest.raises(ConfigError) as e:
        LocomotionEnv(custom_cfg(tmp_path / "tiny.xml", tmp_path / "tiny.yaml"))
    assert str(e.value) == (
        "robot.joint_names: joint(s) fl_knee have no actuator in tiny.xml; only joint actuators "
        "map to PD targets, not 'fl_knee_t' (tendon)"
    )
