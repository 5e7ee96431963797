"""`train`'s schema and loop: rsl-rl PPO on the batched env.

The run dir (Hydra's) holds config.yaml, TensorBoard logs, metrics.csv, checkpoints model_<it>.pt every
save_interval iterations (and at the end), exported/ policies and timing.txt.
"""

from __future__ import annotations

import contextlib
import inspect
import logging
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch
from omegaconf import DictConfig, OmegaConf

from locomotion.envcfg import EnvCfg, to_plain_dict, to_typed, validate_env
from locomotion.errors import (
    COUNT,
    COUNT_OR_ZERO,
    NON_NEGATIVE,
    POSITIVE,
    PROBABILITY,
    Bound,
    ConfigError,
    bounded,
    check_choice,
    check_layer_sizes,
)
from locomotion.learn.io import checkpoints, trackers
from locomotion.learn.distill import rma
from locomotion.learn.ppo import encoders, symmetry
from locomotion.learn.ppo.symmetry import SymmetryCfg, rsl_rl_symmetry_cfg
from locomotion.learn.sac.sac_options import SacOptionsCfg

log = logging.getLogger(__name__)


@dataclass
class AlgoCfg:
    """rsl-rl PPO (conf/algo/ppo.yaml) or stable-baselines3 SAC (conf/algo/sac.yaml, learn/sac/sac.py). Keys under
    `ppo` go to rsl_rl's PPO verbatim (checked against its signature, numbers in PPO_BOUNDS), `sac` to SB3's SAC."""

    name: str = "ppo"  # ppo or sac
    num_steps_per_env: int = bounded(24, COUNT)
    actor_hidden_dims: list[int] = field(default_factory=lambda: [256, 128, 64])
    critic_hidden_dims: list[int] = field(default_factory=lambda: [256, 128, 64])
    activation: str = "elu"
    obs_normalization: bool = True
    init_noise_std: float = bounded(1.0, POSITIVE)
    ppo: dict[str, Any] = field(default_factory=dict)
    symmetry: SymmetryCfg = field(default_factory=SymmetryCfg)  # left-right mirror augmentation (learn/ppo/symmetry.py)
    sac: dict[str, Any] = field(default_factory=dict)
    action_bound: float = bounded(3.0, POSITIVE)  # sac: tanh's +-1 is +-this many action units from the default pose
    sac_options: SacOptionsCfg = field(default_factory=SacOptionsCfg)  # sac: ours beside SB3's keywords
    env_encoder: rma.EnvEncoderCfg | None = None  # RMA phase 1: the actor reads an encoding of the env parameters
    actor_encoders: dict[str, encoders.ActorEncoderCfg] = field(default_factory=dict)  # group -> actor's encoder


@dataclass
class TrainCfg(EnvCfg):
    algo: AlgoCfg = field(default_factory=AlgoCfg)
    max_iterations: int = bounded(200, COUNT)
    max_time_min: float | None = bounded(None, POSITIVE)  # also stop (and save) after this much wall-clock training
    save_interval: int = bounded(50, COUNT)  # checkpoint every K iterations (and at the end)
    resume: str | None = None  # checkpoint to continue from (iteration, optimizer, normalizer, RNG, curriculum)
    init_from: str | None = None  # checkpoint whose actor/critic (and normalizers) start a new run
    torch_threads: int = bounded(2, COUNT)
    device: str = "cpu"
    run_name: str = ""
    export: bool = True  # TorchScript + ONNX of the final policy into <run>/exported
    evaluate_at_end: bool = False  # run `evaluate` on the final checkpoint; train returns its metric (sweeps)
    quick_check: bool = True  # velocity tasks: one line of a small velocity grid on the final policy (apps/train.py)
    sweep_metric: str = "lin_vel_error_m_s"  # the evaluate summary key a sweep optimizes
    video_every: int = bounded(0, COUNT_OR_ZERO)  # every K iterations, record env 0 for video_length_s (0: never)
    video_length_s: float = bounded(4.0, POSITIVE)
    verbose: int = bounded(1, Bound(0, 2, integer=True))  # 0: warnings only, 1: progress, 2: debug
    save_rank_weights: bool = False  # torchrun: every process writes rank<r>_actor.pt at the end (to check sync)
    logger: str = "tensorboard"  # tensorboard, wandb or neptune (rsl-rl's writers; W&B/Neptune also write TensorBoard)
    wandb_project: str = "legged-locomotion"  # logger=wandb: the W&B project (entity: $WANDB_USERNAME)
    neptune_project: str = "legged-locomotion"  # logger=neptune: <$NEPTUNE_USERNAME>/<this>


# rsl-rl's PPO keywords that are ours to pass or not settable from a config
_PPO_NOT_SETTABLE = {"self", "actor", "critic", "storage", "device", "multi_gpu_cfg"}
PPO_BOUNDS = {
    "num_learning_epochs": COUNT,
    "num_mini_batches": COUNT,
    "clip_param": Bound(0.0, 1.0, lo_open=True),  # a ratio epsilon: past 1 the clip never binds
    "gamma": PROBABILITY,
    "lam": PROBABILITY,
    "value_loss_coef": NON_NEGATIVE,
    "entropy_coef": NON_NEGATIVE,
    "learning_rate": POSITIVE,
    "max_grad_norm": POSITIVE,
    "desired_kl": POSITIVE,
    "grad_reduce_bucket_mb": POSITIVE,
}
PPO_CHOICES = {"schedule": ("adaptive", "fixed"), "optimizer": ("adam", "adamw", "sgd", "rmsprop")}


ACTIVATIONS = ("elu", "selu", "relu", "crelu", "lrelu", "tanh", "sigmoid", "softplus", "gelu", "swish", "mish")


def ppo_keys() -> dict[str, Any]:
    """The keywords rsl_rl.algorithms.PPO takes from a config, with their defaults (its constructor's signature)."""
    from rsl_rl.algorithms import PPO

    params = inspect.signature(PPO.__init__).parameters
    return {k: p.default for k, p in params.items() if k not in _PPO_NOT_SETTABLE}


def validate_algo(a: AlgoCfg, samples_per_iteration: int) -> None:
    for k in ("actor_hidden_dims", "critic_hidden_dims"):
        check_layer_sizes(f"algo.{k}", getattr(a, k))
    check_choice("algo.activation", a.activation, ACTIVATIONS)
    known = ppo_keys()
    for k, value in a.ppo.items():
        if k not in known:
            raise ConfigError(f"algo.ppo.{k}", f"not a setting of rsl_rl's PPO; known: {', '.join(sorted(known))}")
        if value is None and known[k] is not None:  # null only where rsl-rl's default is (rnd_cfg: "off")
            raise ConfigError(f"algo.ppo.{k}", "must be set (rsl-rl takes no null here)")
        if k in PPO_BOUNDS:
            PPO_BOUNDS[k].check(f"algo.ppo.{k}", value)
        if k in PPO_CHOICES:
            check_choice(f"algo.ppo.{k}", str(value), PPO_CHOICES[k])
    if a.ppo.get("use_mixed_precision", False) not in (True, False, "auto"):
        raise ConfigError(
            "algo.ppo.use_mixed_precision", f"expected true, false or auto, got {a.ppo['use_mixed_precision']!r}"
        )
    if "num_mini_batches" in a.ppo and samples_per_iteration < a.ppo["num_mini_batches"]:
        raise ConfigError("algo.ppo.num_mini_batches", "more minibatches than samples per iteration")


def native_bf16(device: str) -> bool:
    """Whether bf16 autocast runs natively here: a CUDA device, or a CPU with AVX512-BF16 or AMX (read from
    Linux's /proc/cpuinfo; elsewhere assumed not). Emulated bf16 is slow: the default update took 17 s in
    bf16 against 1.0 s in fp32 on an AVX2-only AMD EPYC (docs/benchmarks.md section 1)."""
    if device.startswith("cuda"):
        return True
    try:
        flags = Path("/proc/cpuinfo").read_text()
    except OSError:
        return False
    return any(f in flags.split() for f in ("avx512_bf16", "amx_bf16"))


def mixed_precision(ppo: dict, device: str) -> bool:
    """algo.ppo.use_mixed_precision: true, false, or auto (on where bf16 is native: native_bf16)."""
    value = ppo.get("use_mixed_precision", False)
    return native_bf16(device) if value == "auto" else bool(value)


ALGOS = ("ppo", "sac")


def validate_train(cfg) -> None:
    validate_env(cfg)
    check_choice("algo.name", cfg.algo.name, list(ALGOS))
    if cfg.algo.name == "sac":
        from locomotion.learn.sac.sac import validate_sac

        validate_sac(cfg)
    else:
        validate_algo(cfg.algo, cfg.num_envs * cfg.algo.num_steps_per_env)
    trackers.check_logger(cfg.logger)
    if cfg.algo.env_encoder is not None:
        rma.check_env_encoder(cfg)
    encoders.check_actor_encoders(cfg)
    symmetry.resolve(to_typed(cfg))  # true: every term, the action and the robot mirror; before any run dir
    if cfg.device != "cpu" and not cfg.device.startswith("cuda"):
        raise ConfigError("device", f"expected 'cpu' or 'cuda[:i]', got {cfg.device!r}")
    if cfg.resume is not None and cfg.init_from is not None:
        raise ConfigError("init_from", "give resume (continue a run) or init_from (start from its weights), not both")
    for key in ("resume", "init_from"):
        if cfg[key] is not None:
            checkpoints.check_checkpoint_fits(key, cfg[key], cfg)


def checkpoint_train_cfg(path: str | Path, key: str = "checkpoint") -> DictConfig:
    """The resolved training config of a `train` checkpoint, against the TrainCfg schema."""
    cfg = OmegaConf.merge(OmegaConf.structured(TrainCfg), checkpoints.run_config_node(path, key))
    assert isinstance(cfg, DictConfig)  # a merge onto a structured mapping is one
    return cfg


def rsl_rl_cfg(cfg: TrainCfg) -> dict:
    """The plain dict rsl-rl wants, from our TrainCfg (use_mixed_precision: auto resolved for this machine)."""
    a = cfg.algo
    ppo = (
        {**a.ppo, "use_mixed_precision": mixed_precision(a.ppo, cfg.device)}
        if "use_mixed_precision" in a.ppo
        else dict(a.ppo)
    )
    symmetry = rsl_rl_symmetry_cfg(cfg)  # None when off; refuses a term or action without a mirror
    if symmetry is not None:
        ppo["symmetry_cfg"] = symmetry
    model = lambda dims: {
        "class_name": "MLPModel",
        "hidden_dims": list(dims),
        "activation": a.activation,
        "obs_normalization": bool(a.obs_normalization),
    }
    actor = model(a.actor_hidden_dims)
    actor_groups = ["policy"]
    if a.env_encoder is not None:
        actor.update(rma.encoder_actor_cfg(a.env_encoder))
        actor_groups.append(a.env_encoder.group)
    actor_groups += encoders.add_to_actor(actor, a.actor_encoders)  # seed 004's teacher: encoders in the actor
    actor["distribution_cfg"] = {
        "class_name": "GaussianDistribution",
        "init_std": float(a.init_noise_std),
        "std_type": "scalar",
    }
    return {
        "num_steps_per_env": int(a.num_steps_per_env),
        "save_interval": int(cfg.save_interval),
        "obs_groups": {"actor": actor_groups, "critic": ["critic"]},
        "algorithm": {"class_name": "PPO", **ppo},
        "actor": actor,
        "critic": model(a.critic_hidden_dims),
        "run_name": cfg.run_name,
        "check_for_nan": True,
        "logger": trackers.writer_cfg(cfg),
        "wandb_project": cfg.wandb_project,
        "neptune_project": cfg.neptune_project,
    }


def train(cfg: DictConfig, run_dir: Path) -> Path:
    """PPO on cfg (validated, per-job thread split applied); checkpoints and exports into run_dir, which
    this run holds (checkpoints.run_dir_lock) until it ends."""
    t_start = time.time()
    run_dir.mkdir(parents=True, exist_ok=True)
    rank, world = int(os.environ.get("RANK", "0")), int(os.environ.get("WORLD_SIZE", "1"))
    with checkpoints.run_dir_lock(run_dir) if rank == 0 else contextlib.nullcontext():
        return _train(cfg, run_dir, rank, world, t_start)


def _train(cfg: DictConfig, run_dir: Path, rank: int, world: int, t_start: float) -> Path:  # noqa: PLR0917
    from locomotion.env import LocomotionEnv
    from locomotion.learn.ppo.runner import Runner

    if world > 1:  # torchrun: one env batch per process, each with its own seed
        cfg.seed = int(cfg.seed) + rank
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(int(cfg.torch_threads))
    if rank == 0:
        OmegaConf.save(cfg, run_dir / "config.yaml", resolve=True)
    typed: TrainCfg = to_typed(cfg)
    env = LocomotionEnv(typed, device=typed.device)
    runner = Runner(
        env,
        rsl_rl_cfg(typed),
        log_dir=str(run_dir) if rank == 0 else None,
        resolved_cfg=to_plain_dict(cfg),
        device=typed.device,
    )
    runner.video_every, runner.video_length_s = typed.video_every, typed.video_length_s
    if typed.resume:
        runner.resume(typed.resume)
    elif typed.init_from:
        added = runner.init_weights(typed.init_from)
        log.info(
            f"initialized weights from {typed.init_from}"
            + (f"; added at zero weight: {', '.join(added)}" if added else "")
        )
    startup = time.time() - t_start
    if world > 1:
        log.info(f"process {rank}/{world}: {env.num_envs} envs, seed {typed.seed}")
    log.info(
        f"run dir {run_dir} | {env.num_envs} envs x {typed.algo.num_steps_per_env} steps | "
        f"{typed.max_iterations} iterations | update in {'bf16' if mixed_precision(typed.algo.ppo, typed.device) else 'fp32'}"
        f" | symmetry {symmetry.resolve(typed)[1]} | start-up {startup:.1f} s"
    )
    runner.learn_timed(
        max_iterations=typed.max_iterations,
        max_time_min=typed.max_time_min,
        startup_s=startup,
        label="training",
        timing_file=run_dir / "timing.txt" if rank == 0 else None,
    )
    if typed.save_rank_weights:
        torch.save(runner.alg.get_policy().state_dict(), run_dir / f"rank{rank}_actor.pt")
    if rank != 0:
        return run_dir
    if typed.export:
        from locomotion.learn.io.export import export_policy, policy_metadata

        paths = export_policy(
            runner.alg.get_policy(),
            run_dir / "exported",
            policy_metadata(env, runner.resolved_cfg or {}, model=runner.alg.get_policy()),
        )
        log.info(f"exported {paths['pt']} and {paths['onnx']} (metadata: {paths['json']})")
    return run_dir
