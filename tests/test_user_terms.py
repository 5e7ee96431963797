"""A researcher's own term lives in their own file and is named in YAML by a dotted path
(`module.path.name` or `module.path:name`, docs/architecture.md "Writing a term"); nothing in the package's
TERMS tables changes. Every kind of term has one protocol: a function, or a class with __call__, reset(env_ids)
and update(env)."""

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


    class observations_in_episode:
        """A stateful observation: observations made since the episode began (its first one is 1)."""

        def __init__(self, env, scale: float = 1.0):
            self.count = torch.zeros(env.num_envs, 1)
            self.scale = scale

        def update(self, env):
            self.count += 1

        def reset(self, env_ids):
            self.count[env_ids] = 0

        def __call__(self, env):
            return self.count * self.scale


    class Probe:
        """Records what its manager calls: the env ids of each reset, the number of updates."""

        def __init__(self, env):
            self.num_envs, self.resets, self.updates = env.num_envs, [], 0

        def update(self, env):
            self.updates += 1

        def reset(self, env_ids):
            self.resets.append(env_ids.tolist())

        def __call__(self, env):
            return torch.zeros(self.num_envs, 1)


    class probe_reward(Probe):
        def __call__(self, env):
            return torch.zeros(self.num_envs)


    class end_envs_at_update(Probe):
        """A termination: envs `ids` end on update number `at`, and never again."""

        def __init__(self, env, ids: list = (), at: int = 3):
            super().__init__(env)
            self.ids, self.at = list(ids), at

        def __call__(self, env):
            hit = torch.zeros(self.num_envs, dtype=torch.bool)
            if self.updates == self.at:
                hit[self.ids] = True
            return hit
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
    cfg = env_cfg(**{"task.rewards.foot_slip.func": f"{user_module}.foot_slip",
                     "task.rewards.foot_slip.weight": -0.5, "task.rewards.foot_slip.params": {"speed_scale": 2.0}})
    env = LocomotionEnv(cfg)
    env.step(torch.zeros(env.num_envs, env.num_actions))
    got = env.reward_manager.last_step["foot_slip"]
    assert torch.allclose(got, torch.full_like(got, -0.5 * 2.0 * env.step_dt))


def test_a_users_stateful_observation_is_updated_and_reset_by_the_manager(user_module, env_cfg):
    from locomotion.env import LocomotionEnv
    cfg = env_cfg(**{"task.observations.policy.terms.steps.func": f"{user_module}.observations_in_episode"})
    env = LocomotionEnv(cfg)
    col = env.obs_manager.term_slices("policy")["steps"]
    for _ in range(3):
        obs, *_ = env.step(torch.zeros(env.num_envs, env.num_actions))
    assert torch.equal(obs["policy"][:, col], torch.full((env.num_envs, 1), 4.0))  # the first observation + 3 steps
    env.place(torch.tensor([1]), torch.zeros(1, 2), torch.zeros(1))
    steps = env.get_observations()["policy"][:, col].flatten()
    assert steps[1] == 1 and steps[0] == 5  # place() restarts env 1; the update also ticks the others


def test_every_manager_updates_its_class_terms_each_step_and_resets_them_for_the_envs_that_ended(user_module,
                                                                                                   env_cfg):
    """One user class in each manager (observations, rewards, terminations, events, curriculum), each named by
    its dotted path: reset(env_ids) gets exactly the envs whose episodes ended (the user's termination ends envs
    1 and 3), update(env) runs once per step."""
    from locomotion.env import LocomotionEnv
    m = user_module
    cfg = env_cfg(**{"task.observations.policy.terms.probe.func": f"{m}.Probe",
                     "task.rewards.probe.func": f"{m}.probe_reward", "task.rewards.probe.weight": 1.0,
                     "task.terminations.end.func": f"{m}:end_envs_at_update",
                     "task.terminations.end.params": {"ids": [1, 3], "at": 3},
                     "task.events.probe.func": f"{m}.Probe", "curriculum.terms.probe.func": f"{m}.Probe"})
    env = LocomotionEnv(cfg)
    first = lambda terms: next(f for name, f, *_ in terms if name in ("probe", "end"))
    probes = {"obs": first(env.obs_manager.groups["policy"][0]), "reward": first(env.reward_manager.terms),
              "end": first(env.termination_manager.terms), "event": first(env.event_manager.terms),
              "curriculum": first(env.curriculum_manager.terms)}
    # construction: the first observation is an update; every env starts an episode (not what this test is about)
    assert {k: p.updates for k, p in probes.items()} == {"obs": 1, "reward": 0, "end": 0, "event": 0, "curriculum": 0}
    for p in probes.values():
        p.resets.clear()
    ended, logs = [], []
    for _ in range(5):
        _, _, dones, extras = env.step(torch.zeros(env.num_envs, env.num_actions))
        ended.append(torch.nonzero(dones).flatten().tolist())
        logs.append("Curriculum/probe" in extras["log"])
    assert ended == [[], [], [1, 3], [], []]
    assert {k: p.resets for k, p in probes.items()} == dict.fromkeys(probes, [[1, 3]])
    assert {k: p.updates for k, p in probes.items()} == {"obs": 6, "reward": 5, "end": 5, "event": 5, "curriculum": 5}
    assert logs == [False, False, True, False, False]  # a curriculum term's level is logged as episodes end


def test_a_term_named_by_module_path_dot_name_is_the_same_as_by_colon(user_module):
    from locomotion.terms import registry
    from locomotion.terms.rewards import TERMS
    a = registry.resolve(TERMS, f"{user_module}.foot_slip", "k")
    assert a is registry.resolve(TERMS, f"{user_module}:foot_slip", "k") is sys.modules[user_module].foot_slip
    assert registry.resolve(TERMS, "locomotion.terms.rewards.lin_vel_z", "k") is TERMS["lin_vel_z"]


@pytest.mark.parametrize("func,message", [("my_terms:nope", "has no callable 'nope'"),
                                          ("no_such_module_xyz:f", "cannot import 'no_such_module_xyz'"),
                                          ("my_terms.nope", "has no callable 'nope'"),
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
