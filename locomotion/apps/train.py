"""`train`: PPO (locomotion/learn/ppo/ppo.py) or SAC (algo=sac, locomotion/learn/sac/sac.py) on the batched env.

train                                   # Go1, flat ground, joystick velocity commands
train algo=sac                          # stable-baselines3's SAC instead of rsl-rl's PPO
train resume=outputs/<run>/model_99.pt  # continue a (killed) run: iteration, optimizer, normalizer, RNG
"""

from __future__ import annotations

import contextlib
import logging
import os
from pathlib import Path

from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, OmegaConf

from locomotion.apps._cli import announce, run, run_dir
from locomotion.learn.ppo.ppo import train as train_ppo
from locomotion.learn.ppo.ppo import validate_train
from locomotion.robot import resolve_robot

log = logging.getLogger(__name__)


def train_in(cfg: DictConfig, path: Path) -> Path:
    """A training run into path, by cfg.algo.name: PPO (rsl-rl) or SAC (stable-baselines3); returns path."""
    if cfg.algo.name == "sac":
        from locomotion.learn.sac.sac import train as train_sac

        return train_sac(cfg, path)
    with tracker_dirs(path):
        return train_ppo(cfg, path)


@contextlib.contextmanager
def tracker_dirs(run_dir: Path):
    """W&B's local files (an offline run, a sync cache) under the run dir instead of ./wandb/, unless
    WANDB_DIR says where; restored after, so that the next run in this process gets its own."""
    given = os.environ.get("WANDB_DIR")
    if given is None:
        os.environ["WANDB_DIR"] = str(Path(run_dir).absolute())
    try:
        yield
    finally:
        if given is None:
            os.environ.pop("WANDB_DIR", None)


def train(cfg: DictConfig):
    """The run dir; with evaluate_at_end, the final checkpoint's sweep metric (what a sweeper minimizes)."""
    _threads_for_this_job(cfg)
    out = train_in(cfg, run_dir(cfg, "train"))
    if int(os.environ.get("RANK", "0")) != 0:
        return out
    announce(f"run dir: {out}")  # also with verbose=0, where its start line is not shown
    ckpt = max(out.glob("model_*.pt"), key=lambda p: int(p.stem.split("_")[1]), default=None)
    if not cfg.evaluate_at_end:
        if cfg.quick_check and ckpt is not None:
            quick_check(ckpt, num_threads=int(cfg.sim.num_threads))
        return out
    from locomotion.eval import evaluate_checkpoint

    assert ckpt is not None
    result = evaluate_checkpoint(
        ckpt, envs_per_command=8, num_threads=int(cfg.sim.num_threads), output_json=str(out / "eval_velocity_grid.json")
    )
    from locomotion.eval.velocity_grid import format_table
    from locomotion.learn.io.trackers import log_evaluation

    log_evaluation(out, result["summary"], format_table(result), step=int(ckpt.stem.split("_")[1]))
    value = float(result["summary"][cfg.sweep_metric])
    fall = float(result["summary"]["fall_rate"])
    log.info(f"evaluate: {cfg.sweep_metric} {value:.4f}, fall rate {fall:.3f}")
    return value if value == value else 10.0 + fall  # NaN (every env of a command fell): rank last


FLAT_TARGETS = {"lin_vel_error_m_s": 0.10, "yaw_rate_error_rad_s": 0.15, "fall_rate": 0.01}  # the README's


def quick_check(ckpt, *, num_threads: int = 0, envs_per_command: int = 4, episode_length_s: float = 10.0):
    """Whether the final policy walks: a small velocity grid (nominal physics, noise off), one line, and
    <run>/quick_check.json. Only for policies that observe a velocity command (not goals, not direction bits)."""
    import json

    from locomotion.eval import velocity_grid as vg
    from locomotion.learn.io.policy import load_checkpoint
    from locomotion.terms.randomization import RandomizationCfg

    policy, train_cfg = load_checkpoint(ckpt)
    if "velocity_command" not in train_cfg.task.observations["policy"].terms:
        return None
    result = vg.evaluate_velocity_grid(
        policy,
        train_cfg,
        envs_per_command=envs_per_command,
        episode_length_s=episode_length_s,
        num_threads=num_threads,
        commands=vg.velocity_grid(train_cfg),
        randomization=RandomizationCfg(name="nominal"),
    )
    s = result["summary"]
    met = all(s[k] <= v for k, v in FLAT_TARGETS.items())  # NaN (all of a command fell): not met
    log.info(
        f"quick check of {ckpt.name} ({envs_per_command} robots x {len(result['rows'])} commands, "
        f"{episode_length_s:g} s, nominal physics): lin err {s['lin_vel_error_m_s']:.3f} m/s, "
        f"yaw err {s['yaw_rate_error_rad_s']:.3f} rad/s, falls {100 * s['fall_rate']:.1f} % "
        f"(targets <= 0.10, <= 0.15, <= 1 %: {'met' if met else 'not met'}; "
        f"`evaluate checkpoint={ckpt.parent}` for the full grid)"
    )
    (ckpt.parent / "quick_check.json").write_text(json.dumps({**result, "checkpoint": str(ckpt), "met": met}, indent=2))
    return result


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
