"""A recurrent student's memory is per episode: in replay's rollout, the velocity grid and the scenarios, an env
whose episode ended starts the next one with a zero hidden state, and only that env forgets."""
import copy

import pytest
import torch

K = 5  # env 0's episode times out at step K; its next episode's first action is step K + 1's
STEPS = K + 3
DT = 0.02  # the default task's policy step (s)


class _Recording:
    """The student as the loops see it, keeping what it was given and what it answered."""

    def __init__(self, student):
        self.student, self.obs, self.actions = student, [], []

    def __call__(self, obs):
        a = self.student(obs)
        self.obs.append(obs.clone())
        self.actions.append(a.clone())
        return a

    def reset(self, dones=None):
        self.student.reset(dones)


@pytest.fixture
def train_cfg(tiny_run):
    from locomotion.learn.io.policy import run_config
    cfg = run_config(tiny_run / "model_0.pt")
    cfg.num_envs, cfg.sim.num_threads = 2, 1
    return cfg


@pytest.fixture
def student_and_cfg(train_cfg):
    """A tiny GRU belief student (the class a distilled checkpoint's inference policy is), untrained, and the
    training config of the env it acts in."""
    from locomotion.env import LocomotionEnv
    from locomotion.learn.distill.student import BeliefStudent
    torch.manual_seed(0)
    env = LocomotionEnv(train_cfg)
    return BeliefStudent(env.get_observations(), {"student": ["policy"]}, "student", env.num_actions,
                         reconstruction_group="critic", hidden_dims=[16], decoder_hidden_dims=[8], rnn_type="gru",
                         rnn_hidden_dim=8), train_cfg


def _end_env0_at_step_k(env):
    env.episode_length_buf[0] = env.max_episode_length - (K + 1)  # after K + 1 steps: a time-out
    return env


def _replay_rollout(train_cfg, policy, monkeypatch):
    from locomotion.env import LocomotionEnv
    from locomotion.learn.io.replay import rollout
    env = _end_env0_at_step_k(LocomotionEnv(train_cfg))
    rollout(env, policy, STEPS * env.step_dt, recorders=[])
    return env


def _velocity_grid(train_cfg, policy, monkeypatch):
    from locomotion.eval import velocity_grid as vg
    made, real = [], vg.eval_env

    def eval_env(*args, **kw):  # the grid builds its own env: end env 0's episode in it
        made.append(_end_env0_at_step_k(real(*args, **kw)))
        return made[0]

    monkeypatch.setattr(vg, "eval_env", eval_env)
    vg.evaluate_velocity_grid(policy, train_cfg, envs_per_command=1, episode_length_s=STEPS * DT, settle_s=0.0,
                              num_threads=1, commands=[("forward", 0.5, 0.0, 0.0), ("turn", 0.0, 0.0, 0.5)])
    return made[0]


def _scenario(train_cfg, policy, monkeypatch):
    from locomotion.eval.envs import eval_env
    from locomotion.eval.rollout import rollout
    env = _end_env0_at_step_k(eval_env(train_cfg, num_envs=2, duration_s=STEPS * DT, seed=1, threads=1))
    rollout(env, policy, torch.zeros(2), speed_m_s=0.5, duration_s=STEPS * DT)
    return env


@pytest.mark.parametrize("loop", [_replay_rollout, _velocity_grid, _scenario], ids=["replay", "grid", "scenario"])
def test_an_env_that_ended_starts_with_a_zero_hidden_state_and_the_others_keep_theirs(
        loop, student_and_cfg, monkeypatch):
    student, train_cfg = student_and_cfg
    fresh, policy = copy.deepcopy(student), _Recording(student)  # fresh: the same net, never run
    env = loop(train_cfg, policy, monkeypatch)
    assert env.step_dt == DT and len(policy.actions) == STEPS
    assert int(env.episode_length_buf[0]) == STEPS - (K + 1)  # env 0 was reset after step K ...
    assert int(env.episode_length_buf[1]) == STEPS  # ... env 1 never was
    with torch.inference_mode():
        zero_memory = fresh(policy.obs[K + 1])  # each env's action from a zero hidden state
    acted = policy.actions[K + 1]
    torch.testing.assert_close(acted[0], zero_memory[0], rtol=1e-5, atol=1e-6)
    assert not torch.allclose(acted[1], zero_memory[1], atol=1e-4)  # env 1 remembers its K + 1 steps


class _Memoryless:
    """A feed-forward policy: no reset(), and a count of its calls."""

    def __init__(self):
        self.calls = 0

    def __call__(self, obs):
        self.calls += 1
        return obs


def test_a_policy_without_memory_is_left_alone():
    from locomotion.learn.io.replay import reset_done_envs
    policy = _Memoryless()
    reset_done_envs(policy, torch.tensor([True, False]))  # no reset(): nothing to clear, no error
    assert vars(policy) == {"calls": 0}  # not called, nothing set on it
    assert not hasattr(policy, "reset")


def test_a_policy_with_memory_is_reset_for_the_envs_that_ended_only():
    from locomotion.learn.io.replay import reset_done_envs
    calls = []
    policy = type("Recurrent", (), {"reset": lambda self, dones: calls.append(dones.clone())})()
    reset_done_envs(policy, torch.tensor([False, False]))  # no episode ended: the memory is kept
    assert calls == []
    reset_done_envs(policy, torch.tensor([True, False]))
    assert len(calls) == 1 and calls[0].tolist() == [True, False]
