"""An `algo=sac` run around stable-baselines3's learn(): iterations of num_steps_per_env batched env steps,
one progress line, metrics.csv row and TensorBoard point each (the columns PPO's runner writes, so
`plot-run` and the benchmarks read both), atomic checkpoints every save_interval iterations and at the end
(the time budget included), and resume."""

from __future__ import annotations

import copy
import logging
import math
import time
from pathlib import Path

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from locomotion.errors import ConfigError, RunError
from locomotion.learn.io import checkpoints
from locomotion.learn.sac import sac_checkpoints as sac
from locomotion.learn.io.trackers import append_csv_row, or_dash

log = logging.getLogger(__name__)


class Progress(BaseCallback):
    def __init__(self, model, policy, cfg, run_dir: Path, *, resolved_cfg: dict):  # noqa: PLR0917
        super().__init__()
        self.model_, self.policy, self.cfg, self.run_dir = model, policy, cfg, run_dir
        self.resolved_cfg = resolved_cfg
        self.venv = model.get_env().unwrapped if hasattr(model.get_env(), "unwrapped") else model.get_env()
        self.env = self.venv.env
        self.steps_per_it = int(cfg.algo.num_steps_per_env)
        self.iteration = 0  # finished iterations
        self.last_checkpoint: str | None = None
        self.rows: list[dict] = []
        self._writer = None
        self._learn_s = 0.0
        train = model.train

        def timed_train(*args, **kwargs):  # the update's share of the wall clock
            t = time.perf_counter()
            train(*args, **kwargs)
            self._learn_s += time.perf_counter() - t

        model.train = timed_train

    # ------------------------------------------------------------------ the loop
    def learn(self, max_iterations: int, max_time_min: float | None) -> float:
        self.total = max_iterations
        self.deadline = None if max_time_min is None else time.time() + 60.0 * max_time_min
        remaining = max_iterations - self.iteration
        t = self._t0 = self._t_it = time.time()
        self._it0, self._steps_in_it = self.iteration, 0
        if remaining > 0:
            steps = remaining * self.steps_per_it * self.env.num_envs
            self.model_.learn(steps, callback=self, log_interval=None, reset_num_timesteps=self.iteration == 0)
            if self.iteration > self._it0 and self.last_checkpoint != self._path(self.iteration - 1):
                self.save()
        if self._writer is not None:
            self._writer.close()
        return time.time() - t

    def _on_step(self) -> bool:
        self._steps_in_it += 1
        if self._steps_in_it < self.steps_per_it:
            return True
        self._steps_in_it = 0
        self.iteration += 1
        self._log_iteration()
        if self.iteration % int(self.cfg.save_interval) == 0:
            self.save()
        time_up = self.deadline is not None and time.time() >= self.deadline
        if time_up and self.iteration < self.total:
            self.save()
            log.info(f"time budget reached after iteration {self.iteration}")
        return not time_up and self.iteration < self.total

    # ------------------------------------------------------------------ logging
    def _log_iteration(self) -> None:
        now = time.time()
        it_s, learn_s = now - self._t_it, self._learn_s
        self._t_it, self._learn_s = now, 0.0
        elapsed = now - self._t0
        done = self.iteration - self._it0
        eta = elapsed / done * (self.total - self.iteration)
        if self.deadline is not None:
            eta = min(eta, max(0.0, self.deadline - now))
        v, n = self.venv, self.env.num_envs
        ret = float(np.mean(v.returns)) if v.returns else float("nan")
        eplen = float(np.mean(v.lengths)) if v.lengths else float("nan")
        extras = {**_mean_logs(v.episode_logs), **_mean_logs(v.step_metrics)}  # errors: every step, as PPO's
        v.episode_logs.clear()
        v.step_metrics.clear()
        losses = {
            k.split("/", 1)[1]: float(x) for k, x in self.model_.logger.name_to_value.items() if k.startswith("train/")
        }
        fps = self.steps_per_it * n / it_s
        err = extras.get("Metrics/lin_vel_error_m_s", float("nan"))
        log.info(
            f"it {self.iteration}/{self.total} | ETA {int(eta // 60)}:{int(eta % 60):02d} | {fps:,.0f} steps/s | "
            f"return {or_dash(ret, '.2f')} | ep len {or_dash(eplen, '.0f')} | lin err {or_dash(err, '.3f')} m/s | "
            f"updates {int(self.model_._n_updates)} | ent coef {or_dash(losses.get('ent_coef', math.nan), '.3g', 'warming up')}"
        )
        row = {
            "iteration": self.iteration,
            "wall_time_s": round(elapsed, 2),
            "env_steps": int(self.model_.num_timesteps),
            "steps_per_s": round(fps, 1),
            "mean_return": ret,
            "mean_episode_length": eplen,
            "collect_time_s": it_s - learn_s,
            "learn_time_s": learn_s,
            "updates": int(self.model_._n_updates),
            **losses,
            **extras,
        }
        self.rows.append(row)
        try:
            append_csv_row(self.run_dir / "metrics.csv", self.rows)
        except OSError as e:
            raise RunError(
                f"cannot write metrics.csv: {e.strerror or e}; the last checkpoint {self.last_checkpoint} is intact"
            ) from e
        self._tensorboard(row)

    def _tensorboard(self, row: dict) -> None:
        if self._writer is None:
            from torch.utils.tensorboard import SummaryWriter

            self._writer = SummaryWriter(log_dir=str(self.run_dir))
        for k, x in row.items():
            if k != "iteration" and isinstance(x, (int, float)) and x == x:
                self._writer.add_scalar(k if "/" in k else f"Train/{k}", x, self.iteration)

    # ------------------------------------------------------------------ checkpoints
    def _path(self, iteration: int) -> str:
        return str(self.run_dir / f"model_{iteration}.pt")

    def deterministic_policy(self):
        rms = sac.obs_rms(self.model_)
        mean, var = (rms["mean"], rms["var"]) if rms else (None, None)
        return copy.deepcopy(self.policy).copy_from(self.model_.actor, mean, var).eval()

    def save(self) -> None:
        """model_<it>.pt, it = the last finished iteration (0-based, as PPO's), and the replay buffer beside it;
        the buffer first, so a checkpoint never names a buffer that was not written."""
        it = self.iteration - 1
        infos = {
            "format_version": checkpoints.FORMAT_VERSION,
            "algo": "sac",
            "rng": checkpoints.rng_state(self.env),
            "config": self.resolved_cfg,
            "env_state": self.env.state_dict(),
        }
        path = self._path(it)
        try:
            sac.save_buffer(self.model_, self.run_dir / sac.BUFFER_FILE, it)
            checkpoints.atomic_save(
                sac.save_state(self.model_, self.deterministic_policy(), iteration=it, infos=infos), path
            )
        except OSError as e:
            raise checkpoints.write_error(path, e, self.last_checkpoint) from e
        self.last_checkpoint = path

    def init_weights(self, path: str) -> None:
        """A new run from another SAC run's networks, optimizers, entropy coefficient and observation statistics
        (init_from: seed 003's fine-tune); counters and RNG start fresh, and the empty buffer fills with
        learning_starts random transitions first."""
        saved = checkpoints.read_checkpoint(path, "init_from")
        if "sb3" not in saved:
            raise ConfigError("init_from", f"{path} is not an algo=sac checkpoint (train algo=ppo init_from=...)")
        sac.load_weights(self.model_, saved, "init_from")
        log.info(f"initialized weights from {path}")

    def resume(self, path: str) -> None:
        saved = checkpoints.read_checkpoint(path, "resume")
        if "sb3" not in saved:
            raise ConfigError(
                "resume", f"{path} is not an algo=sac checkpoint (train algo=ppo resume=... continues it)"
            )
        sac.load_state(self.model_, saved, "resume")
        infos = saved.get("infos") or {}
        checkpoints.set_rng_state(self.env, infos["rng"])
        self.env.load_state_dict(infos["env_state"])
        self.iteration = int(saved["iter"]) + 1
        self.last_checkpoint = path
        buffer = Path(path).parent / sac.BUFFER_FILE
        if sac.load_buffer(self.model_, buffer, int(saved["iter"])):
            log.info(f"resumed from {path} at iteration {self.iteration}, with its replay buffer")
        else:  # learn after a new warm-up of random actions, not on an empty buffer
            self.model_.learning_starts += self.model_.num_timesteps
            log.warning(
                f"resumed from {path} at iteration {self.iteration} without a replay buffer ({buffer} is missing "
                "or from another iteration): the networks, optimizers and counters are restored, the buffer refills"
            )


def _mean_logs(logs: list[dict]) -> dict[str, float]:
    acc: dict[str, list[float]] = {}
    for ep in logs:
        for k, x in ep.items():
            acc.setdefault(k, []).append(float(x))
    return {k: float(np.mean(x)) for k, x in acc.items()}
