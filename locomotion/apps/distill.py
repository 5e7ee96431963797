"""`distill`: a DAgger student from a trained teacher (rsl-rl Distillation, locomotion/learn/student.py).

    distill teacher=outputs/<teacher run>/model_<it>.pt [max_time_min=45]
    distill teacher=... resume=outputs/<distill run>/model_<it>.pt

The env is the teacher's (robot, terrain, task, randomization from its checkpoint) with the observation
groups of conf/distill.yaml; the `teacher` group is checked against the teacher's own inputs before
anything is built. The run dir holds config.yaml, metrics.csv (behaviour and reconstruction losses),
checkpoints and exported/student.{pt,onnx}.
"""
from __future__ import annotations

import time
from pathlib import Path

import torch
from hydra.core.config_store import ConfigStore
from omegaconf import OmegaConf

from locomotion.apps._cli import run, to_container
from locomotion.apps._cli import run_dir as job_run_dir
from locomotion.config import DistillCfg, validate_distill
from locomotion.sensors.height_noise import set_height_noise_scale

ConfigStore.instance().store(name="distill_schema", node=DistillCfg)


def student_env_cfg(dcfg, teacher_cfg):
    """The teacher's env config with the student's observation groups, envs and seed."""
    cfg = teacher_cfg.copy()
    cfg.num_envs, cfg.seed, cfg.sim.num_threads = int(dcfg.num_envs), int(dcfg.seed), int(dcfg.num_threads)
    cfg.task.observations = dcfg.observations  # replaces the teacher's groups (same ObsGroupCfg schema)
    return cfg


def rsl_rl_distill_cfg(dcfg, teacher_cfg, env) -> dict:
    from locomotion.learn.runner import rsl_rl_cfg
    st, a = dcfg.student, dcfg.algo
    sl = env.obs_manager.term_slices("reconstruction")[dcfg.heights_term]
    student = {
        "class_name": "locomotion.learn.student:" + ("BeliefStudent" if st.recurrent else "BeliefStudentMLP"),
        "hidden_dims": list(st.hidden_dims), "activation": st.activation,
        "obs_normalization": bool(st.obs_normalization), "decoder_hidden_dims": list(st.decoder_hidden_dims),
        "reconstruction_group": "reconstruction",
        "distribution_cfg": {"class_name": "GaussianDistribution", "init_std": float(st.init_noise_std),
                             "std_type": "scalar"},
    }
    if st.recurrent:
        student.update(rnn_type=st.rnn_type, rnn_hidden_dim=int(st.rnn_hidden_dim), rnn_num_layers=int(st.rnn_num_layers))
    return {
        "num_steps_per_env": int(a.num_steps_per_env),
        "save_interval": int(dcfg.save_interval),
        "obs_groups": {"student": ["policy"], "teacher": ["teacher"]},
        "algorithm": {"class_name": "locomotion.learn.student:BeliefDistillation",
                      "num_learning_epochs": int(a.num_learning_epochs), "gradient_length": int(a.gradient_length),
                      "learning_rate": float(a.learning_rate), "max_grad_norm": float(a.max_grad_norm),
                      "loss_type": a.loss_type, "privileged_loss_coef": float(a.privileged_loss_coef),
                      "heights_loss_coef": float(a.heights_loss_coef), "heights_columns": [sl.start, sl.stop],
                      "reconstruction_group": "reconstruction", "beta": float(a.beta),
                      "beta_decay": float(a.beta_decay), "use_mixed_precision": bool(a.use_mixed_precision)},
        "student": student,
        "teacher": rsl_rl_cfg(teacher_cfg)["actor"],
        "run_name": dcfg.run_name,
        "check_for_nan": True,
    }


def noise_scale(dcfg, iteration: int) -> float:
    """The height-noise curriculum: noise_scale_start -> 1 linearly over noise_curriculum_iterations."""
    n = int(dcfg.noise_curriculum_iterations)
    frac = 1.0 if n == 0 else min(1.0, iteration / n)
    return float(dcfg.noise_scale_start) + (1.0 - float(dcfg.noise_scale_start)) * frac


def build(dcfg, teacher_cfg, log_dir=None):
    """(env, runner) for a distillation config; the teacher's weights are not loaded here."""
    from locomotion.env import LocomotionEnv
    from locomotion.learn.runner import Runner
    env_cfg = student_env_cfg(dcfg, teacher_cfg)
    env = LocomotionEnv(env_cfg)
    runner = Runner(env, rsl_rl_distill_cfg(dcfg, teacher_cfg, env), log_dir=log_dir,
                    resolved_cfg=to_container(env_cfg))
    runner.extra_infos = {"distill": to_container(dcfg), "teacher_config": to_container(teacher_cfg)}
    return env, runner


def distill(cfg) -> Path:
    from locomotion.apps.evaluate import run_config
    t_start = time.time()
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(int(cfg.torch_threads))
    run_dir = job_run_dir(cfg, "outputs/distill")
    OmegaConf.save(cfg, run_dir / "config.yaml", resolve=True)
    teacher_cfg = run_config(cfg.teacher)
    env, runner = build(cfg, teacher_cfg, log_dir=str(run_dir))
    if cfg.resume:
        runner.load(cfg.resume)
        print(f"resumed from {cfg.resume} at iteration {runner.current_learning_iteration}", flush=True)
    else:
        runner.load(cfg.teacher, load_cfg={"teacher": True, "iteration": False})
    if not runner.alg.teacher_loaded:
        raise RuntimeError(f"teacher weights not loaded from {cfg.teacher}")

    def on_iteration(it: int) -> None:
        set_height_noise_scale(env, noise_scale(cfg, it))
    runner.on_iteration = on_iteration
    env.get_observations()  # builds the noise model, so the first scale applies
    on_iteration(runner.current_learning_iteration)
    startup = time.time() - t_start
    print(f"run dir {run_dir} | student of {cfg.teacher} | {env.num_envs} envs | start-up {startup:.1f} s",
          flush=True)
    t_learn = time.time()
    runner.learn_until(int(cfg.max_iterations), None if cfg.max_time_min is None else 60.0 * cfg.max_time_min)
    wall = time.time() - t_learn
    print(f"distillation wall time {wall:.1f} s (start-up {startup:.1f} s excluded)", flush=True)
    if cfg.export:
        out = run_dir / "exported"
        runner.export_policy_to_jit(str(out), "student.pt")
        runner.export_policy_to_onnx(str(out), "student.onnx")
        print(f"exported {out / 'student.pt'} and {out / 'student.onnx'}", flush=True)
    (run_dir / "timing.txt").write_text(f"startup_s {startup:.2f}\ntrain_wall_s {wall:.2f}\n")
    return run_dir


def main():
    run("distill", distill, validate_distill)


if __name__ == "__main__":
    main()
