"""`train algo=sac`: stable-baselines3's SAC on the batched env (why this library: docs/algorithms.md).

Keys under `algo.sac` go to stable_baselines3.SAC verbatim (checked against its signature). Ours: the
networks (actor_hidden_dims, critic_hidden_dims, activation), obs_normalization (SB3's VecNormalize),
action_bound (SAC's tanh range onto +-action_bound action units around the default pose),
sac_options (cosine annealing with warm restarts of the learning rate, lr_schedule.py; a side branch of the
actor, side_branch.py) and
num_steps_per_env (batched env steps per iteration: one progress line, metrics.csv row and TensorBoard point).
Checkpoints: model_<it>.pt (the deterministic policy for evaluate/export, SB3's networks, optimizers, entropy
coefficient, counters, normalizer statistics, RNG, curriculum) and replay_buffer.pt beside them (the newest
buffer only, tagged with its iteration; a resume from that checkpoint restores it, from an older one starts
with an empty buffer and a fresh warm-up, and says so).
"""

from __future__ import annotations

import inspect
import logging
import os
import time
from pathlib import Path
from typing import Any

import torch
from omegaconf import DictConfig, OmegaConf

from locomotion.envcfg import to_plain_dict, to_typed
from locomotion.errors import COUNT, POSITIVE, PROBABILITY, ConfigError, check_choice, check_layer_sizes
from locomotion.learn.io import checkpoints
from locomotion.learn.sac.lr_schedule import CosineWarmRestarts
from locomotion.learn.sac.side_branch import BRANCHES, SideBranch, actor_dims
from locomotion.learn.sac.sac_policy import SAC_ACTIVATIONS, ActionMap, SacPolicy

log = logging.getLogger(__name__)

OBS_CLIP = 10.0  # VecNormalize's default clip of standardized observations
# SB3 SAC keywords that are ours to pass, or that this env cannot take
_SAC_NOT_SETTABLE = {"self", "policy", "env", "policy_kwargs", "verbose", "seed", "device", "tensorboard_log"}
_SAC_NOT_SETTABLE |= {"_init_setup_model", "optimize_memory_usage", "action_noise", "replay_buffer_class"}
SAC_BOUNDS = {
    "learning_rate": POSITIVE,
    "buffer_size": COUNT,
    "batch_size": COUNT,
    "tau": PROBABILITY,
    "gamma": PROBABILITY,
    "gradient_steps": COUNT,
    "n_steps": COUNT,
    "target_update_interval": COUNT,
}


def _sb3():
    try:
        import stable_baselines3
    except ImportError:
        raise ConfigError("algo", "algo=sac needs stable-baselines3: pip install -e .[sac]") from None
    return stable_baselines3


def sac_keys() -> dict[str, Any]:
    """The keywords stable_baselines3.SAC takes from a config, with their defaults."""
    params = inspect.signature(_sb3().SAC.__init__).parameters
    return {k: p.default for k, p in params.items() if k not in _SAC_NOT_SETTABLE}


def validate_sac(cfg) -> None:
    """algo=sac's settings, before any run dir or env exists."""
    a = cfg.algo
    for k in ("actor_hidden_dims", "critic_hidden_dims"):
        check_layer_sizes(f"algo.{k}", getattr(a, k))
    check_choice("algo.activation", a.activation, list(SAC_ACTIVATIONS))
    check_choice("algo.sac_options.train_branch", a.sac_options.train_branch, list(BRANCHES))
    POSITIVE.check("algo.action_bound", a.action_bound)
    known = sac_keys()
    for k, value in a.sac.items():
        if k not in known:
            raise ConfigError(
                f"algo.sac.{k}", f"not a setting of stable_baselines3.SAC; known: {', '.join(sorted(known))}"
            )
        if k in SAC_BOUNDS:
            SAC_BOUNDS[k].check(f"algo.sac.{k}", value)
    ent = a.sac.get("ent_coef", "auto")
    if not (isinstance(ent, (int, float)) or str(ent) == "auto" or str(ent).startswith("auto_")):
        raise ConfigError("algo.sac.ent_coef", f"expected a number, auto or auto_<initial value>, got {ent!r}")
    if int(a.sac.get("buffer_size", known["buffer_size"])) < cfg.num_envs:
        raise ConfigError("algo.sac.buffer_size", f"must hold at least one batched step ({cfg.num_envs} transitions)")
    if a.symmetry.enabled is True:  # auto: off with SAC
        raise ConfigError("algo.symmetry.enabled", "mirror augmentation is rsl-rl PPO's; algo=sac does not use it")
    if int(os.environ.get("WORLD_SIZE", "1")) > 1:
        raise ConfigError("algo", "algo=sac runs in one process (torchrun is rsl-rl PPO's multi-process path)")
    if cfg.logger != "tensorboard":
        raise ConfigError("logger", f"algo=sac writes TensorBoard and metrics.csv only, got {cfg.logger!r}")


def sb3_kwargs(cfg) -> dict[str, Any]:
    a = cfg.algo
    sac = dict(a.sac)
    period = a.sac_options.lr_restart_period_steps
    if period is not None:
        lr = sac.get("learning_rate", sac_keys()["learning_rate"])
        sac["learning_rate"] = CosineWarmRestarts(float(lr), int(period))
    return {
        **sac,
        "policy_kwargs": {
            "net_arch": {"pi": actor_dims(a), "qf": list(a.critic_hidden_dims)},
            "activation_fn": SAC_ACTIVATIONS[a.activation],
        },
        "seed": int(cfg.seed),
        "device": cfg.device,
        "verbose": 0,
    }


def make_policy(env, algo) -> SacPolicy:
    """The deterministic policy's (empty) module for this env and algo config."""
    low, high = env.action_term.bounds()
    obs_dim = env.get_observations()["policy"].shape[-1]
    amap = ActionMap(low, high, float(algo.action_bound))
    return SacPolicy(obs_dim, actor_dims(algo), algo.activation, amap, OBS_CLIP if algo.obs_normalization else None)


def train(cfg: DictConfig, run_dir: Path) -> Path:
    """SAC on cfg (validated); checkpoints and the export into run_dir, held by this run while it lasts."""
    t_start = time.time()
    run_dir.mkdir(parents=True, exist_ok=True)
    with checkpoints.run_dir_lock(run_dir):
        return _train(cfg, run_dir, t_start)


def _train(cfg: DictConfig, run_dir: Path, t_start: float) -> Path:
    OmegaConf.save(cfg, run_dir / "config.yaml", resolve=True)
    progress = build(cfg, run_dir)
    typed, env = progress.cfg, progress.env
    startup = time.time() - t_start
    log.info(
        f"run dir {run_dir} | SAC (stable-baselines3 {_sb3().__version__}) | {env.num_envs} envs x "
        f"{typed.algo.num_steps_per_env} steps | {typed.max_iterations} iterations | start-up {startup:.1f} s"
    )
    wall = progress.learn(typed.max_iterations, typed.max_time_min)
    log.info(f"training wall time {wall:.1f} s (start-up {startup:.1f} s excluded)")
    (run_dir / "timing.txt").write_text(f"startup_s {startup:.2f}\ntrain_wall_s {wall:.2f}\n")
    if typed.export:
        from locomotion.learn.io.export import export_policy, policy_metadata

        meta = policy_metadata(env, progress.resolved_cfg)
        paths = export_policy(progress.deterministic_policy(), run_dir / "exported", meta)
        log.info(f"exported {paths['pt']} and {paths['onnx']} (metadata: {paths['json']})")
    return run_dir


def build(cfg: DictConfig, run_dir: Path):
    """The env, SB3's SAC on it and the Progress that runs it (resumed where cfg.resume says)."""
    from stable_baselines3.common.logger import Logger
    from stable_baselines3.common.vec_env import VecNormalize

    from locomotion.env import LocomotionEnv
    from locomotion.learn.sac.sac_progress import Progress
    from locomotion.learn.sac.sb3_vec_env import Sb3VecEnv

    run_dir.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(int(cfg.torch_threads))
    typed = to_typed(cfg)
    env = LocomotionEnv(typed, device="cpu")
    policy = make_policy(env, typed.algo)
    venv = Sb3VecEnv(env, policy.action_map)
    if typed.algo.obs_normalization:
        gamma = typed.algo.sac.get("gamma", 0.99)
        venv = VecNormalize(venv, norm_obs=True, norm_reward=False, clip_obs=OBS_CLIP, gamma=gamma)
    kwargs = sb3_kwargs(typed)
    model = _sb3().SAC("MlpPolicy", venv, **kwargs)
    if isinstance(kwargs["learning_rate"], CosineWarmRestarts):
        kwargs["learning_rate"].clock = lambda: model.num_timesteps
    branch = SideBranch(model.actor, typed.algo) if typed.algo.sac_options.side_branch_width else None
    model.set_logger(Logger(folder=None, output_formats=[]))  # losses are read from it; we write the logs
    progress = Progress(model, policy, typed, run_dir, resolved_cfg=to_plain_dict(cfg))
    if typed.resume:
        progress.resume(typed.resume)
    else:  # staggered time-outs, as rsl-rl's init_at_random_ep_len
        if typed.init_from:
            progress.init_weights(typed.init_from)
        env.episode_length_buf = torch.randint_like(env.episode_length_buf, high=int(env.max_episode_length))
    if branch is not None:
        branch.settle(model.actor.optimizer)
    return progress
