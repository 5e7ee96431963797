"""skrl's SAC through its gymnasium wrapper of the Face, stepped by a loop of its own (the wiring:
benchmarks/offpolicy_libraries.py)."""

from __future__ import annotations

import warnings

import torch

from . import harness as h


def run(a, clock: h.Clock) -> dict:
    import skrl
    from skrl.agents.torch.sac import SAC, SAC_CFG
    from skrl.envs.wrappers.torch import wrap_env
    from skrl.memories.torch import RandomMemory
    from skrl.models.torch import DeterministicMixin, GaussianMixin, Model
    from skrl.utils import set_seed

    class Actor(GaussianMixin, Model):
        """Mean tanh-bounded to [-1, 1], state-dependent log-std (skrl's SAC samples the Gaussian unsquashed)."""

        def __init__(self, observation_space, action_space, device):
            Model.__init__(self, observation_space=observation_space, action_space=action_space, device=device)
            GaussianMixin.__init__(
                self, clip_actions=False, clip_log_std=True, min_log_std=h.LOG_STD_MIN, max_log_std=h.LOG_STD_MAX
            )
            self.net = h.mlp(self.num_observations, 2 * self.num_actions)

        def compute(self, inputs, role=""):
            mean, log_std = self.net(inputs["observations"]).chunk(2, dim=-1)
            return torch.tanh(mean), {"log_std": log_std}

    class Critic(DeterministicMixin, Model):
        def __init__(self, observation_space, action_space, device):
            Model.__init__(self, observation_space=observation_space, action_space=action_space, device=device)
            DeterministicMixin.__init__(self, clip_actions=False)
            self.net = h.mlp(self.num_observations + self.num_actions, 1)

        def compute(self, inputs, role=""):
            return self.net(torch.cat([inputs["observations"], inputs["taken_actions"]], dim=-1)), {}

    warnings.filterwarnings("ignore", message="To copy construct from a tensor", category=UserWarning)
    set_seed(a.seed)  # also the key skrl's gymnasium wrapper resets the env with
    gv, face = h.make_face(a, "same_step")
    gv.device = a.device  # type: ignore[attr-defined]  # skrl's wrapper takes its device from env.unwrapped.device
    env = wrap_env(face, wrapper="gymnasium", verbose=False)
    n, w, dev = a.num_envs, h.warmup_steps(a), torch.device(a.device)
    obs_space, act_space = env.observation_space, env.action_space
    models = {
        "policy": Actor(obs_space, act_space, dev),
        **{
            k: Critic(obs_space, act_space, dev) for k in ("critic_1", "critic_2", "target_critic_1", "target_critic_2")
        },
    }
    memory = RandomMemory(memory_size=max(a.buffer_size // n, 1), num_envs=n, device=dev, replacement=True)
    cfg = SAC_CFG(
        gradient_steps=a.gradient_steps,
        batch_size=a.batch_size,
        discount_factor=a.gamma,
        polyak=a.tau,
        learning_rate=a.lr,
        random_timesteps=w,  # skrl counts batched steps
        learning_starts=w,
        learn_entropy=True,
        initial_entropy_value=a.ent_coef_init,
        target_entropy=None,  # -dim(A)
        experiment={"write_interval": 0, "checkpoint_interval": 0},  # type: ignore[arg-type]
    )
    agent = SAC(models=models, memory=memory, observation_space=obs_space, action_space=act_space, device=dev, cfg=cfg)
    agent.init()
    agent.enable_training_mode(True)
    never = 10**12
    state = {"obs": env.reset()[0], "t": 0}

    def step() -> None:
        """One batched step: what SequentialTrainer.train does, with the true last observation at resets."""
        t, obs = state["t"], state["obs"]
        agent.pre_interaction(timestep=t, timesteps=never)
        with torch.no_grad():
            actions, _ = agent.act(obs, None, timestep=t, timesteps=never)
            next_obs, reward, terminated, truncated, info = env.step(actions)
            true_next = next_obs
            if "final_obs" in info:
                true_next = torch.where(terminated | truncated, info["final_obs"].to(dev), next_obs)
            agent.record_transition(
                observations=obs,
                states=None,  # type: ignore[arg-type]
                actions=actions,
                rewards=reward,
                next_observations=true_next,
                next_states=None,  # type: ignore[arg-type]
                terminated=terminated,
                truncated=truncated,
                infos=info,
                timestep=t,
                timesteps=never,
            )
        agent.post_interaction(timestep=t, timesteps=never)
        state["obs"], state["t"] = next_obs, t + 1

    h.warm_up(a, clock, step)
    assert len(memory) == min(w, memory.memory_size) * n

    agent.cfg.gradient_steps = 1
    agent.enable_models_training_mode(True)
    h.bench_updates(a, clock, lambda: agent.update(timestep=state["t"], timesteps=never))
    agent.enable_models_training_mode(False)
    agent.cfg.gradient_steps = a.gradient_steps

    steps = h.train_for_minutes(a, clock, face, step)
    clock.out.update(total_env_steps=state["t"] * n, total_updates=steps * a.gradient_steps + a.bench_updates)
    agent.enable_training_mode(False)

    def act(obs):
        return agent.act(obs.to(dev), None, timestep=never, timesteps=never)[1]["mean_actions"].cpu()

    clock.out.update(h.evaluate(a, act))
    env.close()
    return {"version": skrl.__version__}
