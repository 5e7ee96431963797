"""`distill`'s schema and loop: a DAgger student from a trained teacher (rsl-rl Distillation with the
belief student of learn/distill/student.py).

The env is the teacher's (robot, terrain, task, randomization from its checkpoint) with the observation
groups of conf/distill.yaml; the `teacher` group is checked against the teacher's own inputs before
anything is built. A teacher that reads more groups than `policy` (an RMA phase-1 env encoder's, or seed
004's algo.actor_encoders: privileged state and heights) gets them from its own run, noise-free. The run dir holds config.yaml, metrics.csv (behaviour and reconstruction losses),
checkpoints and exported/student.{pt,onnx}.
"""

from __future__ import annotations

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
    PROBABILITY,
    Bound,
    ConfigError,
    bounded,
    check_bounds,
    check_choice,
)
from locomotion.learn.io import checkpoints
from locomotion.errors import check_layer_sizes
from locomotion.learn.ppo.ppo import ACTIVATIONS, TrainCfg, checkpoint_train_cfg, native_bf16, rsl_rl_cfg
from locomotion.terms import observations
from locomotion.terms.observations import ObsGroupCfg

log = logging.getLogger(__name__)


@dataclass
class StudentCfg:
    """The student network (locomotion/learn/distill/student.py)."""

    recurrent: bool = True  # GRU/LSTM belief encoder; false: the MLP ablation
    rnn_type: str = "gru"
    rnn_hidden_dim: int = bounded(256, COUNT)
    rnn_num_layers: int = bounded(1, COUNT)
    hidden_dims: list[int] = field(default_factory=lambda: [256, 128])  # action head
    decoder_hidden_dims: list[int] = field(default_factory=lambda: [256])  # reconstruction head
    activation: str = "elu"
    obs_normalization: bool = True
    init_noise_std: float = bounded(0.1, POSITIVE)  # the student's exploration noise while it collects data


@dataclass
class DistillAlgoCfg:
    num_steps_per_env: int = bounded(24, COUNT)
    num_learning_epochs: int = bounded(5, COUNT)
    gradient_length: int = bounded(8, COUNT)  # BPTT window (steps); must divide num_steps_per_env * num_learning_epochs
    learning_rate: float = bounded(1.0e-3, POSITIVE)
    max_grad_norm: float = bounded(1.0, POSITIVE)
    loss_type: str = "mse"
    privileged_loss_coef: float = bounded(0.5, NON_NEGATIVE)  # seed 004 eq. 5.1
    heights_loss_coef: float = bounded(0.5, NON_NEGATIVE)
    beta: float = bounded(0.0, PROBABILITY)  # DAgger mixing: probability of executing the teacher's action (0: off)
    beta_decay: float = bounded(0.95, PROBABILITY)  # beta *= beta_decay after every update
    use_mixed_precision: bool | None = None  # bf16 autocast in the update; null: where it is native (ppo.native_bf16)


@dataclass
class DistillCfg:
    teacher: str = MISSING  # a train run's checkpoint; robot, terrain, task and randomization come from its run
    observations: dict[str, ObsGroupCfg] = field(default_factory=dict)  # policy (the student), teacher, reconstruction
    heights_term: str | None = "height_scan_feet"  # the reconstruction group's term of clean heights (null: none)
    student: StudentCfg = field(default_factory=StudentCfg)
    algo: DistillAlgoCfg = field(default_factory=DistillAlgoCfg)
    noise_scale_start: float = bounded(0.0, PROBABILITY)  # height-noise curriculum: scale from this ...
    noise_curriculum_iterations: int = bounded(
        100, COUNT_OR_ZERO
    )  # ... to 1 over this many iterations (0: full noise at once)
    num_envs: int = bounded(1024, COUNT)
    seed: int = 0
    max_iterations: int = bounded(100000, COUNT)
    max_time_min: float | None = bounded(45.0, POSITIVE)
    save_interval: int = bounded(50, COUNT)
    resume: str | None = None
    torch_threads: int = bounded(2, COUNT)
    num_threads: int = bounded(0, COUNT_OR_ZERO)  # physics threads (0: all cores)
    run_name: str = ""
    export: bool = True
    verbose: int = bounded(1, Bound(0, 2, integer=True))  # 0: warnings only, 1: progress, 2: debug


STUDENT_GROUPS = ("policy", "teacher", "reconstruction")  # policy: the student's own inputs


def validate_distill(cfg) -> None:
    check_bounds(cfg)
    teacher = checkpoints.stored_config(cfg.teacher, "teacher")
    if not teacher or "task" not in teacher:
        raise ConfigError("teacher", f"{cfg.teacher} carries no training config (not a `train` checkpoint?)")
    observations.validate(cfg.observations, "observations", required=STUDENT_GROUPS)
    if cfg.heights_term is not None and cfg.heights_term not in cfg.observations.reconstruction.terms:
        raise ConfigError("heights_term", f"{cfg.heights_term!r} is not a term of observations.reconstruction")
    observations.check_same_layout(
        "observations.teacher",
        cfg.observations.teacher,
        teacher["task"]["observations"]["policy"],
        whose="the teacher's policy",
    )
    for group in teacher_own_groups(teacher.get("algo") or {}):
        if group in cfg.observations:
            raise ConfigError(
                f"observations.{group}",
                "comes from the teacher's run (its encoder reads it): remove it from the distill config",
            )
    a = cfg.algo
    if (a.num_steps_per_env * a.num_learning_epochs) % a.gradient_length:
        raise ConfigError(
            "algo.gradient_length",
            f"{a.gradient_length} must divide num_steps_per_env x "
            f"num_learning_epochs = {a.num_steps_per_env * a.num_learning_epochs}",
        )
    check_choice("algo.loss_type", a.loss_type, ("mse", "huber"))
    check_layer_sizes("student.hidden_dims", cfg.student.hidden_dims)
    check_layer_sizes("student.decoder_hidden_dims", cfg.student.decoder_hidden_dims)
    check_choice("student.activation", cfg.student.activation, ACTIVATIONS)
    check_choice("student.rnn_type", cfg.student.rnn_type, ("gru", "lstm"))
    if cfg.resume is not None:
        checkpoints.read_checkpoint(cfg.resume, "resume")


def teacher_own_groups(algo) -> list[str]:
    """The groups a teacher reads through its encoders (algo: a train config's, typed or a stored dict)."""
    get = (lambda c, k: c.get(k)) if isinstance(algo, dict) else getattr
    encoder = get(algo, "env_encoder")
    rma = [encoder["group"] if isinstance(encoder, dict) else encoder.group] if encoder else []
    return rma + list(get(algo, "actor_encoders") or {})


def student_env_cfg(dcfg: DistillCfg, teacher_cfg: TrainCfg) -> TrainCfg:
    """The teacher's env config with the student's observation groups, envs and seed."""
    import copy

    cfg = copy.deepcopy(teacher_cfg)
    cfg.num_envs, cfg.seed, cfg.sim.num_threads = dcfg.num_envs, dcfg.seed, dcfg.num_threads
    cfg.task.observations = copy.deepcopy(dcfg.observations)  # replaces the teacher's groups (same schema)
    for group in teacher_own_groups(teacher_cfg.algo):  # RMA's mu, seed 004's privileged state and heights
        cfg.task.observations[group] = copy.deepcopy(teacher_cfg.task.observations[group])
        cfg.task.observations[group].enable_noise = False  # labels on clean inputs, as the `teacher` group's
    return cfg


def rsl_rl_distill_cfg(dcfg: DistillCfg, teacher_cfg: TrainCfg, env) -> dict:
    st, a = dcfg.student, dcfg.algo
    sl = env.obs_manager.term_slices("reconstruction")[dcfg.heights_term] if dcfg.heights_term else slice(0, 0)
    teacher_groups = ["teacher", *teacher_own_groups(teacher_cfg.algo)]
    student = {
        "class_name": "locomotion.learn.distill.student:" + ("BeliefStudent" if st.recurrent else "BeliefStudentMLP"),
        "hidden_dims": list(st.hidden_dims),
        "activation": st.activation,
        "obs_normalization": st.obs_normalization,
        "decoder_hidden_dims": list(st.decoder_hidden_dims),
        "reconstruction_group": "reconstruction",
        "distribution_cfg": {"class_name": "GaussianDistribution", "init_std": st.init_noise_std, "std_type": "scalar"},
    }
    if st.recurrent:
        student.update(rnn_type=st.rnn_type, rnn_hidden_dim=st.rnn_hidden_dim, rnn_num_layers=st.rnn_num_layers)
    return {
        "num_steps_per_env": a.num_steps_per_env,
        "save_interval": dcfg.save_interval,
        "obs_groups": {"student": ["policy"], "teacher": teacher_groups},
        "algorithm": {
            "class_name": "locomotion.learn.distill.student:BeliefDistillation",
            "num_learning_epochs": a.num_learning_epochs,
            "gradient_length": a.gradient_length,
            "learning_rate": a.learning_rate,
            "max_grad_norm": a.max_grad_norm,
            "loss_type": a.loss_type,
            "privileged_loss_coef": a.privileged_loss_coef,
            "heights_loss_coef": a.heights_loss_coef,
            "heights_columns": [sl.start, sl.stop],
            "reconstruction_group": "reconstruction",
            "beta": a.beta,
            "beta_decay": a.beta_decay,
            "use_mixed_precision": bf16_update(a),
        },
        "student": student,
        "teacher": rsl_rl_cfg(teacher_cfg)["actor"],
        "run_name": dcfg.run_name,
        "check_for_nan": True,
    }


def bf16_update(algo: DistillAlgoCfg) -> bool:
    """algo.use_mixed_precision resolved: null is bf16 where this CPU runs it natively (AMX / AVX512-BF16)."""
    return native_bf16("cpu") if algo.use_mixed_precision is None else bool(algo.use_mixed_precision)


def noise_scale(dcfg: DistillCfg, iteration: int) -> float:
    """The height-noise curriculum: noise_scale_start -> 1 linearly over noise_curriculum_iterations."""
    n = dcfg.noise_curriculum_iterations
    frac = 1.0 if n == 0 else min(1.0, iteration / n)
    return dcfg.noise_scale_start + (1.0 - dcfg.noise_scale_start) * frac


def build(dcfg: DistillCfg, teacher_cfg: TrainCfg, log_dir=None):
    """(env, runner) for a distillation config; the teacher's weights are not loaded here."""
    from locomotion.env import LocomotionEnv
    from locomotion.learn.ppo.runner import Runner

    env_cfg = student_env_cfg(dcfg, teacher_cfg)
    env = LocomotionEnv(env_cfg)
    runner = Runner(
        env,
        rsl_rl_distill_cfg(dcfg, teacher_cfg, env),
        log_dir=log_dir,
        resolved_cfg=to_plain_dict(OmegaConf.structured(env_cfg)),
    )
    runner.extra_infos = {
        "distill": OmegaConf.to_container(OmegaConf.structured(dcfg), resolve=True),
        "teacher_config": OmegaConf.to_container(OmegaConf.structured(teacher_cfg), resolve=True),
    }
    return env, runner


def distill(cfg: DictConfig, run_dir: Path) -> Path:
    with checkpoints.run_dir_lock(run_dir):
        return _distill(cfg, run_dir, time.time())


def _distill(cfg: DictConfig, run_dir: Path, t_start: float) -> Path:
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(int(cfg.torch_threads))
    OmegaConf.save(cfg, run_dir / "config.yaml", resolve=True)
    dcfg: DistillCfg = to_typed(cfg)
    teacher_cfg: TrainCfg = to_typed(checkpoint_train_cfg(dcfg.teacher, "teacher"))
    env, runner = build(dcfg, teacher_cfg, log_dir=str(run_dir))
    if dcfg.resume:
        runner.resume(dcfg.resume)
    else:
        runner.checkpoint_key = "teacher"
        runner.load(dcfg.teacher, load_cfg={"teacher": True, "iteration": False})
    from rsl_rl.algorithms import Distillation

    assert isinstance(runner.alg, Distillation)  # rsl_rl_distill_cfg's algorithm
    if not runner.alg.teacher_loaded:
        raise RuntimeError(f"teacher weights not loaded from {dcfg.teacher}")

    def on_iteration(it: int) -> None:
        env.set_height_noise_scale(noise_scale(dcfg, it))

    runner.on_iteration = on_iteration
    on_iteration(runner.current_learning_iteration)
    startup = time.time() - t_start
    bf16 = runner.alg.use_mixed_precision
    log.info(
        f"run dir {run_dir} | student of {dcfg.teacher} | {env.num_envs} envs | update in {'bf16' if bf16 else 'fp32'}"
        f" | start-up {startup:.1f} s"
    )
    runner.learn_timed(
        max_iterations=dcfg.max_iterations,
        max_time_min=dcfg.max_time_min,
        startup_s=startup,
        label="distillation",
        timing_file=run_dir / "timing.txt",
    )
    if dcfg.export:
        from locomotion.learn.io.export import export_policy, policy_metadata

        paths = export_policy(
            runner.alg.get_policy(),
            run_dir / "exported",
            policy_metadata(env, runner.resolved_cfg or {}, model=runner.alg.get_policy()),
            name="student",
        )
        log.info(f"exported {paths['pt']} and {paths['onnx']} (metadata: {paths['json']})")
    return run_dir
