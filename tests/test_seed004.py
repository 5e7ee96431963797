"""Seed 004's teacher as written (+experiment=teacher_seed004): Table 4.1's proprioception with the 16-dim
CPG-modulated action, Tables 4.2-4.3's heights and privileged state as actor inputs through encoders."""

import math

import pytest
import torch
from omegaconf import OmegaConf, open_dict
from tensordict import TensorDict

from locomotion.env import LocomotionEnv
from locomotion.envcfg import to_typed
from locomotion.errors import ConfigError
from locomotion.learn.ppo.encoders import ActorEncoderCfg, EncodersActor
from locomotion.learn.ppo.ppo import rsl_rl_cfg, validate_train
from locomotion.schemas import make_train_cfg
from locomotion.terms import observations as obs_terms
from locomotion.terms.actions import CPGJointAction
from locomotion.terms.exteroception import ground_friction

SMALL = ["num_envs=2", "sim.num_threads=1", "terrain=flat"]


@pytest.fixture(scope="module")
def cfg():
    return make_train_cfg(["+experiment=teacher_seed004", *SMALL])


@pytest.fixture(scope="module")
def env(cfg):
    return LocomotionEnv(to_typed(cfg))


def test_observation_groups_have_the_tables_dims_and_the_action_is_16(env):
    obs = env.get_observations()
    assert obs["policy"].shape == (2, 3 + 3 + 3 + 3 + 12 + 12 + 3 * 12 + 2 * 12 + 2 * 16 + 8)  # Table 4.1: 136
    assert obs["heights"].shape == (2, 4 * 52)  # Table 4.2
    assert obs["privileged"].shape == (2, 4 + 4 * 3 + 4 * 3 + 1 + 4 + 4 + 4)  # Table 4.3: 41
    assert env.num_actions == 16 and env.cfg.robot.name == "anymal_c"


def test_a_cpg_phase_advances_at_the_base_frequency_plus_its_offset_and_is_observed_as_sin_cos(env):
    env.reset_all()
    term = env.action_term
    f0, df = term.f0, term.df
    p0 = term.phase.clone()
    a = torch.zeros(2, 16)
    a[:, :4] = torch.tensor([0.5, -1.0, 0.0, 0.25])  # frequency offsets, one per leg
    env.step(a)
    expected = 2 * math.pi * (f0 + df * a[:, :4]) * env.step_dt
    torch.testing.assert_close(torch.remainder(term.phase - p0, 2 * math.pi), expected, atol=1e-5, rtol=0)
    sin_cos = obs_terms.cpg_phase(env)
    torch.testing.assert_close(sin_cos, torch.cat([torch.sin(term.phase), torch.cos(term.phase)], dim=1))
    assert torch.equal(env.get_observations()["policy"][:, -8:], sin_cos)


def test_the_12_joint_actions_are_residuals_on_the_patterns_joint_angles(env):
    env.reset_all()
    term = env.action_term
    a = torch.zeros(2, 16)
    a[0, 4:] = torch.linspace(-1.0, 1.0, 12)
    env.step(a)
    residual = term.q_target - term.q_ik
    torch.testing.assert_close(residual, term.residual_rad * a[:, 4:], atol=1e-6, rtol=0)
    assert term.residual_rad == 0.25


def test_ground_friction_is_the_friction_domain_randomization_drew(env):
    assert env.randomization is not None
    assert obs_terms.TERMS["ground_friction"] is ground_friction  # a name the task's YAML can use
    torch.testing.assert_close(ground_friction(env)[:, 0], env.randomization.params[:, 0])


def test_the_actor_reads_privileged_state_and_heights_through_encoders(cfg, env):
    validate_train(cfg)
    rl = rsl_rl_cfg(to_typed(cfg))
    assert rl["obs_groups"]["actor"] == ["policy", "privileged", "heights"]
    actor_cfg = {k: v for k, v in rl["actor"].items() if k != "class_name"}
    obs = TensorDict(env.get_observations(), batch_size=[2])
    actor = EncodersActor(obs, rl["obs_groups"], "actor", 16, **actor_cfg)
    assert actor.obs_dim == 136 and actor.mlp[0].in_features == 136 + 16 + 32  # proprioception + two latents
    assert set(actor.encoders) == {"privileged", "heights"}
    before = actor(obs)
    moved = obs.clone()
    moved["privileged"] = moved["privileged"] + 1.0
    assert before.shape == (2, 16) and not torch.allclose(actor(moved), before)  # the action reads it


def test_an_encoder_for_a_group_the_task_lacks_is_a_one_line_error():
    bad = make_train_cfg(["+experiment=teacher_seed004", *SMALL])
    with open_dict(bad):
        bad.algo.actor_encoders["nosuch"] = ActorEncoderCfg(latent_dim=4, hidden_dims=[8])
    with pytest.raises(ConfigError) as e:
        validate_train(bad)
    assert str(e.value).startswith("algo.actor_encoders.nosuch: 'nosuch' must be an observation group")


def test_commands_rewards_and_terminations_are_the_rough_teachers(cfg):
    ours = make_train_cfg(["+experiment=teacher_rough", "robot=anymal_c"])
    mine, theirs = OmegaConf.to_container(cfg.task), OmegaConf.to_container(ours.task)
    assert isinstance(mine, dict) and isinstance(theirs, dict)
    for key in ("episode_length_s", "commands", "rewards", "terminations", "clip_reward_at_zero", "reset"):
        assert mine[key] == theirs[key], key
    full = make_train_cfg(["+experiment=teacher_seed004"])  # SMALL swaps the grid for a plane, for speed
    assert full.terrain == ours.terrain and full.randomization == ours.randomization and full.sim == ours.sim


def test_with_the_frequencies_locked_the_action_is_the_12_joint_residuals_alone():
    locked = LocomotionEnv(
        to_typed(make_train_cfg(["+experiment=teacher_seed004", *SMALL, "task.actions.max_frequency_offset_hz=0"]))
    )
    assert locked.num_actions == 12 and locked.get_observations()["policy"].shape == (2, 136 - 2 * 4)
    term = locked.action_term
    assert isinstance(term, CPGJointAction)
    p0 = term.phase.clone()
    locked.step(torch.ones(2, 12))
    advance = torch.remainder(term.phase - p0, 2 * math.pi)
    torch.testing.assert_close(advance, torch.full((2, 4), 2 * math.pi * term.f0 * locked.step_dt), atol=1e-5, rtol=0)
    torch.testing.assert_close(term.q_target - term.q_ik, torch.full((2, 12), term.residual_rad), atol=1e-6, rtol=0)


def test_distill_takes_the_seed004_student_and_refuses_others_in_one_line(cfg, tmp_path):
    from locomotion.envcfg import to_plain_dict
    from locomotion.learn.distill.distill import validate_distill

    ckpt = tmp_path / "model_0.pt"
    torch.save({"actor_state_dict": {}, "iter": 0, "infos": {"config": to_plain_dict(cfg)}}, ckpt)
    good = make_train_cfg([f"teacher={ckpt}", "student_obs=seed004"], config_name="distill")
    validate_distill(good)  # its teacher group is the teacher's policy group; privileged, heights: from its run
    with pytest.raises(ConfigError) as e:  # the rough student's teacher group is teacher_rough's
        validate_distill(make_train_cfg([f"teacher={ckpt}"], config_name="distill"))
    assert str(e.value).startswith("observations.teacher.terms.base_lin_vel: term 0 differs")
    bad = good.copy()
    with open_dict(bad):
        bad.observations["privileged"] = bad.observations.reconstruction
    with pytest.raises(ConfigError) as e:
        validate_distill(bad)
    assert (
        str(e.value)
        == "observations.privileged: comes from the teacher's run (its encoder reads it): remove it from the distill config"
    )
