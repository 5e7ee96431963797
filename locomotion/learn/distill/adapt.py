"""`adapt`'s schema and loop: RMA's phase 2 (learn/distill/rma.py) on a phase-1 policy (`train` with algo.env_encoder).

The env is the phase-1 run's (robot, terrain, task, randomization) with one more observation group,
`adaptation` (conf/adapt.yaml: the recent states and actions phi reads). The phase-1 policy is the teacher: its
encoder gives the target z, and its policy weights, copied and frozen, act on phi's estimate. The run dir holds
config.yaml, metrics.csv (the latent loss), checkpoints and exported/policy.{pt,onnx,json} (kind `rma`).
"""

from __future__ import annotations

import copy
import logging
import time
from dataclasses import dataclass, field
from pathlib import Path

import torch
from omegaconf import MISSING, DictConfig, OmegaConf

from locomotion.envcfg import to_plain_dict, to_typed
from locomotion.errors import (
    COUNT,
    COUNT_OR_ZERO,
    NON_NEGATIVE,
    POSITIVE,
    Bound,
    ConfigError,
    bounded,
    check_bounds,
    check_layer_sizes,
)
from locomotion.learn.io import checkpoints
from locomotion.learn.ppo.ppo import TrainCfg, checkpoint_train_cfg, rsl_rl_cfg
from locomotion.terms import observations
from locomotion.terms.observations import ObsGroupCfg

log = logging.getLogger(__name__)
GROUP = "adaptation"  # phi's observation group


@dataclass
class AdaptationModuleCfg:
    """phi: an MLP from the history group to z (the policy's activation)."""

    hidden_dims: list[int] = field(default_factory=lambda: [256, 128])
    # phi runs every k policy steps (seed 000: asynchronously, slower than the policy); 1: every step
    every_k_steps: int = bounded(5, COUNT)


@dataclass
class AdaptAlgoCfg:
    num_steps_per_env: int = bounded(24, COUNT)
    num_learning_epochs: int = bounded(2, COUNT)
    gradient_length: int = bounded(1, COUNT)  # per-step batches per optimizer step
    learning_rate: float = bounded(5.0e-4, POSITIVE)
    max_grad_norm: float = bounded(1.0, POSITIVE)
    action_loss_coef: float = bounded(0.0, NON_NEGATIVE)  # > 0 adds MSE to the teacher's actions (not RMA's)


@dataclass
class AdaptCfg:
    teacher: str = MISSING  # the phase-1 checkpoint (a `train` run with algo.env_encoder)
    observations: dict[str, ObsGroupCfg] = field(default_factory=dict)  # the adaptation group
    adaptation: AdaptationModuleCfg = field(default_factory=AdaptationModuleCfg)
    algo: AdaptAlgoCfg = field(default_factory=AdaptAlgoCfg)
    num_envs: int = bounded(1024, COUNT)
    seed: int = 0
    max_iterations: int = bounded(100000, COUNT)
    max_time_min: float | None = bounded(15.0, POSITIVE)
    save_interval: int = bounded(50, COUNT)
    resume: str | None = None
    torch_threads: int = bounded(2, COUNT)
    num_threads: int = bounded(0, COUNT_OR_ZERO)  # physics threads (0: all cores)
    run_name: str = ""
    export: bool = True
    verbose: int = bounded(1, Bound(0, 2, integer=True))  # 0: warnings only, 1: progress, 2: debug


def validate_adapt(cfg) -> None:
    check_bounds(cfg)
    teacher = checkpoints.stored_config(cfg.teacher, "teacher")
    if not teacher or "task" not in teacher:
        raise ConfigError("teacher", f"{cfg.teacher} carries no training config (not a `train` checkpoint?)")
    if not (teacher.get("algo") or {}).get("env_encoder"):
        raise ConfigError("teacher", f"{cfg.teacher} was trained without algo.env_encoder (RMA's phase 1)")
    if set(cfg.observations) != {GROUP}:
        raise ConfigError("observations", f"expected exactly the {GROUP!r} group, got {sorted(cfg.observations)}")
    observations.validate(cfg.observations, "observations", required=(GROUP,))
    check_layer_sizes("adaptation.hidden_dims", cfg.adaptation.hidden_dims)
    if cfg.resume is not None:
        checkpoints.read_checkpoint(cfg.resume, "resume")


def adapt_env_cfg(acfg: AdaptCfg, teacher_cfg: TrainCfg) -> TrainCfg:
    """The phase-1 env with the adaptation group beside its policy and env-parameter groups (no critic)."""
    cfg = copy.deepcopy(teacher_cfg)
    cfg.num_envs, cfg.seed, cfg.sim.num_threads = acfg.num_envs, acfg.seed, acfg.num_threads
    encoder = teacher_cfg.algo.env_encoder
    assert encoder is not None  # validate_adapt
    groups = {g: cfg.task.observations[g] for g in ("policy", encoder.group)}
    cfg.task.observations = {**groups, GROUP: copy.deepcopy(acfg.observations[GROUP])}
    return cfg


def rsl_rl_adapt_cfg(acfg: AdaptCfg, teacher_cfg: TrainCfg) -> dict:
    teacher = rsl_rl_cfg(teacher_cfg)["actor"]
    encoder = teacher_cfg.algo.env_encoder
    assert encoder is not None  # validate_adapt
    student = {
        **teacher,
        "class_name": "locomotion.learn.distill.rma:AdaptedActor",
        "latent_group": GROUP,
        "latent_hidden_dims": list(acfg.adaptation.hidden_dims),
        "every_k_steps": int(acfg.adaptation.every_k_steps),
    }
    a = acfg.algo
    return {
        "num_steps_per_env": a.num_steps_per_env,
        "save_interval": acfg.save_interval,
        "obs_groups": {"student": ["policy", GROUP], "teacher": ["policy", encoder.group]},
        "algorithm": {
            "class_name": "locomotion.learn.distill.rma:AdaptationDistillation",
            "num_learning_epochs": a.num_learning_epochs,
            "gradient_length": a.gradient_length,
            "learning_rate": a.learning_rate,
            "max_grad_norm": a.max_grad_norm,
            "loss_type": "mse",
            "action_loss_coef": a.action_loss_coef,
        },
        "student": student,
        "teacher": teacher,
        "run_name": acfg.run_name,
        "check_for_nan": True,
    }


def build(acfg: AdaptCfg, teacher_cfg: TrainCfg, log_dir=None):
    """(env, runner) for an adaptation config; the teacher's weights are not loaded here."""
    from locomotion.env import LocomotionEnv
    from locomotion.learn.ppo.runner import Runner

    env_cfg = adapt_env_cfg(acfg, teacher_cfg)
    env = LocomotionEnv(env_cfg)
    runner = Runner(
        env,
        rsl_rl_adapt_cfg(acfg, teacher_cfg),
        log_dir=log_dir,
        resolved_cfg=to_plain_dict(OmegaConf.structured(env_cfg)),
    )
    runner.extra_infos = {
        "adapt": OmegaConf.to_container(OmegaConf.structured(acfg), resolve=True),
        "teacher_config": OmegaConf.to_container(OmegaConf.structured(teacher_cfg), resolve=True),
    }
    return env, runner


def load_teacher(runner, path: str) -> None:
    """The phase-1 actor into the teacher, and its policy weights into the adapted actor (phi stays new)."""
    from locomotion.learn.distill.rma import copy_policy

    runner.checkpoint_key = "teacher"
    runner.load(path, load_cfg={"teacher": True, "iteration": False})
    if not runner.alg.teacher_loaded:
        raise RuntimeError(f"teacher weights not loaded from {path}")
    copy_policy(runner.alg.student, runner.alg.teacher)


def adapt(cfg: DictConfig, run_dir: Path) -> Path:
    with checkpoints.run_dir_lock(run_dir):
        return _adapt(cfg, run_dir, time.time())


def _adapt(cfg: DictConfig, run_dir: Path, t_start: float) -> Path:
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(int(cfg.torch_threads))
    OmegaConf.save(cfg, run_dir / "config.yaml", resolve=True)
    acfg: AdaptCfg = to_typed(cfg)
    teacher_cfg: TrainCfg = to_typed(checkpoint_train_cfg(acfg.teacher, "teacher"))
    env, runner = build(acfg, teacher_cfg, log_dir=str(run_dir))
    if acfg.resume:
        runner.resume(acfg.resume)
    else:
        load_teacher(runner, acfg.teacher)
    startup = time.time() - t_start
    log.info(
        f"run dir {run_dir} | adaptation module for {acfg.teacher} | {env.num_envs} envs | start-up {startup:.1f} s"
    )
    runner.learn_timed(
        max_iterations=acfg.max_iterations,
        max_time_min=acfg.max_time_min,
        startup_s=startup,
        label="adaptation",
        timing_file=run_dir / "timing.txt",
    )
    if acfg.export:
        from locomotion.learn.io.export import export_policy, policy_metadata

        policy = runner.alg.get_policy()
        paths = export_policy(
            policy, run_dir / "exported", policy_metadata(env, runner.resolved_cfg or {}, model=policy)
        )
        log.info(f"exported {paths['pt']} and {paths['onnx']} (metadata: {paths['json']})")
    return run_dir
