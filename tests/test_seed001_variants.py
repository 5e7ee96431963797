"""Seed 001's variants as presets: section 4.2's two observation spaces (foot contacts, 63 dims; roll and pitch
for the quaternion, 57 dims, with eq. (4)'s orientation reward) and section 4.5's body-height termination."""

import math

import mujoco
import numpy as np
import pytest
import torch
from omegaconf import DictConfig, OmegaConf

from locomotion.env import LocomotionEnv
from locomotion.envcfg import CONF_DIR
from locomotion.schemas import make_train_cfg
from locomotion.terms import observations as obs_terms
from locomotion.terms import rewards as reward_terms
from locomotion.terms import terminations as term_terms

SMALL = ["num_envs=4", "sim.num_threads=1"]
A1_XML = CONF_DIR.parent / "robots" / "a1" / "a1.xml"


def _env(name: str) -> LocomotionEnv:
    return LocomotionEnv(make_train_cfg([f"+experiment={name}", *SMALL]))


@pytest.fixture(scope="module")
def roll_pitch_env():
    return _env("seed001_roll_pitch")


def test_foot_contact_indicators_make_the_observation_63_dims_ones_where_standing():
    env = _env("seed001_foot_contacts")
    obs = env.get_observations()
    assert obs["policy"].shape == (4, 63) and obs["critic"].shape == (4, 63)
    for _ in range(40):  # settle onto the ground from the spawn height
        env.step(torch.zeros(4, env.num_actions))
    contacts = env.get_observations()["policy"][:, -4:]
    assert torch.equal(contacts, obs_terms.foot_contact(env)) and (contacts == 1.0).all()  # standing: 4 feet down


def test_roll_pitch_replaces_the_quaternion_57_dims(roll_pitch_env):
    env = roll_pitch_env
    assert env.get_observations()["policy"].shape == (4, 57)
    roll, pitch = 0.2, -0.3  # a known orientation: roll about x, then pitch about y (ZYX)
    q_roll = torch.tensor([math.cos(roll / 2), math.sin(roll / 2), 0.0, 0.0])
    q_pitch = torch.tensor([math.cos(pitch / 2), 0.0, math.sin(pitch / 2), 0.0])
    w1, v1 = q_pitch[0], q_pitch[1:]
    w2, v2 = q_roll[0], q_roll[1:]
    q = torch.cat([(w1 * w2 - v1 @ v2)[None], w1 * v2 + w2 * v1 + torch.linalg.cross(v1, v2)])  # q_pitch * q_roll
    env.state.base_quat_w[:] = q
    torch.testing.assert_close(obs_terms.roll_pitch(env)[0], torch.tensor([roll, pitch]), atol=1e-5, rtol=0)


def test_eq_4_reward_is_alpha_times_lateral_speed_and_yaw_rate_squared(roll_pitch_env):
    env = roll_pitch_env
    rewards = env.cfg.task.rewards
    assert rewards["lateral_vel_yaw_rate_sq"].weight == -0.2 and "quat_error" not in rewards
    env.state.base_lin_vel_b[:] = torch.tensor([0.4, 0.3, 0.0])
    env.state.base_ang_vel_b[:] = torch.tensor([0.1, 0.0, -0.5])
    r = reward_terms.lateral_vel_yaw_rate_sq(env)
    assert r == pytest.approx(torch.full((4,), 0.3**2 + 0.5**2))  # v_x and roll rate do not count


def test_roll_pitch_task_is_seed_001s_but_for_the_two_substitutions():
    base = OmegaConf.load(CONF_DIR / "task" / "velocity_seed001.yaml")
    variant = OmegaConf.load(CONF_DIR / "task" / "velocity_seed001_roll_pitch.yaml")
    assert isinstance(base, DictConfig) and isinstance(variant, DictConfig)
    for group in ("policy", "critic"):
        terms = list(base.observations[group].terms)
        swapped = ["roll_pitch" if t == "base_quat" else t for t in terms]
        assert list(variant.observations[group].terms) == swapped
    assert {k: v for k, v in base.rewards.items() if k != "quat_error"} == {
        k: v for k, v in variant.rewards.items() if k != "lateral_vel_yaw_rate_sq"
    }
    for key in ("episode_length_s", "commands", "actions", "reset", "terminations", "clip_reward_at_zero"):
        assert base[key] == variant[key], key


def _a1_leg_length_m() -> float:
    """Thigh joint to foot centre with every joint at 0 (the leg straight down), front-right leg."""
    model = mujoco.MjModel.from_xml_path(str(A1_XML))
    data = mujoco.MjData(model)
    data.qpos[:] = 0.0
    data.qpos[3] = 1.0  # identity base quaternion
    mujoco.mj_kinematics(model, data)
    thigh = data.xanchor[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "FR_thigh_joint")]
    foot = data.site_xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "FR_foot")]
    return float(np.linalg.norm(foot - thigh))


def test_height_termination_is_a_quarter_of_a1s_leg_length_and_ends_low_episodes():
    leg_m = _a1_leg_length_m()
    assert leg_m == pytest.approx(0.400, abs=1e-6)
    cfg = make_train_cfg(["+experiment=seed001_height_termination", *SMALL])
    min_m = cfg.task.terminations.base_too_low.params.min_height_m
    assert min_m == pytest.approx(0.25 * leg_m) and 0.22 * leg_m <= min_m <= 0.28 * leg_m
    env = LocomotionEnv(cfg)
    h = env.base_height_m()
    assert not term_terms.base_too_low(env, min_height_m=min_m).any()  # spawned standing
    env.state.base_pos_w[:, 2] -= h - 0.09  # 0.09 m above the ground: below 25 %, above 22 %
    assert term_terms.base_too_low(env, min_height_m=min_m).all()
