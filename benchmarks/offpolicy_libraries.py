"""Soft Actor-Critic from three libraries (stable-baselines3, skrl, torchrl) on the gymnasium vector env.

    .venv/bin/python benchmarks/offpolicy_libraries.py --all                      # the three, one after the other
    .venv/bin/python benchmarks/offpolicy_libraries.py --library sb3              # or skrl, torchrl
    .venv/bin/python benchmarks/offpolicy_libraries.py --all --num-envs 1024 --gradient-steps 4 --minutes 20
    MUJOCO_GL=egl nice -n 19 .venv/bin/python benchmarks/offpolicy_libraries.py --library sb3 --num-envs 8 \\
        --batch-size 64 --minutes 0.2 --threads 1 --buffer-size 10000 --out /tmp/ol.jsonl   # a smoke run

Go1 velocity task, `locomotion.gym_env.make_vector(..., autoreset_mode="same_step", array_type="torch")` for
training (the true last observation of an ended episode comes in info["final_obs"]; every library bootstraps
through time-outs, `truncated`, and not through falls, `terminated`). No RL algorithm is written here: the
loss, the target-network update and the entropy tuning are each library's own SAC; this file is the glue.

The same settings for every library, from the flags: num_envs, batch size, gradient steps per batched env step
(each batched step adds num_envs transitions, so the update-to-data ratio per transition is
gradient_steps / num_envs), buffer size, lr (actor, critic and entropy coefficient, Adam), gamma, tau, MLPs
[256, 256] with ReLU for the actor and each of the two critics, a state-dependent log-std clamped to [-20, 2],
the entropy coefficient learned from --ent-coef-init towards the target entropy -dim(A), Q loss MSE,
uniform sampling with replacement, no observation or reward normalization, CPU, --threads torch threads and
--threads MuJoCo threads. Every library sees the same action space, [-1, 1]^12, mapped affinely onto the env's
box (the joint range in action units, 7 to 21 units wide) by the `Face` wrapper below (`--action-map centered`:
0 is the default pose instead of the box centre), so that the entropy target means the same spread for all
three (on the raw box, torchrl's TanhNormal(low, high) counts the box's log-volume in its log-prob, SB3 does not,
and skrl's Gaussian lives in raw units); the same wrapper counts episodes, so returns and lengths are measured
one way.

Phases, per library (one JSON line appended to --out, and a printed table):
1. warm-up = the collection benchmark: max(ceil(--warmup / num_envs), 20) batched steps of uniform random
   actions through the library's own collection path (action sampling, its env wrapper, storing in its replay
   buffer); env-steps/s timed after the first 2 steps. Learning starts after it (no update before).
2. updates benchmark: --bench-updates gradient updates only, on that buffer; updates/s.
3. training: --minutes of wall clock (setup, phases 1-2 and the evaluation not counted), stochastic actions,
   --gradient-steps updates after every batched step. Reported: env steps and updates (in training and in
   total), the mean return and length of the last 100 episodes ended during training.
4. evaluation: the library's deterministic actor (tanh of the Gaussian mean for sb3/torchrl, the mean for skrl)
   for --eval-seconds of sim time on a fresh GymVectorEnv (next_step autoreset, num_envs envs): mean
   ||v_xy command - v_xy measured||_2 (m/s, base frame, from `gv.env.command.vel` and
   `gv.env.state.base_lin_vel_b`, env-steps of an episode's first and last step left out, as the env has
   already started over there), the mean commanded speed ||v_xy command|| beside it (what standing still
   scores), and the fall rate (terminated count / num_envs).

Wiring:
- sb3: `SB3VecEnv` (below) is a stable_baselines3 VecEnv over the Face: numpy views, one info dict per env with
  "terminal_observation" and "TimeLimit.truncated" on ended episodes; SAC("MlpPolicy") with train_freq=1 step,
  model.learn() with a wall-clock callback; ReplayBuffer(handle_timeout_termination=True).
- skrl: skrl.envs.wrappers.torch.wrap_env(Face, wrapper="gymnasium"); SAC with SAC_CFG, RandomMemory
  (replacement=True), GaussianMixin actor / DeterministicMixin critics; a 15-line loop around agent.act /
  record_transition / post_interaction (what SequentialTrainer.train does) because the trainer runs a fixed
  number of timesteps and stores the returned observation as next_observations, which at a same_step reset is
  the next episode's first one (next_step instead would store a junk transition from the last observation to
  the next episode's first one); the loop passes info["final_obs"] for the ended envs. skrl's SAC is a Gaussian
  without tanh squashing (log-prob without the tanh correction): its actor's mean is tanh-bounded and its samples
  may leave [-1, 1] (the Face clips them to the box).
- torchrl: GymWrapper(Face) (+ its VecGymEnvTransform for the final observations) in a Collector(frames_per_batch=
  num_envs, init_random_frames=warm-up); ProbabilisticActor + TanhNormal, two ValueOperator critics; SACLoss
  (loss_function="l2", TD(0) with gamma), SoftUpdate(tau), TensorDictReplayBuffer(LazyTensorStorage); the update is
  the one of torchrl's SAC example (sum of the three losses, one backward, actor/critic/alpha Adam steps, target
  update). The Face drops info["obs_groups"]: GymWrapper's automatic info reader fails on that nested dict.
Not a test; CPU by default (--device). Numbers go in docs/benchmarks.md.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import subprocess
import sys
import time
import traceback
import uuid
import warnings
from collections import deque
from typing import Any

import gymnasium as gym
import numpy as np
import torch
from torch import nn

from locomotion.gym_env import GymVectorEnv, make_vector

LIBRARIES = ("sb3", "skrl", "torchrl")
HIDDEN = (256, 256)
LOG_STD_MIN, LOG_STD_MAX = -20.0, 2.0  # SB3's SAC clamp; skrl's GaussianMixin defaults; set for torchrl below
LAST_EPISODES = 100


# ---------------------------------------------------------------------- shared glue
class EpisodeStats:
    """Returns and lengths of episodes from a same_step stream (the ending step's reward is the episode's)."""

    def __init__(self, num_envs: int):
        self.ret = torch.zeros(num_envs, dtype=torch.float64)
        self.len = torch.zeros(num_envs, dtype=torch.long)
        self.returns: deque[float] = deque(maxlen=LAST_EPISODES)
        self.lengths: deque[int] = deque(maxlen=LAST_EPISODES)
        self.ended = self.falls = 0

    def update(self, reward, terminated, truncated) -> None:
        terminated, truncated = torch.as_tensor(terminated), torch.as_tensor(truncated)
        self.ret += torch.as_tensor(reward, dtype=torch.float64)
        self.len += 1
        done = terminated | truncated
        if bool(done.any()):
            ids = torch.nonzero(done).flatten()
            self.returns.extend(self.ret[ids].tolist())
            self.lengths.extend(self.len[ids].tolist())
            self.ended += len(ids)
            self.falls += int(terminated.sum())
            self.ret[ids], self.len[ids] = 0.0, 0

    def clear(self) -> None:
        """Forget the ended episodes (the running ones keep counting)."""
        self.returns.clear()
        self.lengths.clear()
        self.ended = self.falls = 0


class Face(gym.vector.VectorWrapper):
    """What every library sees: actions in [-1, 1]^A mapped onto the env's box, info without the nested
    "obs_groups" dict, episode statistics. action_map "box": affine onto [low, high] (the docs' face: a tanh
    actor covers every reachable target; 0 is the box centre); "centered": a * max(|low|, |high|) clipped to the
    box (0 is the default pose), or a * action_bound where that is given (action units around the default pose)."""

    def __init__(self, env: GymVectorEnv, action_map: str = "box", action_bound: float | None = None):
        super().__init__(env)
        self.autoreset_mode = env.autoreset_mode  # torchrl's GymWrapper reads it as an attribute
        low = torch.as_tensor(env.single_action_space.low)
        high = torch.as_tensor(env.single_action_space.high)
        if action_map == "box":
            self._mid, self._half = (high + low) / 2, (high - low) / 2
        else:
            self._mid, self._half = torch.zeros_like(low), torch.maximum(low.abs(), high.abs())
            if action_bound is not None:
                self._half = torch.full_like(low, action_bound)
        self._low, self._high = low, high
        shape = env.single_action_space.shape
        self.single_action_space = gym.spaces.Box(-1.0, 1.0, shape, np.float32)
        self.action_space = gym.vector.utils.batch_space(self.single_action_space, env.num_envs)
        self.stats = EpisodeStats(env.num_envs)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        info.pop("obs_groups", None)
        return obs, info

    def step(self, actions):
        a = torch.as_tensor(actions, dtype=torch.float32).clamp(-1.0, 1.0)
        env_action = torch.minimum(torch.maximum(self._mid + self._half * a, self._low), self._high)
        obs, reward, terminated, truncated, info = self.env.step(env_action)
        info.pop("obs_groups", None)
        self.stats.update(reward, terminated, truncated)
        return obs, reward, terminated, truncated, info


def make_face(a, autoreset_mode: str) -> tuple[GymVectorEnv, Face]:
    gv = make_vector(
        num_envs=a.num_envs,
        robot="go1",
        task="velocity",
        overrides={"sim.num_threads": a.threads, **dict(kv.split("=", 1) for kv in a.override)},
        autoreset_mode=autoreset_mode,
        array_type="torch",
    )
    return gv, Face(gv, a.action_map, a.action_bound)


def warmup_steps(a) -> int:
    return max(math.ceil(a.warmup / a.num_envs), 20)


def evaluate(a, act) -> dict:
    """act(obs (N, D) tensor) -> (N, A) actions in [-1, 1], deterministic; a fresh env, next_step autoreset."""
    gv, face = make_face(a, "next_step")
    obs, _ = face.reset(seed=a.seed + 1000)
    steps = round(a.eval_seconds / gv.env.step_dt)
    err_sum = cmd_sum = 0.0
    count = falls = 0
    prev_done = torch.zeros(a.num_envs, dtype=torch.bool)
    t = time.perf_counter()
    with torch.no_grad():
        for _ in range(steps):
            obs, _, terminated, truncated, _ = face.step(act(obs))
            terminated, truncated = torch.as_tensor(terminated), torch.as_tensor(truncated)
            done = terminated | truncated
            valid = ~(done | prev_done)  # done: the env has started over; prev_done: the ignored restart step
            cmd = gv.env.command.vel[:, :2]
            err = torch.linalg.norm(cmd - gv.env.state.base_lin_vel_b[:, :2], dim=1)
            err_sum += float(err[valid].sum())
            cmd_sum += float(torch.linalg.norm(cmd, dim=1)[valid].sum())
            count += int(valid.sum())
            falls += int(terminated.sum())
            prev_done = done
    face.close()
    return {
        "eval_sim_s": steps * gv.env.step_dt,
        "eval_wall_s": time.perf_counter() - t,
        "track_err_xy": err_sum / max(count, 1),
        "cmd_xy_mean": cmd_sum / max(count, 1),
        "eval_falls": falls,
        "fall_rate": falls / a.num_envs,
    }


def mlp(n_in: int, n_out: int) -> nn.Sequential:
    layers, last = [], n_in
    for h in HIDDEN:
        layers += [nn.Linear(last, h), nn.ReLU()]
        last = h
    return nn.Sequential(*layers, nn.Linear(last, n_out))


class Clock:
    """Per-phase timings and counts, flattened into the JSON line."""

    def __init__(self):
        self.out: dict[str, Any] = {}

    def collect(self, transitions: int, seconds: float) -> None:
        self.out.update(
            collect_transitions=transitions, collect_s=seconds, collect_env_steps_per_s=transitions / seconds
        )

    def bench(self, updates: int, seconds: float) -> None:
        self.out.update(bench_updates=updates, bench_s=seconds, updates_per_s=updates / seconds)

    def train(self, *, env_steps: int, updates: int, seconds: float, stats: EpisodeStats) -> None:
        self.out.update(
            train_s=seconds,
            train_env_steps=env_steps,
            train_updates=updates,
            train_env_steps_per_s=env_steps / seconds,
            train_updates_per_s=updates / seconds,
            episodes_ended=stats.ended,
            episode_falls=stats.falls,
            ep_return_mean=float(np.mean(stats.returns)) if stats.returns else None,
            ep_len_mean=float(np.mean(stats.lengths)) if stats.lengths else None,
            ep_last_n=len(stats.returns),
        )


# ---------------------------------------------------------------------- stable-baselines3
def run_sb3(a, clock: Clock) -> dict:
    import stable_baselines3
    from stable_baselines3 import SAC
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import VecEnv

    class SB3VecEnv(VecEnv):
        """A stable_baselines3 VecEnv over the Face (same_step autoreset, torch arrays viewed as numpy)."""

        def __init__(self, face: Face):
            self.face = face
            self._actions = None
            super().__init__(face.num_envs, face.single_observation_space, face.single_action_space)

        def reset(self):
            obs, _ = self.face.reset(seed=self._seeds[0])
            self._reset_seeds()
            self._reset_options()
            return obs.numpy()

        def step_async(self, actions: np.ndarray) -> None:
            self._actions = actions

        def step_wait(self):
            obs, reward, terminated, truncated, info = self.face.step(torch.from_numpy(self._actions))
            done = terminated | truncated
            infos: list[dict] = [{} for _ in range(self.num_envs)]
            if bool(done.any()):
                final, time_out = info["final_obs"], truncated & ~terminated
                for i in torch.nonzero(done).flatten().tolist():
                    infos[i] = {"terminal_observation": final[i].numpy(), "TimeLimit.truncated": bool(time_out[i])}
            return obs.numpy(), reward.numpy(), done.numpy(), infos

        def close(self) -> None:
            self.face.close()

        def get_attr(self, attr_name, indices=None):
            return [getattr(self.face, attr_name, None) for _ in self._get_indices(indices)]

        def set_attr(self, attr_name, value, indices=None) -> None:
            setattr(self.face, attr_name, value)

        def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
            return [getattr(self.face, method_name)(*method_args, **method_kwargs) for _ in self._get_indices(indices)]

        def env_is_wrapped(self, wrapper_class, indices=None):
            return [False for _ in self._get_indices(indices)]

    class Budget(BaseCallback):
        def __init__(self, deadline: float):
            super().__init__()
            self.deadline = deadline

        def _on_step(self) -> bool:
            return time.perf_counter() < self.deadline

    _, face = make_face(a, "same_step")
    venv = SB3VecEnv(face)
    n, w = a.num_envs, warmup_steps(a)
    model = SAC(
        "MlpPolicy",
        venv,
        learning_rate=a.lr,
        buffer_size=a.buffer_size,
        learning_starts=w * n,  # no update during the warm-up (uniform random actions below this count)
        batch_size=a.batch_size,
        tau=a.tau,
        gamma=a.gamma,
        train_freq=1,
        gradient_steps=a.gradient_steps,
        ent_coef=f"auto_{a.ent_coef_init}",
        target_entropy="auto",
        policy_kwargs={"net_arch": {"pi": list(HIDDEN), "qf": list(HIDDEN)}, "activation_fn": nn.ReLU},
        device=a.device,
        seed=a.seed,
        verbose=0,
    )
    never = 10**12
    model.learn(total_timesteps=2 * n, log_interval=never)
    t = time.perf_counter()
    model.learn(total_timesteps=(w - 2) * n, reset_num_timesteps=False, log_interval=never)
    clock.collect((w - 2) * n, time.perf_counter() - t)
    assert model._n_updates == 0 and model.replay_buffer is not None
    assert model.replay_buffer.size() * n == min(w * n, a.buffer_size // n * n)

    t = time.perf_counter()
    model.train(gradient_steps=a.bench_updates, batch_size=a.batch_size)
    clock.bench(a.bench_updates, time.perf_counter() - t)

    model.learning_starts = 0
    face.stats.clear()
    steps0, updates0 = model.num_timesteps, model._n_updates
    t = time.perf_counter()
    model.learn(
        total_timesteps=never,
        callback=Budget(t + 60.0 * a.minutes),
        reset_num_timesteps=False,
        log_interval=never,
    )
    clock.train(
        env_steps=model.num_timesteps - steps0,
        updates=model._n_updates - updates0,
        seconds=time.perf_counter() - t,
        stats=face.stats,
    )
    clock.out.update(total_env_steps=model.num_timesteps, total_updates=model._n_updates)
    clock.out.update(evaluate(a, lambda obs: model.predict(obs.numpy(), deterministic=True)[0]))
    venv.close()
    return {"version": stable_baselines3.__version__}


# ---------------------------------------------------------------------- skrl
def run_skrl(a, clock: Clock) -> dict:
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
                self, clip_actions=False, clip_log_std=True, min_log_std=LOG_STD_MIN, max_log_std=LOG_STD_MAX
            )
            self.net = mlp(self.num_observations, 2 * self.num_actions)

        def compute(self, inputs, role=""):
            mean, log_std = self.net(inputs["observations"]).chunk(2, dim=-1)
            return torch.tanh(mean), {"log_std": log_std}

    class Critic(DeterministicMixin, Model):
        def __init__(self, observation_space, action_space, device):
            Model.__init__(self, observation_space=observation_space, action_space=action_space, device=device)
            DeterministicMixin.__init__(self, clip_actions=False)
            self.net = mlp(self.num_observations + self.num_actions, 1)

        def compute(self, inputs, role=""):
            return self.net(torch.cat([inputs["observations"], inputs["taken_actions"]], dim=-1)), {}

    warnings.filterwarnings("ignore", message="To copy construct from a tensor", category=UserWarning)
    set_seed(a.seed)  # also the key skrl's gymnasium wrapper resets the env with
    gv, face = make_face(a, "same_step")
    gv.device = a.device  # type: ignore[attr-defined]  # skrl's wrapper takes its device from env.unwrapped.device
    env = wrap_env(face, wrapper="gymnasium", verbose=False)
    n, w, dev = a.num_envs, warmup_steps(a), torch.device(a.device)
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

    for _ in range(2):
        step()
    t = time.perf_counter()
    for _ in range(w - 2):
        step()
    clock.collect((w - 2) * n, time.perf_counter() - t)
    assert len(memory) == min(w, memory.memory_size) * n

    agent.cfg.gradient_steps = 1
    agent.enable_models_training_mode(True)
    t = time.perf_counter()
    for _ in range(a.bench_updates):
        agent.update(timestep=state["t"], timesteps=never)
    clock.bench(a.bench_updates, time.perf_counter() - t)
    agent.enable_models_training_mode(False)
    agent.cfg.gradient_steps = a.gradient_steps

    face.stats.clear()
    t0 = state["t"]
    t = time.perf_counter()
    deadline = t + 60.0 * a.minutes
    while time.perf_counter() < deadline:
        step()
    steps = state["t"] - t0
    clock.train(
        env_steps=steps * n, updates=steps * a.gradient_steps, seconds=time.perf_counter() - t, stats=face.stats
    )
    clock.out.update(total_env_steps=state["t"] * n, total_updates=steps * a.gradient_steps + a.bench_updates)
    agent.enable_training_mode(False)

    def act(obs):
        return agent.act(obs.to(dev), None, timestep=never, timesteps=never)[1]["mean_actions"].cpu()

    clock.out.update(evaluate(a, act))
    env.close()
    return {"version": skrl.__version__}


# ---------------------------------------------------------------------- torchrl
def run_torchrl(a, clock: Clock) -> dict:
    import torchrl
    from tensordict import TensorDict
    from tensordict.nn import TensorDictModule
    from torchrl.collectors import Collector
    from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
    from torchrl.envs import ExplorationType, set_exploration_type
    from torchrl.envs.libs.gym import GymWrapper
    from torchrl.modules import ProbabilisticActor, TanhNormal, ValueOperator
    from torchrl.objectives import SACLoss, SoftUpdate, ValueEstimators

    class LocScale(nn.Module):
        """The actor MLP's two heads: loc and exp(log-std clamped to [LOG_STD_MIN, LOG_STD_MAX])."""

        def __init__(self, n_obs: int, n_act: int):
            super().__init__()
            self.net = mlp(n_obs, 2 * n_act)

        def forward(self, obs):
            loc, log_std = self.net(obs).chunk(2, dim=-1)
            return loc, log_std.clamp(LOG_STD_MIN, LOG_STD_MAX).exp()

    class QNet(nn.Module):
        def __init__(self, n_in: int):
            super().__init__()
            self.net = mlp(n_in, 1)

        def forward(self, obs, action):
            return self.net(torch.cat([obs, action], dim=-1))

    torch.manual_seed(a.seed)
    _, face = make_face(a, "same_step")
    env = GymWrapper(face, device=a.device)
    env.set_seed(a.seed)
    n, w = a.num_envs, warmup_steps(a)
    n_obs, n_act = face.single_observation_space.shape[0], face.single_action_space.shape[0]
    actor = ProbabilisticActor(
        TensorDictModule(LocScale(n_obs, n_act), in_keys=["observation"], out_keys=["loc", "scale"]),
        in_keys=["loc", "scale"],
        spec=env.action_spec_unbatched,
        distribution_class=TanhNormal,
        distribution_kwargs={"low": -1.0, "high": 1.0},
        return_log_prob=False,
    ).to(a.device)
    qvalue = ValueOperator(QNet(n_obs + n_act), in_keys=["observation", "action"]).to(a.device)
    loss = SACLoss(
        actor,
        qvalue,
        num_qvalue_nets=2,
        loss_function="l2",
        alpha_init=a.ent_coef_init,
        target_entropy=-float(n_act),
        delay_qvalue=True,
    )
    loss.make_value_estimator(ValueEstimators.TD0, gamma=a.gamma)
    target_updater = SoftUpdate(loss, tau=a.tau)
    optimizers = [
        torch.optim.Adam(list(loss.actor_network_params.flatten_keys().values()), lr=a.lr),
        torch.optim.Adam(list(loss.qvalue_network_params.flatten_keys().values()), lr=a.lr),
        torch.optim.Adam([loss.log_alpha], lr=a.lr),
    ]
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(a.buffer_size, device=a.device), batch_size=a.batch_size)
    collector = Collector(
        env,
        actor,
        frames_per_batch=n,
        total_frames=-1,
        init_random_frames=w * n,  # uniform random actions (the action spec's rand) for the warm-up
        device=a.device,
        auto_register_policy_transforms=False,  # an MLP policy: no recurrent state to prime
    )
    batches = iter(collector)

    def collect() -> None:
        buffer.extend(next(batches).reshape(-1))

    def update() -> None:
        losses = loss(buffer.sample())
        total = losses["loss_actor"] + losses["loss_qvalue"] + losses["loss_alpha"]
        for opt in optimizers:
            opt.zero_grad(set_to_none=True)
        total.backward()
        for opt in optimizers:
            opt.step()
        target_updater.step()

    for _ in range(2):
        collect()
    t = time.perf_counter()
    for _ in range(w - 2):
        collect()
    clock.collect((w - 2) * n, time.perf_counter() - t)
    assert len(buffer) == min(w * n, a.buffer_size)

    t = time.perf_counter()
    for _ in range(a.bench_updates):
        update()
    clock.bench(a.bench_updates, time.perf_counter() - t)

    face.stats.clear()
    steps = 0
    t = time.perf_counter()
    deadline = t + 60.0 * a.minutes
    while time.perf_counter() < deadline:
        collect()
        for _ in range(a.gradient_steps):
            update()  # the collector runs this same actor module (no weight copy to sync)
        steps += 1
    clock.train(
        env_steps=steps * n, updates=steps * a.gradient_steps, seconds=time.perf_counter() - t, stats=face.stats
    )
    clock.out.update(total_env_steps=(w + steps) * n, total_updates=steps * a.gradient_steps + a.bench_updates)

    def act(obs):
        with set_exploration_type(ExplorationType.DETERMINISTIC):
            return actor(TensorDict({"observation": obs.to(a.device)}, batch_size=[obs.shape[0]]))["action"].cpu()

    clock.out.update(evaluate(a, act))
    collector.shutdown()
    env.close()
    return {"version": torchrl.__version__}


RUNNERS = {"sb3": run_sb3, "skrl": run_skrl, "torchrl": run_torchrl}


# ---------------------------------------------------------------------- driver
def settings(a) -> dict:
    keys = (
        "num_envs batch_size gradient_steps buffer_size lr gamma tau minutes threads warmup bench_updates "
        "eval_seconds ent_coef_init action_map action_bound override seed device"
    )
    return {k: getattr(a, k) for k in keys.split()} | {"hidden": list(HIDDEN), "warmup_batched_steps": warmup_steps(a)}


def run_one(a) -> dict:
    torch.set_num_threads(a.threads)
    random.seed(a.seed)
    np.random.seed(a.seed)
    torch.manual_seed(a.seed)
    row: dict[str, Any] = {"library": a.library, "run_id": a.run_id, "time": time.strftime("%Y-%m-%dT%H:%M:%S")}
    row |= {"settings": settings(a), "torch_threads": torch.get_num_threads()}
    clock = Clock()
    t = time.perf_counter()
    try:
        row |= RUNNERS[a.library](a, clock)
        row["ok"] = True
    except Exception as e:  # report and go on: the table says which library could not run and why
        traceback.print_exc()
        row |= {"ok": False, "error": f"{type(e).__name__}: {e}"}
    row |= clock.out | {"wall_s": time.perf_counter() - t}
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "a") as f:
        f.write(json.dumps(row) + "\n")
    return row


def fmt(x, spec: str) -> str:
    return "-" if x is None else format(x, spec)


def print_table(rows: list[dict]) -> None:
    cols = [
        ("library", "library", "s"),
        ("collect env-steps/s", "collect_env_steps_per_s", ",.0f"),
        ("updates/s", "updates_per_s", ",.1f"),
        ("train env steps", "train_env_steps", ","),
        ("train updates", "train_updates", ","),
        ("train env-steps/s", "train_env_steps_per_s", ",.0f"),
        ("ep return", "ep_return_mean", ".3f"),
        ("ep len", "ep_len_mean", ".1f"),
        ("track err xy m/s", "track_err_xy", ".3f"),
        ("cmd xy m/s", "cmd_xy_mean", ".3f"),
        ("fall rate", "fall_rate", ".2f"),
    ]
    print("| " + " | ".join(c[0] for c in cols) + " |")
    print("|" + "---|" * len(cols))
    for r in rows:
        if not r.get("ok"):
            print(f"| {r['library']} | FAILED: {r.get('error')} |")
            continue
        print("| " + " | ".join(fmt(r.get(k), s) for _, k, s in cols) + " |")
    if rows and rows[0].get("settings"):
        print("settings:", json.dumps(rows[0]["settings"]))


def run_all(a, argv: list[str]) -> list[dict]:
    """Each library in its own subprocess (fresh memory and torch state), then the table of this run's lines."""
    child = [x for x in argv if x != "--all"]
    for lib in LIBRARIES:
        print(f"== {lib}", flush=True)
        rc = subprocess.call(
            [sys.executable, os.path.abspath(__file__), *child, "--library", lib, "--run-id", a.run_id]
        )
        if rc != 0:
            print(f"{lib}: exit status {rc}", flush=True)
    rows = []
    if os.path.exists(a.out):
        with open(a.out) as f:
            rows = [r for r in map(json.loads, f) if r.get("run_id") == a.run_id]
    for lib in LIBRARIES:
        if not any(r["library"] == lib for r in rows):
            rows.append({"library": lib, "ok": False, "error": "the subprocess wrote no result (crashed?)"})
    return sorted(rows, key=lambda r: LIBRARIES.index(r["library"]))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--library", choices=LIBRARIES)
    g.add_argument("--all", action="store_true", help="the three libraries, one subprocess each")
    p.add_argument("--num-envs", type=int, default=256)
    p.add_argument("--batch-size", type=int, default=4096)
    p.add_argument("--gradient-steps", type=int, default=1, help="updates per batched env step (num_envs transitions)")
    p.add_argument("--buffer-size", type=int, default=1_000_000, help="transitions")
    p.add_argument("--lr", type=float, default=3e-4)
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--tau", type=float, default=0.005)
    p.add_argument("--minutes", type=float, default=10.0, help="wall-clock training budget")
    p.add_argument("--threads", type=int, default=2, help="torch threads and MuJoCo threads")
    p.add_argument("--warmup", type=int, default=5000, help="random transitions before learning (>= 20 batched steps)")
    p.add_argument("--bench-updates", type=int, default=50, help="updates in the timed updates-only phase")
    p.add_argument("--eval-seconds", type=float, default=10.0, help="sim time of the deterministic evaluation")
    p.add_argument("--ent-coef-init", type=float, default=1.0, help="initial entropy coefficient (then learned)")
    p.add_argument("--action-map", choices=("box", "centered"), default="box", help="[-1, 1] -> env actions")
    p.add_argument("--action-bound", type=float, default=None, help="centered: |action| <= this (action units)")
    p.add_argument("--override", action="append", default=[], help="env config key=value (repeatable)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--device", default="cpu")
    p.add_argument("--out", default="outputs/offpolicy_libraries.jsonl", help="JSON lines, appended")
    p.add_argument("--run-id", default=None, help=argparse.SUPPRESS)
    a = p.parse_args()
    a.run_id = a.run_id or uuid.uuid4().hex[:12]
    rows = run_all(a, sys.argv[1:]) if a.all else [run_one(a)]
    print_table(rows)
    if not all(r.get("ok") for r in rows):
        sys.exit(1)


if __name__ == "__main__":
    main()
