"""`history_length` on any observation term: the manager's ring buffer, newest first, restarted with an
episode; configs and checkpoints from before it (the `*_history` term classes) load as the new form."""

import pytest
import torch

from locomotion.env import LocomotionEnv
from locomotion.envcfg import make_env_cfg

ROLLING = {"task.terminations.base_too_low.params.min_height_m": -1.0,  # nothing ends an episode here
           "task.terminations.bad_orientation.params.max_roll_rad": 10.0,
           "task.terminations.bad_orientation.params.max_pitch_rad": 10.0}


def _env(**overrides):
    env = LocomotionEnv(make_env_cfg(num_envs=3, **{"sim.num_threads": 1, **overrides}))
    env.set_observation_noise(False)
    return env


def test_any_term_keeps_its_last_values_newest_first_and_a_restart_refills_only_that_env():
    env = _env(**{"task.observations.policy.terms.base_lin_vel.history_length": 3})
    col = env.obs_manager.term_slices("policy")["base_lin_vel"]
    scale = env.cfg.task.observations["policy"].terms["base_lin_vel"].scale
    seen = [env.state.base_lin_vel_b.clone()]
    gen = torch.Generator().manual_seed(0)
    for _ in range(4):
        obs, *_ = env.step(0.3 * torch.randn(3, env.num_actions, generator=gen))
        seen.append(env.state.base_lin_vel_b.clone())
    h = obs["policy"][:, col].reshape(3, 3, 3) / scale
    torch.testing.assert_close(h, torch.stack(seen[::-1][:3], 1))  # t, t-1, t-2
    before = env.get_observations()["policy"][:, col].clone()
    env.restart(torch.tensor([1]))
    after = env.get_observations()["policy"][:, col]
    now = env.state.base_lin_vel_b[1] * scale
    torch.testing.assert_close(after[1].reshape(3, 3), now.expand(3, 3))  # its first state, three times
    assert torch.equal(after[[0, 2]], before[[0, 2]])  # the other envs' histories did not move


def test_a_config_naming_the_old_history_terms_loads_as_history_length_and_observes_the_same():
    old_form = {"task.observations.critic.terms.joint_pos_rel_history.params": {"length": 3},
                "task.observations.critic.terms.action_history": {}}  # the class's default length, 2
    new_form = {"task.observations.critic.terms.joint_pos_rel_history": {"func": "joint_pos_rel", "history_length": 3},
                "task.observations.critic.terms.action_history": {"func": "last_action", "history_length": 2}}
    old, new = _env(**ROLLING, **old_form), _env(**ROLLING, **new_form)
    t = old.cfg.task.observations["critic"].terms
    assert (t["joint_pos_rel_history"].func, t["joint_pos_rel_history"].history_length) == ("joint_pos_rel", 3)
    assert t["joint_pos_rel_history"].params == {} and t["action_history"].history_length == 2
    gen = torch.Generator().manual_seed(1)
    actions = [0.3 * torch.randn(3, old.num_actions, generator=gen) for _ in range(4)]
    for a in actions:
        o, *_ = old.step(a)
        n, *_ = new.step(a)
        assert torch.equal(o["critic"], n["critic"])
    h = o["critic"][:, old.obs_manager.term_slices("critic")["action_history"]].reshape(3, 2, -1)
    torch.testing.assert_close(h, torch.stack([actions[-1], actions[-2]], 1))


def test_a_shipped_cards_stored_config_loads_as_the_new_form_with_the_same_columns():
    """student_rough's checkpoint names joint_pos_rel_history (length 3) and friends; loaded, it is the new form,
    and the conf/ preset that now writes history_length lays out exactly the checkpoint's columns."""
    from locomotion import pretrained
    from locomotion.learn.io.checkpoints import stored_config
    from locomotion.learn.io.policy import run_config
    from locomotion.terms.observations import check_same_layout
    ckpt = pretrained.checkpoint("teacher_rough")
    stored = stored_config(ckpt)["task"]["observations"]["policy"]
    assert stored["terms"]["joint_pos_rel_history"]["params"] == {"length": 3}  # the old form, on disk
    typed = run_config(ckpt).task.observations["policy"].terms
    assert (typed["joint_pos_rel_history"].func, typed["joint_pos_rel_history"].history_length) == ("joint_pos_rel", 3)
    assert (typed["action_history"].func, typed["action_history"].history_length) == ("last_action", 2)
    preset = make_env_cfg(task="rough_teacher").task.observations.policy
    check_same_layout("task.observations.policy", preset, stored, whose="the card's")  # raises if not


@pytest.mark.parametrize("length,message", [(-1, r"must be an integer in \[0, 50\], got -1"),
                                            (51, r"must be an integer in \[0, 50\], got 51")])
def test_a_bad_history_length_is_one_line_naming_it(length, message):
    from locomotion.errors import ConfigError
    with pytest.raises(ConfigError, match=rf"^task\.observations\.policy\.terms\.joint_vel\.history_length: {message}$"):
        _env(**{"task.observations.policy.terms.joint_vel.history_length": length})
