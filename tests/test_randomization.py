"""Domain randomization writes per-sim model fields that change the physics; history terms shift. The field
and draw checks run on the tiny robot (tests/tiny_robot.py), the physics ones on the Go1."""
import numpy as np
import torch

from locomotion.terms.observations import ObsTermCfg
from locomotion.env import LocomotionEnv
from locomotion.envcfg import make_env_cfg
from tests.tiny_robot import NUM_JOINTS, NUM_LEGS

DR = {"randomization.friction": [0.3, 1.2], "randomization.motor_strength": [0.5, 1.0],
      "randomization.added_base_mass_kg": [-1.0, 1.0], "randomization.com_offset_m": [-0.02, 0.02],
      "randomization.kp_scale": [0.8, 1.2], "randomization.kd_scale": [0.8, 1.2]}


def test_randomized_fields_are_drawn_per_env_within_range_and_used_by_mujoco():
    env = LocomotionEnv(make_env_cfg(num_envs=16, **{"sim.num_threads": 1, **DR}))
    p = env.randomization.params
    assert torch.all((p[:, 0] >= 0.3) & (p[:, 0] <= 1.2)) and p[:, 0].std() > 0.05
    b = env.info.base_body_id
    for i in (0, 7):
        m = env.sim.batch.get_model(i)
        assert np.isclose(m.geom_friction[0, 0], p[i, 0].item())
        assert np.isclose(m.body_mass[b], env.model.body_mass[b] + p[i, 2].item())
        a = env.info.actuator_ids[0]
        assert np.isclose(m.actuator_forcerange[a, 1], env.model.actuator_forcerange[a, 1] * p[i, 1].item())
        assert np.isclose(m.actuator_gainprm[a, 0], env.info.kp[0] * p[i, 6].item())
        assert np.isclose(m.actuator_biasprm[a, 1], -m.actuator_gainprm[a, 0])
        assert np.isclose(m.actuator_biasprm[a, 2], env.model.actuator_biasprm[a, 2] * p[i, 7].item())  # -kd
        np.testing.assert_allclose(m.body_ipos[b], env.model.body_ipos[b] + p[i, 3:6].numpy(), atol=1e-7)
    # the heavier robot presses harder on the ground: the physics reads the per-sim mass
    for _ in range(60):
        env.step(torch.zeros(16, 12))
    fz = env.state.foot_force_w[..., 2].sum(1)
    mass = env.info.total_mass_kg + p[:, 2]
    assert torch.corrcoef(torch.stack([fz, mass]))[0, 1] > 0.9


def test_latency_delays_the_new_targets_by_whole_substeps():
    env = LocomotionEnv(make_env_cfg(num_envs=2, **{"sim.num_threads": 1, "randomization.action_latency_steps": [0, 0],
                                                     "task.reset.joint_vel_noise_rad_s": [0, 0], "task.reset.joint_pos_noise_rad": [0, 0]}))
    env.randomization.latency_steps[:] = torch.tensor([0, 3])
    a = torch.zeros(2, 12)
    a[:, 2] = 2.0  # a large knee step
    q0 = env.sim.qpos[:, env.info.qpos_adr[2]].clone()
    env.step(a)
    moved = (env.sim.qpos[:, env.info.qpos_adr[2]] - q0).abs()
    assert moved[0] > 2 * moved[1]  # the delayed env had one substep on the new target, the other four


def test_pushes_kick_the_base_at_their_interval():
    still = {"sim.num_threads": 1, "task.reset.base_lin_vel_noise_m_s": [0, 0],
             "task.reset.base_ang_vel_noise_rad_s": [0, 0], "task.reset.joint_vel_noise_rad_s": [0, 0], "task.reset.joint_pos_noise_rad": [0, 0]}

    def speeds(**push):
        env = LocomotionEnv(make_env_cfg(num_envs=8, **still, **push))
        out = []
        for _ in range(8):
            env.step(torch.zeros(8, 12))
            out.append(torch.linalg.norm(env.state.base_lin_vel_w[:, :2], dim=1).max().item())
        return out

    calm = speeds()
    pushed = speeds(**{"randomization.push_interval_s": 0.1, "randomization.push_velocity_m_s": 1.0})
    assert pushed[:4] == calm[:4]  # the same motion until the first interval (0.1 s = 5 policy steps) is over
    assert max(pushed[4:6]) > max(calm[4:6]) + 0.3  # then the kick, against the unpushed baseline


def test_history_terms_hold_the_last_steps_newest_first():
    cfg = make_env_cfg(num_envs=3, **{"sim.num_threads": 1})
    cfg.task.observations.critic.terms["action_history"] = ObsTermCfg(params={"length": 2})
    cfg.task.observations.critic.terms["randomized_params"] = ObsTermCfg()
    cfg.task.observations.critic.terms["joint_pos_rel_history"] = ObsTermCfg(params={"length": 3})
    env = LocomotionEnv(cfg)
    a1, a2 = torch.full((3, 12), 0.1), torch.full((3, 12), -0.2)
    env.step(a1)
    obs, *_ = env.step(a2)
    sl = env.obs_manager.term_slices("critic")["action_history"]
    h = obs["critic"][:, sl].reshape(3, 2, 12)
    assert torch.allclose(h[:, 0], a2) and torch.allclose(h[:, 1], a1)
    assert obs["critic"][:, env.obs_manager.term_slices("critic")["joint_pos_rel_history"]].shape == (3, 36)


def test_physical_parameters_are_redrawn_when_an_env_resets(tiny_env_cfg):
    env = LocomotionEnv(tiny_env_cfg(num_envs=4, **DR))
    before = env.randomization.params.clone()
    env._reset_envs(torch.tensor([1]))
    after = env.randomization.params
    assert torch.equal(after[[0, 2, 3]], before[[0, 2, 3]])  # the others keep theirs
    assert (after[1] != before[1]).all()  # every entry of env 1 is drawn anew
    m = env.sim.batch.get_model(1)
    assert np.isclose(m.geom_friction[0, 0], after[1, 0].item())
    assert np.isclose(m.body_mass[env.info.base_body_id], env.model.body_mass[env.info.base_body_id] + after[1, 2].item())


def test_a_motor_strength_of_half_halves_the_saturated_torque(tiny_env_cfg):
    tau = []
    for strength in (1.0, 0.5):
        env = LocomotionEnv(tiny_env_cfg(num_envs=2, **{"randomization.motor_strength": [strength, strength]}))
        env.step(torch.full((2, NUM_JOINTS), 50.0))  # targets 12.5 rad off: every actuator saturates
        tau.append(env.state.joint_torque.abs().amax(0))
    assert torch.all(tau[0] > 0)
    assert torch.allclose(tau[1], 0.5 * tau[0], rtol=1e-5)


# --- the robot's model beyond the base, per-joint motor strength, the IMU's bias (issue #62) ---

STILL = {"sim.num_threads": 1, "task.reset.joint_vel_noise_rad_s": [0, 0], "task.reset.joint_pos_noise_rad": [0, 0],
         "task.reset.base_lin_vel_noise_m_s": [0, 0], "task.reset.base_ang_vel_noise_rad_s": [0, 0]}
KNEE = 2  # FR calf


def _env(n=2, make_cfg=make_env_cfg, **rz):
    return LocomotionEnv(make_cfg(num_envs=n, **STILL, **{f"randomization.{k}": v for k, v in rz.items()}))


def _knee_speed_after_one_substep(env, v0=4.0):
    """Every world from the same state, the knee spinning at v0 rad/s, PD holding the current pose: the knee's
    speed one physics substep later."""
    dof = env.info.qvel_adr[KNEE]
    env.sim.qvel[:, dof] = v0
    env.sim.batch.forward(None)
    env.sim.step(1)
    return env.sim.qvel[:, dof].clone()


def test_model_terms_reach_each_worlds_compiled_model(tiny_env_cfg):
    rz = {"link_mass_scale": [0.8, 1.2], "link_inertia_scale": [0.7, 1.3], "joint_friction_loss_Nm": [0.0, 0.3],
          "joint_damping_Nms_rad": [0.0, 1.0], "joint_armature_scale": [0.5, 2.0]}
    env = _env(4, tiny_env_cfg, **rz)
    dr, m0 = env.randomization, env.model
    links, dofs = dr._links, env.info.qvel_adr
    assert env.info.base_body_id not in links and len(links) == 3 * NUM_LEGS  # thigh, shin and foot per leg
    for i in range(4):
        m = env.sim.batch.get_model(i)
        d = {k: v[i].numpy() for k, v in dr.model_draws.items()}
        np.testing.assert_allclose(m.body_mass[links], m0.body_mass[links] * d["link_mass_scale"], rtol=1e-6)
        np.testing.assert_allclose(m.body_inertia[links], m0.body_inertia[links] * d["link_inertia_scale"][:, None], rtol=1e-6)
        np.testing.assert_allclose(m.dof_frictionloss[dofs], d["joint_friction_loss_Nm"], rtol=1e-6)
        np.testing.assert_allclose(m.dof_damping[dofs], d["joint_damping_Nms_rad"], rtol=1e-6)
        np.testing.assert_allclose(m.dof_armature[dofs], m0.dof_armature[dofs] * d["joint_armature_scale"], rtol=1e-6)
        assert m.body_mass[env.info.base_body_id] == m0.body_mass[env.info.base_body_id]
    for k, (lo, hi) in rz.items():
        draws = dr.model_draws[k]
        assert draws.min() >= lo and draws.max() <= hi and draws.std() > 0.1 * (hi - lo), k
    before = dr.model_draws["joint_armature_scale"].clone()
    env.reset_all()  # a reset draws again
    assert not torch.equal(before, dr.model_draws["joint_armature_scale"])


def test_joint_damping_friction_and_rotor_inertia_slow_a_spinning_knee():
    def speed(**rz):
        return _knee_speed_after_one_substep(_env(**rz))[0].item()

    free = speed(joint_damping_Nms_rad=[0.0, 0.0], joint_friction_loss_Nm=[0.0, 0.0])
    assert speed(joint_damping_Nms_rad=[1.0, 1.0], joint_friction_loss_Nm=[0.0, 0.0]) < free - 0.05
    assert speed(joint_damping_Nms_rad=[0.0, 0.0], joint_friction_loss_Nm=[0.3, 0.3]) < free - 0.05
    # a heavier rotor or heavier links: the same PD torque decelerates the knee less (speed stays higher)
    light = speed(joint_armature_scale=[0.1, 0.1])
    assert speed(joint_armature_scale=[2.0, 2.0]) > light + 0.05
    assert speed(link_inertia_scale=[1.5, 1.5]) > speed(link_inertia_scale=[0.5, 0.5]) + 0.01


def test_heavier_links_press_harder_on_the_ground():
    def stance_force_n(scale):
        env = _env(link_mass_scale=[scale, scale])
        for _ in range(60):
            env.step(torch.zeros(2, 12))
        return env.state.foot_force_w[..., 2].sum(1).mean().item(), env

    light, env = stance_force_n(0.5)
    heavy, _ = stance_force_n(1.5)
    legs_kg = float(env.model.body_mass[env.randomization._links].sum())
    assert abs((heavy - light) - legs_kg * 9.81) < 0.15 * legs_kg * 9.81


def test_motor_strength_per_joint_draws_each_actuators_torque_limit(tiny_env_cfg):
    env = _env(4, tiny_env_cfg, motor_strength=[0.6, 1.2], motor_strength_per_joint=True)
    a = env.info.actuator_ids
    for i in range(4):
        m = env.sim.batch.get_model(i)
        s = env.randomization.model_draws["motor_strength"][i].numpy()
        np.testing.assert_allclose(m.actuator_forcerange[a, 1], env.model.actuator_forcerange[a, 1] * s, rtol=1e-6)
        assert s.std() > 0.05  # joints of one robot differ
    one = _env(4, tiny_env_cfg, motor_strength=[0.6, 1.2]).randomization.model_draws["motor_strength"]
    assert torch.all(one.std(1) == 0)  # the default: one scale per robot


def test_imu_bias_offsets_the_policys_gyro_and_gravity_and_leaves_the_critic_exact(tiny_env_cfg):
    cfg = tiny_env_cfg(num_envs=3, **STILL, **{"randomization.imu_gyro_bias_rad_s": [-0.2, 0.2],
                                                "randomization.imu_gravity_bias": [-0.05, 0.05]})
    for t in cfg.task.observations.policy.terms.values():
        t.noise = 0.0  # only the bias
    env = LocomotionEnv(cfg)
    obs = env.get_observations()
    pol, cri = env.obs_manager.term_slices("policy"), env.obs_manager.term_slices("critic")
    bias = env.randomization.imu_bias
    assert bias[:, :3].abs().max() > 0.02 and bias.std(0).min() > 0
    gyro = (obs["policy"][:, pol["base_ang_vel"]] - obs["critic"][:, cri["base_ang_vel"]]) / 0.25
    grav = obs["policy"][:, pol["projected_gravity"]] - obs["critic"][:, cri["projected_gravity"]]
    torch.testing.assert_close(gyro, bias[:, :3], atol=1e-5, rtol=0)
    torch.testing.assert_close(grav, bias[:, 3:], atol=1e-6, rtol=0)
    env.set_observation_noise(False)  # evaluation: an ideal sensor
    obs, *_ = env.step(torch.zeros(3, NUM_JOINTS))
    torch.testing.assert_close(obs["policy"][:, pol["base_ang_vel"]], obs["critic"][:, cri["base_ang_vel"]])


def test_bad_model_ranges_are_refused_naming_the_key():
    from locomotion.envcfg import load_env_cfg
    from locomotion.errors import ConfigError

    for key, value, says in (("joint_damping_Nms_rad", [-0.1, 0.5], "outside the allowed"),
                             ("joint_friction_loss_Nm", [0.3, 0.1], "min 0.3 > max 0.1"),
                             ("link_inertia_scale", [0.0, 1.2], "must be > 0"),
                             ("imu_gravity_bias", [0.1, -0.1], "min 0.1 > max -0.1")):
        try:
            load_env_cfg(make_env_cfg(num_envs=2, **{f"randomization.{key}": value}))
        except ConfigError as e:
            assert f"randomization.{key}" in str(e) and says in str(e) and "\n" not in str(e)
        else:
            raise AssertionError(f"{key}={value} was accepted")


def test_armature_as_a_value_replaces_the_mjcfs_and_cannot_be_given_with_a_scale():
    from locomotion.envcfg import load_env_cfg
    from locomotion.errors import ConfigError

    env = _env(2, joint_armature_kg_m2=[0.03, 0.03])
    assert np.allclose(env.sim.batch.get_model(1).dof_armature[env.info.qvel_adr], 0.03)
    try:
        load_env_cfg(make_env_cfg(num_envs=2, **{"randomization.joint_armature_kg_m2": [0.01, 0.02],
                                                 "randomization.joint_armature_scale": [0.5, 2.0]}))
    except ConfigError as e:
        assert str(e).startswith("randomization.joint_armature_kg_m2: give joint_armature_scale or")
    else:
        raise AssertionError("both armature entries were accepted")


def test_the_default_preset_serves_every_action_space_and_a_strict_one_refuses():
    from locomotion.envcfg import load_env_cfg
    from locomotion.errors import ConfigError

    for kind, off in (("torque", ("kp_scale", "kd_scale")), ("task_space", ("kp_scale", "kd_scale",
                                                                           "action_latency_steps"))):
        cfg = load_env_cfg(make_env_cfg(num_envs=2, randomization="robust", **{"task.actions.kind": kind}))
        for k in off:
            assert getattr(cfg.randomization, k) is None, (kind, k)
        assert cfg.randomization.motor_strength == [0.9, 1.1] and cfg.randomization.push_interval_s == 10.0
    assert load_env_cfg(make_env_cfg(num_envs=2, randomization="robust")).randomization.kp_scale == [0.9, 1.1]
    try:
        load_env_cfg(make_env_cfg(num_envs=2, randomization="teacher", **{"task.actions.kind": "torque"}))
    except ConfigError as e:
        assert str(e).startswith("randomization.kp_scale: task.actions.kind=torque drives the motors directly")
    else:
        raise AssertionError("kp_scale with torque actions was accepted")
