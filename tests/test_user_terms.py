"""A researcher's own term lives in their own file and is named in YAML by a dotted path
(`module.path:name`, docs/architecture.md); nothing in the package's TERMS tables changes."""

import csv
import sys
import textwrap

import pytest
import torch

USER_MODULE = textwrap.dedent('''
    import torch

    CALLS = []


    def foot_slip(env, speed_scale: float = 1.0):
        """Horizontal speed of feet in contact (a slip penalty), counted each call."""
        CALLS.append(env.num_envs)
        return torch.ones(env.num_envs) * speed_scale


    class steps_in_episode:
        """A stateful observation: policy steps since the episode began, zeroed by reset(ids)."""

        def __init__(self, env, scale: float = 1.0):
            self.count = torch.zeros(env.num_envs, 1)
            self.scale = scale

        def update(self, env, reset_ids):
            self.count += 1
            self.count[reset_ids] = 0

        def reset(self, ids):
            self.count[ids] = 0

        def __call__(self, env):
            return self.count * self.scale
''')


@pytest.fixture
def user_module(tmp_path, monkeypatch):
    (tmp_path / "my_terms.py").write_text(USER_MODULE)
    monkeypatch.syspath_prepend(str(tmp_path))
    yield "my_terms"
    sys.modules.pop("my_terms", None)


def test_a_reward_term_from_a_users_module_trains_one_iteration(user_module, tmp_path):
    from locomotion.learn.ppo.ppo import train
    from locomotion.schemas import make_train_cfg
    cfg = make_train_cfg(["num_envs=16", "sim.num_threads=1", "algo.num_steps_per_env=8", "max_iterations=1",
                          "export=false", "max_time_min=null",
                          f"+task.rewards.foot_slip.func='{user_module}:foot_slip'", "+task.rewards.foot_slip.weight=-0.5",
                          "+task.rewards.foot_slip.params.speed_scale=2.0"])
    run = train(cfg, tmp_path / "run")
    calls = sys.modules[user_module].CALLS
    assert len(calls) >= 8 and set(calls) == {16}  # every rollout step called the user's term
    rows = list(csv.DictReader(open(run / "metrics.csv")))
    assert len(rows) == 1
    from locomotion.learn.io.checkpoints import stored_config
    ckpt = max(run.glob("model_*.pt"))
    assert stored_config(ckpt)["task"]["rewards"]["foot_slip"]["func"] == f"{user_module}:foot_slip"


def test_a_users_reward_is_weighted_like_any_other(user_module, env_cfg):
    from locomotion.env import LocomotionEnv
    cfg = env_cfg(**{"task.rewards.foot_slip.func": f"{user_module}:foot_slip",
                     "task.rewards.foot_slip.weight": -0.5, "task.rewards.foot_slip.params": {"speed_scale": 2.0}})
    env = LocomotionEnv(cfg)
    env.step(torch.zeros(env.num_envs, env.num_actions))
    got = env.reward_manager.last_step["foot_slip"]
    assert torch.allclose(got, torch.full_like(got, -0.5 * 2.0 * env.step_dt))


def test_a_users_stateful_observation_is_updated_and_reset_by_the_manager(user_module, env_cfg):
    from locomotion.env import LocomotionEnv
    cfg = env_cfg(**{"task.observations.policy.terms.steps.func": f"{user_module}:steps_in_episode"})
    env = LocomotionEnv(cfg)
    col = env.obs_manager.term_slices("policy")["steps"]
    for _ in range(3):
        obs, *_ = env.step(torch.zeros(env.num_envs, env.num_actions))
    assert torch.equal(obs["policy"][:, col], torch.full((env.num_envs, 1), 3.0))
    env.place(torch.tensor([1]), torch.zeros(1, 2), torch.zeros(1))
    steps = env.get_observations()["policy"][:, col].flatten()
    assert steps[1] == 0 and steps[0] == 4  # place() restarts env 1; the update also ticks the others


@pytest.mark.parametrize("func,message", [("my_terms:nope", "has no callable 'nope'"),
                                          ("no_such_module_xyz:f", "cannot import 'no_such_module_xyz'"),
                                          ("foot_slipp", "unknown term 'foot_slipp'")])
def test_a_bad_term_path_names_the_key(user_module, env_cfg, func, message):
    from locomotion.env import LocomotionEnv
    from locomotion.errors import ConfigError
    cfg = env_cfg(**{"task.rewards.slip.func": func, "task.rewards.slip.weight": -1.0})
    with pytest.raises(ConfigError, match=rf"^task\.rewards\.slip: .*{message}"):
        LocomotionEnv(cfg)


def test_a_users_term_is_checked_for_its_params(user_module, env_cfg):
    from locomotion.env import LocomotionEnv
    from locomotion.errors import ConfigError
    cfg = env_cfg(**{"task.rewards.slip.func": f"{user_module}:foot_slip", "task.rewards.slip.weight": -1.0,
                     "task.rewards.slip.params": {"speed": 1.0}})
    with pytest.raises(ConfigError, match=r"^task\.rewards\.slip\.params\.speed: .*it takes: speed_scale"):
        LocomotionEnv(cfg)
