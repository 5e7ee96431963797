"""Privileged observation terms (seed 004 Table 4.3) on contact states built by hand."""
import math

import pytest
import torch

from locomotion.eval import scenarios
from locomotion.terms.observations import ObsTermCfg
from locomotion.env import LocomotionEnv
from locomotion.envcfg import load_env_cfg, make_env_cfg
from locomotion.terms import exteroception
from locomotion.terms import observations as obs_terms

PRIVILEGED = ("foot_contact", "foot_contact_forces", "foot_normals", "leg_contact", "foot_air_time")


def env_with(n=2, **overrides):
    cfg = make_env_cfg(num_envs=n, **{"sim.num_threads": 1, "task.reset.joint_pos_noise_rad": [0, 0],
                                      "task.reset.joint_vel_noise_rad_s": [0, 0], **overrides})
    return LocomotionEnv(cfg)


def lift(env, z_m):
    b = env.info.base_qpos_adr
    qpos = env.sim.qpos.clone()
    qpos[:, b + 2] = z_m
    env.sim.reset(torch.arange(env.num_envs).numpy(), qpos, torch.zeros_like(env.sim.qvel))
    env.state = type(env.state).read(env.sim, env.info, prev_joint_vel=None, dt_policy=env.step_dt)


def test_standing_robot_feet_carry_its_weight_on_flat_ground():
    env = env_with()
    for _ in range(100):
        env.step(torch.zeros(2, 12))
    assert obs_terms.foot_contact(env).eq(1).all()
    f = obs_terms.foot_contact_forces(env).reshape(2, 4, 3)
    assert f[..., 2].sum(1) == pytest.approx([env.info.total_mass_kg * 9.81] * 2, rel=0.05)
    assert torch.allclose(exteroception.foot_normals(env), torch.tensor([0.0, 0.0, 1.0]).repeat(2, 4))
    assert exteroception.leg_contact(env).eq(0).all()
    assert obs_terms.foot_air_time(env).eq(0).all()


def test_robot_in_the_air_has_no_contacts_and_its_air_time_counts_up():
    env = env_with()
    lift(env, 2.0)
    for _ in range(10):
        env.step(torch.zeros(2, 12))
    assert obs_terms.foot_contact(env).eq(0).all()
    assert obs_terms.foot_contact_forces(env).abs().max() == 0.0
    assert torch.allclose(obs_terms.foot_air_time(env), torch.full((2, 4), 10 * env.step_dt), atol=1e-5)


def test_robot_sunk_into_the_ground_reports_thigh_and_shank_contacts():
    env = env_with()
    lift(env, 0.03)  # the trunk at 3 cm: every thigh and shank capsule reaches into the floor
    c = exteroception.leg_contact(env)
    assert c.shape == (2, 8) and c.eq(1).all()


def test_foot_normals_follow_the_slope_under_each_foot():
    cfg = load_env_cfg(make_env_cfg(num_envs=1, **{"sim.num_threads": 1}))
    t = scenarios._tile_cfg(cfg, "pyramid_slope", 1.0)  # rise/run 0.4 on the flanks
    env = scenarios._make_env(cfg, 1, t, duration_s=1.0, seed=0, threads=1)
    centre = torch.as_tensor(env.terrain.origins_w[0, 0, :2], dtype=torch.float32)
    env.place(torch.arange(1), centre[None] + torch.tensor([[2.5, 0.0]]), torch.zeros(1))  # the +x flank
    n = exteroception.foot_normals(env).reshape(4, 3)
    expected = torch.tensor([0.4, 0.0, 1.0]) / math.sqrt(1.16)  # the ground falls away towards +x
    assert torch.allclose(n, expected.expand(4, 3), atol=1e-3)


def test_privileged_terms_enter_the_critic_only():
    cfg = make_env_cfg(task="rough_teacher", num_envs=2, **{"sim.num_threads": 1})
    env = LocomotionEnv(cfg)
    policy, critic = env.obs_manager.term_slices("policy"), env.obs_manager.term_slices("critic")
    for name in PRIVILEGED:
        assert name in critic and name not in policy
    assert critic["height_scan_feet"].stop - critic["height_scan_feet"].start == 4 * 52
    assert policy["height_scan_feet"].stop - policy["height_scan_feet"].start == 4 * 52
