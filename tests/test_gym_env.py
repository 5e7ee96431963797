"""The gymnasium face: autoreset modes, a true last observation, seeding, spaces, ids, and stock wrappers."""

import gymnasium as gym
import numpy as np
import pytest
import torch

from locomotion.envcfg import make_env_cfg
from locomotion.errors import ConfigError
from locomotion.gym_env import GymVectorEnv

EPISODE_STEPS = 10  # 0.2 s at the 50 Hz policy rate
# the episode's time left as the last policy column: 0 on an episode's last step, 0.2 s on its first
TIMED = {
    "sim.num_threads": 1,
    "task.episode_length_s": 0.2,
    "task.observations.policy.terms.episode_time_left.scale": 1.0,
}


def timed_env(**face) -> GymVectorEnv:
    return GymVectorEnv(make_env_cfg(num_envs=4, **TIMED), **face)


def zero_actions(env):
    return np.zeros(env.action_space.shape, np.float32)


def test_next_step_returns_the_true_last_observation_then_a_fresh_episode():
    env = timed_env()
    assert env.metadata["autoreset_mode"] == gym.vector.AutoresetMode.NEXT_STEP
    obs, _ = env.reset(seed=0)
    assert obs[:, -1] == pytest.approx(0.2)
    for step in range(1, EPISODE_STEPS + 1):
        obs, rew, term, trunc, _ = env.step(zero_actions(env))
        assert obs[:, -1] == pytest.approx(0.2 - 0.02 * step, abs=1e-5)
    assert trunc.all() and not term.any()  # the time-out step shows the episode's end, time left 0
    obs, rew, term, trunc, _ = env.step(zero_actions(env))  # the autoreset step: a new episode's first obs
    assert obs[:, -1] == pytest.approx(0.2) and (rew == 0).all() and not (term | trunc).any()
    obs, *_ = env.step(zero_actions(env))
    assert obs[:, -1] == pytest.approx(0.18, abs=1e-5)


def test_same_step_puts_the_last_observation_in_final_obs():
    env = timed_env(autoreset_mode="same_step")
    env.reset(seed=0)
    for _ in range(EPISODE_STEPS):
        obs, rew, term, trunc, info = env.step(zero_actions(env))
    assert trunc.all() and info["_final_obs"].all()
    assert obs[:, -1] == pytest.approx(0.2)  # already the next episode
    assert [f[-1] for f in info["final_obs"]] == pytest.approx([0.0] * 4, abs=1e-5)


def test_seeded_resets_repeat_and_seed_np_random():
    env = timed_env()
    acts = np.random.default_rng(0).uniform(-1, 1, (3, *env.action_space.shape)).astype(np.float32)

    def rollout(seed):
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for a in acts:
            out.append(env.step(a)[0])
        return np.stack(out)

    a, b, c = rollout(3), rollout(3), rollout(4)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert env.np_random_seed == 4


def test_reset_mask_starts_over_only_the_masked_envs():
    env = timed_env(autoreset_mode="disabled")
    assert env.metadata["autoreset_mode"] == gym.vector.AutoresetMode.DISABLED
    env.reset(seed=0)
    for _ in range(3):
        before, *_ = env.step(zero_actions(env))
    kept = before.copy()
    after, _ = env.reset(options={"reset_mask": np.array([True, False, True, False])})
    assert after[[0, 2], -1] == pytest.approx(0.2)
    assert np.array_equal(after[[1, 3]], before[[1, 3]])
    assert np.array_equal(before, kept)  # what a step handed out is not rewritten by a later reset


def test_action_space_is_the_policys_real_range():
    env = GymVectorEnv(make_env_cfg(num_envs=2, **{"sim.num_threads": 1}))
    term = env.env.action_term
    low, high = env.single_action_space.low, env.single_action_space.high
    assert np.isfinite(low).all() and np.isfinite(high).all() and (low < 0).all() and (high > 0).all()
    assert (high - low).max() < 2 * term.clip  # the joint limits, not the clip of +-100
    limits = env.env.info.joint_limits  # a target at the bound is the joint limit
    np.testing.assert_allclose(term.default.numpy() + term.scale * high, limits[:, 1], atol=1e-5)
    np.testing.assert_allclose(term.default.numpy() + term.scale * low, limits[:, 0], atol=1e-5)
    torque = GymVectorEnv(make_env_cfg(num_envs=2, **{"sim.num_threads": 1, "task.actions.kind": "torque"}))
    assert (torque.single_action_space.low == -1).all() and (torque.single_action_space.high == 1).all()


def test_make_vec_builds_registered_ids_and_the_torch_face_returns_tensors():
    envs = gym.make_vec("locomotion/A1-Velocity-v0", num_envs=3, overrides={"sim.num_threads": 1}, array_type="torch")
    obs, _ = envs.reset(seed=1)
    assert isinstance(obs, torch.Tensor) and obs.shape == (3, *envs.single_observation_space.shape)
    obs, rew, term, trunc, _ = envs.step(torch.zeros(envs.action_space.shape))
    assert isinstance(rew, torch.Tensor) and term.dtype == torch.bool
    assert envs.unwrapped.env.cfg.robot.name == "a1"  # pyright: ignore[reportAttributeAccessIssue]


def test_bad_face_option_is_one_line_naming_it():
    with pytest.raises(ConfigError, match="autoreset_mode"):
        timed_env(autoreset_mode="sometimes")


def test_stock_vector_wrappers_run_on_it(tmp_path):
    from gymnasium.wrappers import vector as wrappers

    pytest.importorskip("moviepy")
    env = timed_env(render_mode="rgb_array", render_size=(48, 64))
    env = wrappers.RecordVideo(env, str(tmp_path), episode_trigger=lambda ep: ep == 0, record_first_only=True)
    env = wrappers.ClipAction(env)
    env = wrappers.NormalizeObservation(env)
    env = wrappers.RecordEpisodeStatistics(env)
    env.reset(seed=0)
    lengths = []
    for _ in range(2 * EPISODE_STEPS + 1):
        _, _, term, trunc, info = env.step(np.zeros(env.action_space.shape, np.float32))
        if "episode" in info:
            lengths += list(info["episode"]["l"][info["_episode"]])
    assert trunc.all()  # step 21 ends the second episodes: the next step starts over and ignores its action
    env.step(np.zeros(env.action_space.shape, np.float32))
    env.step(np.full(env.action_space.shape, 500.0, np.float32))
    assert np.allclose(env.unwrapped.env.action_term.action.numpy(), env.unwrapped.single_action_space.high)
    env.close()
    assert lengths == [EPISODE_STEPS] * 8  # two episodes of each of 4 envs, their true length
    assert list(tmp_path.glob("*.mp4")), "RecordVideo wrote no video"


def test_an_outside_library_trains_on_the_face():
    """skrl's SAC, through its own gymnasium wrapper and trainer, on gym.make_vec's env (next_step autoreset):
    it collects, updates its networks, and its actions stay in the face's action space."""
    from skrl.agents.torch.sac import SAC, SAC_CFG
    from skrl.envs.wrappers.torch import wrap_env
    from skrl.memories.torch import RandomMemory
    from skrl.models.torch import DeterministicMixin, GaussianMixin, Model
    from skrl.trainers.torch import SequentialTrainer

    class Actor(GaussianMixin, Model):
        def __init__(self, obs_space, act_space, device):
            Model.__init__(self, observation_space=obs_space, action_space=act_space, device=device)
            GaussianMixin.__init__(self, clip_actions=True)
            self.net = torch.nn.Sequential(torch.nn.Linear(self.num_observations, 32), torch.nn.ELU(),
                                           torch.nn.Linear(32, self.num_actions))
            self.log_std = torch.nn.Parameter(torch.zeros(self.num_actions))

        def compute(self, inputs, role=""):
            return self.net(inputs["observations"]), {"log_std": self.log_std}

    class Critic(DeterministicMixin, Model):
        def __init__(self, obs_space, act_space, device):
            Model.__init__(self, observation_space=obs_space, action_space=act_space, device=device)
            DeterministicMixin.__init__(self)
            self.net = torch.nn.Sequential(torch.nn.Linear(self.num_observations + self.num_actions, 32),
                                           torch.nn.ELU(), torch.nn.Linear(32, 1))

        def compute(self, inputs, role=""):
            return self.net(torch.cat([inputs["observations"], inputs["taken_actions"]], dim=-1)), {}

    envs = gym.make_vec("locomotion/Go1-Velocity-v0", num_envs=4, vectorization_mode="vector_entry_point",
                        overrides={"sim.num_threads": 1})
    env = wrap_env(envs, wrapper="gymnasium", verbose=False)
    dev = env.device
    models = {"policy": Actor(env.observation_space, env.action_space, dev)}
    for k in ("critic_1", "critic_2", "target_critic_1", "target_critic_2"):
        models[k] = Critic(env.observation_space, env.action_space, dev)
    memory = RandomMemory(memory_size=200, num_envs=4, device=dev)
    cfg = SAC_CFG(batch_size=32, learning_starts=10, random_timesteps=10,
                  experiment={"write_interval": 0, "checkpoint_interval": 0})  # type: ignore[arg-type]
    agent = SAC(models=models, memory=memory, observation_space=env.observation_space,
                action_space=env.action_space, device=dev, cfg=cfg)
    before = [p.detach().clone() for p in models["policy"].parameters()]
    SequentialTrainer(cfg={"timesteps": 40, "headless": True, "disable_progressbar": True,
                           "close_environment_at_exit": False}, env=env,
                      agents=agent).train()
    assert len(memory) == 40 * 4
    assert any(not torch.equal(b, p) for b, p in zip(before, models["policy"].parameters()))  # it learned
    actions, _ = agent.act(env.reset()[0], None, timestep=0, timesteps=1)
    assert envs.single_action_space.contains(actions[0].numpy().astype(np.float32))
    env.close()
