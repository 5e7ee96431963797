"""Domain randomization writes per-sim model fields that change the physics; history terms shift."""
import numpy as np
import torch

from locomotion.terms.observations import ObsTermCfg
from locomotion.env import LocomotionEnv
from locomotion.envcfg import make_env_cfg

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


def test_physical_parameters_are_redrawn_when_an_env_resets():
    env = LocomotionEnv(make_env_cfg(num_envs=4, **{"sim.num_threads": 1, **DR}))
    before = env.randomization.params.clone()
    env._reset_envs(torch.tensor([1]))
    after = env.randomization.params
    assert torch.equal(after[[0, 2, 3]], before[[0, 2, 3]])  # the others keep theirs
    assert (after[1] != before[1]).all()  # every entry of env 1 is drawn anew
    m = env.sim.batch.get_model(1)
    assert np.isclose(m.geom_friction[0, 0], after[1, 0].item())
    assert np.isclose(m.body_mass[env.info.base_body_id], env.model.body_mass[env.info.base_body_id] + after[1, 2].item())


def test_a_motor_strength_of_half_halves_the_saturated_torque():
    tau = []
    for strength in (1.0, 0.5):
        env = LocomotionEnv(make_env_cfg(num_envs=2, **{"sim.num_threads": 1,
                                                         "randomization.motor_strength": [strength, strength]}))
        env.step(torch.full((2, 12), 50.0))  # targets 12.5 rad off: every actuator saturates
        tau.append(env.state.joint_torque.abs().amax(0))
    assert torch.all(tau[0] > 0)
    assert torch.allclose(tau[1], 0.5 * tau[0], rtol=1e-5)
