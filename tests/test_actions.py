"""Leg kinematics against MuJoCo, and the action spaces: task-space PD, IK, torque, CPG; each kind's config
(a tagged union on `kind`, the flat form of before still loading) and a user's kind by dotted path."""
import dataclasses
import math
import sys
import textwrap
from types import SimpleNamespace

import mujoco
import numpy as np
import pytest
import torch
from omegaconf import OmegaConf

from locomotion.env import LocomotionEnv
from locomotion.envcfg import load_env_cfg, make_env_cfg, to_typed
from locomotion.errors import ConfigError
from locomotion.kinematics import LegKinematics
from locomotion.robot import build_scene, resolve_mjcf
from locomotion.actuator import Actuator
from locomotion.terms.actions import ACTIONS, FLAT_FIELDS, CPGCfg, JointPositionCfg, TaskSpaceAction, TaskSpaceCfg

ROBOTS = ["go1", "go2", "a1", "aliengo", "anymal_c", "spot", "hexapod"]


@pytest.mark.parametrize("robot", ROBOTS)
def test_leg_forward_kinematics_and_jacobian_match_mujoco(robot):
    cfg = make_env_cfg(robot=robot)
    model, info = build_scene(cfg.robot, cfg.sim)
    kin = LegKinematics(model, info, dtype=torch.float64)
    d = mujoco.MjData(model)
    rng = np.random.default_rng(0)
    lo, hi = np.clip(info.joint_limits.T, -3.0, 3.0)
    for _ in range(5):
        q = rng.uniform(lo, hi)
        d.qpos[:] = model.qpos0
        d.qpos[info.qpos_adr] = q
        quat = rng.normal(size=4)
        d.qpos[info.base_qpos_adr + 3:info.base_qpos_adr + 7] = quat / np.linalg.norm(quat)
        mujoco.mj_forward(model, d)
        R, p0 = d.xmat[info.base_body_id].reshape(3, 3), d.xpos[info.base_body_id]
        p, J = kin.foot_pos_and_jacobian(torch.as_tensor(q)[None])
        for leg, body in enumerate(info.foot_body_ids):
            site = model.site(cfg.robot.foot_bodies[leg]).id  # every robot has a site at each foot
            np.testing.assert_allclose(p[0, leg].numpy(), R.T @ (d.site_xpos[site] - p0), atol=1e-9)
            jac = np.zeros((3, model.nv))
            mujoco.mj_jacBody(model, d, jac, None, int(body))
            cols = info.qvel_adr[kin.cols[leg]]
            np.testing.assert_allclose(J[0, leg].numpy(), R.T @ jac[:, cols], atol=1e-9)


def fixed_base_a1():
    """A1 hanging from the world (its free joint removed), motors in torque mode."""
    cfg = make_env_cfg(robot="a1")
    _, floating = build_scene(cfg.robot, cfg.sim)
    spec = mujoco.MjSpec.from_file(str(resolve_mjcf("a1/a1.xml")))
    spec.delete(spec.joint("root"))
    model = spec.compile()
    model.actuator_gainprm[:, 0] = 1.0
    model.actuator_biasprm[:, :3] = 0.0
    info = SimpleNamespace(**{**vars(floating), "qpos_adr": floating.qpos_adr - 7, "qvel_adr": floating.qvel_adr - 6})
    return model, info, cfg


@pytest.mark.parametrize("gravity", ["off", "compensated"])
def test_task_space_pd_drives_each_foot_to_its_target_within_5_mm(gravity):
    """Seed 001's law tau = J^T (Kp (p_d - p) - Kd v), Kp = 500, Kd = 10, on a fixed base. Under gravity the
    bare law sags by the leg's weight over Kp (about 1 cm on A1); MuJoCo's bias torques cancel that."""
    model, info, cfg = fixed_base_a1()
    if gravity == "off":
        model.opt.gravity[:] = 0.0
    act_cfg = TaskSpaceCfg(cartesian_kp=500.0, cartesian_kd=10.0, cartesian_gravity_compensation=gravity == "compensated")
    term = TaskSpaceAction(act_cfg, info=info, num_envs=1, robot_cfg=cfg.robot, model=model)
    actuator = Actuator(term, info)
    a = torch.tensor([[0.5, -0.3, -0.2, -0.4, 0.6, 0.1, 0.2, 0.2, -0.8, -0.6, -0.5, 0.3]])
    term.process(a)
    target_leg = term.target_b[0] - term.kin.hip_pos_b  # in each leg frame
    lo, hi = torch.tensor([-0.2, -0.05, -0.33]), torch.tensor([0.2, 0.05, -0.15])
    assert torch.all((target_leg >= lo) & (target_leg <= hi))  # seed 001's box
    d = mujoco.MjData(model)
    d.qpos[info.qpos_adr] = info.default_joint_pos
    for _ in range(1000):  # 1 s at MuJoCo's 2 ms default step
        q = torch.as_tensor(d.qpos[info.qpos_adr])[None]
        qd = torch.as_tensor(d.qvel[info.qvel_adr])[None]
        bias = torch.as_tensor(d.qfrc_bias[info.qvel_adr])[None]
        d.ctrl[info.actuator_ids] = actuator.limit(term.torques(q, qd, bias))[0].numpy()
        mujoco.mj_step(model, d)
    base = model.body("trunk").id
    for leg, body in enumerate(info.foot_body_ids):
        foot_b = d.xmat[base].reshape(3, 3).T @ (d.xpos[body] - d.xpos[base])
        assert np.linalg.norm(foot_b - term.target_b[0, leg].numpy()) < 0.005


def test_ik_reaches_reachable_foot_targets():
    cfg = make_env_cfg(robot="go1")
    model, info = build_scene(cfg.robot, cfg.sim)
    kin = LegKinematics(model, info)
    q_true = torch.as_tensor(info.default_joint_pos, dtype=torch.float32)[None] + 0.2 * torch.randn(
        64, 12, generator=torch.Generator().manual_seed(0))
    target = kin.foot_pos(q_true)
    q0 = torch.as_tensor(info.default_joint_pos, dtype=torch.float32).expand(64, 12)
    q = kin.inverse(target, q0, iterations=10)
    assert (kin.foot_pos(q) - target).norm(dim=-1).max() < 1e-3


def test_torque_action_commands_the_motors_directly():
    env = LocomotionEnv(make_env_cfg(robot="go1", num_envs=2, **{"sim.num_threads": 1, "task.actions.kind": "torque"}))
    a = torch.zeros(2, 12)
    a[0, 2], a[1, 1] = 0.5, -2.0  # the second is clipped to -1
    env.step(a)
    tau = env.state.joint_torque
    assert tau[0, 2] == pytest.approx(0.5 * 35.55, rel=1e-5) and tau[1, 1] == pytest.approx(-23.7, rel=1e-5)
    assert tau[0, 0] == 0.0


def test_joint_range_action_spans_each_joints_range_and_tracks_the_target():
    """a = -1 / 0 / +1 ask for the lower end / middle / upper end of each joint's range (not the homing pose)."""
    cfg = make_env_cfg(robot="a1", num_envs=3, **{"sim.num_threads": 1, "task.actions.kind": "joint_range"})
    env = LocomotionEnv(cfg)
    lim = torch.as_tensor(env.info.joint_limits, dtype=torch.float32)
    a = torch.stack([-torch.ones(12), torch.zeros(12), 2 * torch.ones(12)])  # the last is clipped to +1
    env.action_term.process(a)
    assert torch.allclose(env.action_term.target, torch.stack([lim[:, 0], lim.mean(1), lim[:, 1]]), atol=1e-6)
    low, high = env.action_term.bounds()
    assert low.tolist() == [-1.0] * 12 and high.tolist() == [1.0] * 12
    env.step(a)  # the targets reach the position actuators
    ctrl = env.sim.ctrl[:, env.action_term.actuator_ids]
    assert torch.allclose(ctrl.float(), torch.stack([lim[:, 0], lim.mean(1), lim[:, 1]]), atol=1e-6)


def test_task_space_robot_stands_on_its_box_centre_springs():
    """a = 0 puts every foot target at the box centre, 0.24 m below the thigh joint. The four Cartesian springs
    (Kp = 500 N/m) then carry the body: base height = 0.24 + foot radius - m g / (4 Kp)."""
    still = {"task.reset.joint_pos_noise_rad": [0, 0], "task.reset.base_lin_vel_noise_m_s": [0, 0],
             "task.reset.base_ang_vel_noise_rad_s": [0, 0], "robot.init_base_height_m": 0.26}
    env = LocomotionEnv(make_env_cfg(robot="a1", num_envs=2, **{"sim.num_threads": 1, "task.actions.kind": "task_space",
                                                                **still}))
    for _ in range(int(5.0 / env.step_dt)):
        _, _, _, ex = env.step(torch.zeros(2, 12))
        assert not ex["terminated"].any()
    expected = 0.24 + 0.02 - env.info.total_mass_kg * 9.81 / (4 * 500.0)
    assert env.state.foot_contact.all()
    assert env.state.base_pos_w[:, 2].mean().item() == pytest.approx(expected, abs=0.01)


def test_cpg_trots_diagonal_pairs_and_lifts_the_swing_feet():
    from locomotion.terms.observations import ObsTermCfg
    cfg = make_env_cfg(robot="go1", num_envs=1, **{"sim.num_threads": 1, "task.actions.kind": "cpg"})
    cfg.task.observations.policy.terms["cpg_phase"] = ObsTermCfg()
    env = LocomotionEnv(cfg)
    assert env.num_actions == 16 and env.get_observations()["policy"].shape[1] == 48 + 4 + 8
    term = env.action_term
    p0 = term.phase.clone()
    env.step(torch.zeros(1, 16))
    advance = torch.remainder(term.phase - p0, 2 * math.pi)
    assert torch.allclose(advance, torch.full((1, 4), 2 * math.pi * 2.0 * env.step_dt), atol=1e-5)
    assert term.phase[0, 0] == term.phase[0, 3] and term.phase[0, 1] == term.phase[0, 2]  # FR+RL, FL+RR
    swing = torch.sin(term.phase[0]) > 0
    lift = term.target_b[0, :, 2] - term.home_b[:, 2]
    assert torch.all(lift[swing] > 0) and torch.all(lift[~swing] == 0)


def test_cpg_without_frequency_offsets_locks_the_phases_and_takes_residuals_only():
    cfg = make_env_cfg(robot="go1", num_envs=2, **{"sim.num_threads": 1, "task.actions.kind": "cpg",
                                                    "task.actions.max_frequency_offset_hz": 0.0})
    env = LocomotionEnv(cfg)
    assert env.num_actions == 12  # 3 foot residuals per leg, no frequency offsets
    term = env.action_term
    p0 = term.phase.clone()
    action = torch.ones(2, 12)
    action[1] = -1.0
    env.step(action)
    advance = torch.remainder(term.phase - p0, 2 * math.pi)
    assert torch.allclose(advance, torch.full((2, 4), 2 * math.pi * 2.0 * env.step_dt), atol=1e-5)  # whatever a is
    stance = torch.sin(term.phase) <= 0
    shift = term.target_b - term.home_b
    for env_id, sign in ((0, 1.0), (1, -1.0)):
        legs = stance[env_id]
        assert torch.allclose(shift[env_id, legs], torch.full_like(shift[env_id, legs], sign * term.residual_m))


# ---------------------------------------------------------------- each kind's config: a tagged union on kind

KIND_FIELDS = {
    "joint_position": ["scale", "clip"],
    "joint_range": [],
    "torque": [],
    "task_space": ["cartesian_kp", "cartesian_kd", "cartesian_gravity_compensation"],
    "task_space_ik": ["ik_iterations"],
    "cpg": ["ik_iterations", "base_frequency_hz", "max_frequency_offset_hz", "swing_height_m", "residual_scale_m"],
}


@pytest.mark.parametrize("kind", list(KIND_FIELDS))
def test_each_kind_is_typed_as_its_own_config_with_only_its_fields(kind):
    cfg = load_env_cfg(make_env_cfg(num_envs=1, **{"task.actions.kind": kind}))
    a = cfg.task.actions
    assert type(a) is ACTIONS[kind].Cfg and a == ACTIONS[kind].Cfg() and a.kind == kind
    assert [f.name for f in dataclasses.fields(a)] == ["kind"] + KIND_FIELDS[kind]


def test_the_flat_form_of_before_is_every_kinds_fields_side_by_side():
    assert sorted(FLAT_FIELDS) == sorted({"kind"} | {f for fs in KIND_FIELDS.values() for f in fs})


@pytest.mark.parametrize("kind, key, takes", [
    ("joint_position", "cartesian_kp", "scale, clip"),
    ("torque", "clip", "no fields"),
    ("cpg", "scale", ", ".join(KIND_FIELDS["cpg"])),
])
def test_a_field_of_another_kind_is_a_one_line_error_naming_the_kinds_fields(kind, key, takes):
    with pytest.raises(ConfigError) as e:
        load_env_cfg(make_env_cfg(num_envs=1, **{"task.actions.kind": kind, f"task.actions.{key}": 0.5}))
    assert str(e.value) == f"task.actions.{key}: not a field of action kind {kind}; it takes: {takes}"


def test_a_kinds_field_is_set_on_the_command_line_without_a_plus():
    from locomotion.learn.ppo.ppo import validate_train
    from locomotion.schemas import make_train_cfg
    cfg = make_train_cfg(["task.actions.kind=cpg", "task.actions.swing_height_m=0.03"])
    validate_train(cfg)
    a = to_typed(cfg).task.actions
    assert type(a) is CPGCfg and a.swing_height_m == 0.03 and a.base_frequency_hz == 2.0


@pytest.mark.parametrize("card, cfg_type, values", [
    ("hexapod_directions", CPGCfg, {"base_frequency_hz": 2.5, "max_frequency_offset_hz": 0.0,
                                    "swing_height_m": 0.03, "residual_scale_m": 0.025, "ik_iterations": 6}),
    ("go1_flat", JointPositionCfg, {"scale": None, "clip": 100.0}),
])
def test_a_pretrained_cards_flat_action_config_loads_as_its_kinds_config(card, cfg_type, values):
    """The cards' configs (config.yaml, and the one inside the checkpoint) were saved with one ActionCfg for
    every kind; each loads as its kind's own config, the other kinds' fields dropped (they were ignored)."""
    from locomotion import pretrained
    from locomotion.envcfg import validate_env
    from locomotion.learn.io.policy import run_config
    from locomotion.learn.ppo.ppo import TrainCfg
    saved = OmegaConf.load(pretrained.directory(card) / "config.yaml")
    assert sorted(saved.task.actions) == sorted(FLAT_FIELDS)
    from_yaml = OmegaConf.merge(OmegaConf.structured(TrainCfg), saved)
    validate_env(from_yaml)
    for typed in (to_typed(from_yaml), run_config(pretrained.checkpoint(card))):  # validated; typed directly
        a = typed.task.actions
        assert type(a) is cfg_type and {k: getattr(a, k) for k in values} == values


# ---------------------------------------------------------------- a user's kind, named by dotted path

USER_ACTIONS = textwrap.dedent('''
    from dataclasses import dataclass

    import torch

    from locomotion.terms.actions import ActionCfg, ActionTerm


    @dataclass
    class CrouchCfg(ActionCfg):
        kind: str = "my_actions.Crouch"
        gain_rad: float = 0.1


    class Crouch(ActionTerm):
        """One action for every joint: target = homing + gain_rad * clip(a, -1, 1)."""

        Cfg = CrouchCfg

        def __init__(self, cfg, *, info, num_envs, **_):
            super().__init__(cfg, info=info, num_envs=num_envs)
            self.dim, self.gain_rad = 1, cfg.gain_rad
            self.action, self.last_action = torch.zeros(num_envs, 1), torch.zeros(num_envs, 1)
            self.target = self.default.expand(num_envs, -1).clone()

        def process(self, action):
            self.target = self.default + self.gain_rad * self.clip_action(action)

        def targets(self):
            return self.target

        def _reset(self, ids):
            self.target[ids] = self.default


    class Overdrive(ActionTerm):
        """Torques of 1e6 N m times the sign of a: far past every motor's limit."""

        torque_mode = True

        def process(self, action):
            self.clip_action(action)

        def targets(self):
            return 1e6 * torch.sign(self.action)


    class NotATerm:
        pass
''')


@pytest.fixture
def user_actions(tmp_path, monkeypatch):
    (tmp_path / "my_actions.py").write_text(USER_ACTIONS)
    monkeypatch.syspath_prepend(str(tmp_path))
    yield "my_actions"
    sys.modules.pop("my_actions", None)


@pytest.mark.parametrize("sep", [".", ":"])
def test_a_users_action_kind_by_dotted_path_drives_the_position_actuators(user_actions, sep):
    kind = f"{user_actions}{sep}Crouch"
    env = LocomotionEnv(make_env_cfg(num_envs=2, **{"sim.num_threads": 1, "task.actions.kind": kind,
                                                    "task.actions.gain_rad": 0.2}))
    assert type(env.cfg.task.actions).__name__ == "CrouchCfg" and env.cfg.task.actions.gain_rad == 0.2
    assert env.num_actions == 1
    a = torch.tensor([[0.5], [-3.0]])  # the second is clipped to -1
    env.step(a)
    want = env.action_term.default + 0.2 * torch.tensor([[0.5], [-1.0]])
    assert torch.allclose(env.sim.ctrl[:, env.action_term.actuator_ids].float(), want)


def test_a_users_torque_kind_is_held_to_the_motor_limits_by_the_actuator(user_actions):
    env = LocomotionEnv(make_env_cfg(num_envs=1, **{"sim.num_threads": 1, "task.actions.kind": "my_actions.Overdrive"}))
    a = torch.zeros(1, 12)
    a[0, 0], a[0, 2] = 1.0, -1.0
    env.step(a)
    limit = torch.as_tensor(env.info.effort_limits)
    assert env.state.joint_torque[0, 0] == pytest.approx(limit[0].item(), rel=1e-6)
    assert env.state.joint_torque[0, 2] == pytest.approx(-limit[2].item(), rel=1e-6)
    assert env.state.joint_torque[0, 1] == 0.0


@pytest.mark.parametrize("overrides, error", [
    ({"task.actions.kind": "my_actions.Crouch", "task.actions.gain": 0.2},
     "task.actions.gain: not a field of action kind my_actions.Crouch; it takes: gain_rad"),
    ({"task.actions.kind": "my_actions.NotATerm"},
     "task.actions.kind: 'my_actions.NotATerm' is not an ActionTerm subclass (locomotion.terms.actions.ActionTerm)"),
    ({"task.actions.kind": "my_actions.Missing"}, "task.actions.kind: my_actions has no 'Missing'"),
])
def test_a_bad_user_kind_is_a_one_line_error(user_actions, overrides, error):
    with pytest.raises(ConfigError) as e:
        load_env_cfg(make_env_cfg(num_envs=1, **overrides))
    assert str(e.value) == error


def test_the_cross_part_rules_read_a_users_kind(user_actions):
    """validate_env's rules read the kind's class: a user's torque kind has no PD gains to randomize."""
    with pytest.raises(ConfigError) as e:
        load_env_cfg(make_env_cfg(num_envs=1, randomization="teacher", **{"task.actions.kind": "my_actions.Overdrive"}))
    assert str(e.value).startswith("randomization.kp_scale: task.actions.kind=my_actions.Overdrive drives the motors")


def test_a_validated_config_saves_its_kinds_fields_and_loads_back_as_them(tmp_path):
    from locomotion.envcfg import EnvCfg, validate_env
    cfg = make_env_cfg(num_envs=1, **{"task.actions.kind": "task_space", "task.actions.cartesian_kp": 600.0})
    validate_env(cfg)
    OmegaConf.save(cfg, tmp_path / "config.yaml")
    saved = OmegaConf.load(tmp_path / "config.yaml")
    assert dict(saved.task.actions) == {"kind": "task_space", "cartesian_kp": 600.0, "cartesian_kd": 10.0,
                                        "cartesian_gravity_compensation": False}
    back = load_env_cfg(OmegaConf.merge(OmegaConf.structured(EnvCfg), saved))
    assert back.task.actions == TaskSpaceCfg(cartesian_kp=600.0)
