"""`train`: PPO on the batched env. The run dir (Hydra's) holds config.yaml, TensorBoard logs,
metrics.csv, checkpoints model_<it>.pt every save_interval iterations, and exported/ policies.

    train                                   # Go1, flat ground, joystick velocity commands
    train resume=outputs/<run>/model_99.pt  # continue a (killed) run: iteration, optimizer, normalizer, RNG
"""
from __future__ import annotations

import os
import time
from pathlib import Path

import torch
from hydra.core.hydra_config import HydraConfig
from omegaconf import OmegaConf

from locomotion.apps._cli import run, to_container
from locomotion.apps._cli import run_dir as job_run_dir
from locomotion.config import validate_train


def make_env(cfg):
    from locomotion.env import LocomotionEnv
    return LocomotionEnv(cfg, device=cfg.device)


def train(cfg) -> Path:
    t_start = time.time()
    _threads_for_this_job(cfg)
    rank, world = int(os.environ.get("RANK", "0")), int(os.environ.get("WORLD_SIZE", "1"))
    if world > 1:  # torchrun: one env batch per process, each with its own seed
        cfg.seed = int(cfg.seed) + rank
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(int(cfg.torch_threads))
    run_dir = job_run_dir(cfg, "outputs/run")
    if rank == 0:
        OmegaConf.save(cfg, run_dir / "config.yaml", resolve=True)

    from locomotion.learn.runner import Runner, rsl_rl_cfg
    env = make_env(cfg)
    runner = Runner(env, rsl_rl_cfg(cfg), log_dir=str(run_dir) if rank == 0 else None,
                    resolved_cfg=to_container(cfg), device=cfg.device)
    runner.video_every, runner.video_length_s = int(cfg.video_every), float(cfg.video_length_s)
    if cfg.resume:
        runner.load(cfg.resume)
        print(f"resumed from {cfg.resume} at iteration {runner.current_learning_iteration}", flush=True)
    elif cfg.init_from:
        runner.load(cfg.init_from, load_cfg={"actor": True, "critic": True, "optimizer": False, "iteration": False})
        print(f"initialized weights from {cfg.init_from}", flush=True)
    startup = time.time() - t_start
    if world > 1:
        print(f"process {rank}/{world}: {env.num_envs} envs, seed {cfg.seed}", flush=True)
    print(f"run dir {run_dir} | {env.num_envs} envs x {cfg.algo.num_steps_per_env} steps | "
          f"{cfg.max_iterations} iterations | start-up {startup:.1f} s", flush=True)
    t_learn = time.time()
    runner.learn_until(int(cfg.max_iterations), None if cfg.max_time_min is None else 60.0 * cfg.max_time_min)
    wall = time.time() - t_learn
    print(f"training wall time {wall:.1f} s (start-up {startup:.1f} s excluded)", flush=True)
    if cfg.save_rank_weights:
        torch.save(runner.alg.get_policy().state_dict(), run_dir / f"rank{rank}_actor.pt")
    if rank != 0:
        return run_dir
    if cfg.export:
        from locomotion.learn.export import export_policy
        obs_dim = env.get_observations()["policy"].shape[-1]
        paths = export_policy(runner.alg.get_policy(), obs_dim, run_dir / "exported")
        print(f"exported {paths['torchscript']} and {paths['onnx']}", flush=True)
    (run_dir / "timing.txt").write_text(f"startup_s {startup:.2f}\ntrain_wall_s {wall:.2f}\n")
    if cfg.evaluate_at_end:
        from locomotion.apps.evaluate import evaluate_checkpoint
        ckpt = max(run_dir.glob("model_*.pt"), key=lambda p: int(p.stem.split("_")[1]))
        result = evaluate_checkpoint(ckpt, envs_per_command=8, num_threads=int(cfg.sim.num_threads),
                                     output_json=run_dir / "eval_velocity_grid.json")
        value = float(result["summary"][cfg.sweep_metric])
        fall = float(result["summary"]["fall_rate"])
        print(f"evaluate: {cfg.sweep_metric} {value:.4f}, fall rate {fall:.3f}", flush=True)
        return value if value == value else 10.0 + fall  # NaN (every env of a command fell): rank last
    return run_dir


def _threads_for_this_job(cfg) -> None:
    """Under a local parallel sweep (joblib launcher), split the cores between the jobs."""
    try:
        hc = HydraConfig.get()
    except ValueError:
        return
    n_jobs = int(OmegaConf.select(hc, "launcher.n_jobs", default=1) or 1)
    if str(hc.mode) != "RunMode.MULTIRUN" or n_jobs <= 1:
        return
    n_jobs = min(n_jobs, os.cpu_count() or 1)
    per_job = max(1, (os.cpu_count() or 1) // n_jobs)
    if int(cfg.sim.num_threads) == 0:
        cfg.sim.num_threads = per_job
    cfg.torch_threads = min(int(cfg.torch_threads), per_job)


def main():
    run("train", train, validate_train)


if __name__ == "__main__":
    main()
