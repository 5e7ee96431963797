"""`train`: PPO (locomotion/learn/ppo.py) or SAC (algo=sac, locomotion/learn/sac.py) on the batched env.

train                                   # Go1, flat ground, joystick velocity commands
train algo=sac                          # stable-baselines3's SAC instead of rsl-rl's PPO
train resume=outputs/<run>/model_99.pt  # continue a (killed) run: iteration, optimizer, normalizer, RNG
"""

from __future__ import annotations

import logging
import os

from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, OmegaConf

from locomotion.apps._cli import run, run_dir
from locomotion.learn.ppo import train as train_ppo
from locomotion.learn.ppo import validate_train
from locomotion.robot import resolve_robot

log = logging.getLogger(__name__)


def train(cfg: DictConfig):
    """The run dir; with evaluate_at_end, the final checkpoint's sweep metric (what a sweeper minimizes)."""
    _threads_for_this_job(cfg)
    if cfg.algo.name == "sac":
        from locomotion.learn.sac import train as train_sac

        out = train_sac(cfg, run_dir(cfg, "train"))
    else:
        out = train_ppo(cfg, run_dir(cfg, "train"))
    if not cfg.evaluate_at_end or int(os.environ.get("RANK", "0")) != 0:
        return out
    from locomotion.eval import evaluate_checkpoint

    ckpt = max(out.glob("model_*.pt"), key=lambda p: int(p.stem.split("_")[1]))
    result = evaluate_checkpoint(
        ckpt, envs_per_command=8, num_threads=int(cfg.sim.num_threads), output_json=str(out / "eval_velocity_grid.json")
    )
    from locomotion.eval.velocity_grid import format_table
    from locomotion.learn.trackers import log_evaluation

    log_evaluation(out, result["summary"], format_table(result), step=int(ckpt.stem.split("_")[1]))
    value = float(result["summary"][cfg.sweep_metric])
    fall = float(result["summary"]["fall_rate"])
    log.info(f"evaluate: {cfg.sweep_metric} {value:.4f}, fall rate {fall:.3f}")
    return value if value == value else 10.0 + fall  # NaN (every env of a command fell): rank last


def _threads_for_this_job(cfg: DictConfig) -> None:
    """Under a local parallel sweep (joblib launcher), split the cores between the jobs."""
    try:
        hc = HydraConfig.get()
    except ValueError:
        return
    # HydraConfig.get() is annotated as the HydraConf dataclass but returns its DictConfig node
    n_jobs = int(OmegaConf.select(hc, "launcher.n_jobs", default=1) or 1)  # pyright: ignore[reportArgumentType]
    if str(hc.mode) != "RunMode.MULTIRUN" or n_jobs <= 1:
        return
    n_jobs = min(n_jobs, os.cpu_count() or 1)
    per_job = max(1, (os.cpu_count() or 1) // n_jobs)
    if int(cfg.sim.num_threads) == 0:
        cfg.sim.num_threads = per_job
    cfg.torch_threads = min(int(cfg.torch_threads), per_job)


def main():
    run("train", train, validate_train, prepare=resolve_robot)


if __name__ == "__main__":
    main()
