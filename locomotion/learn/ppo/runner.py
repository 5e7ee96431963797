"""rsl-rl's OnPolicyRunner with what long CPU runs need: atomic checkpoints that carry the RNG
state, the env's curriculum and the resolved config; a resumed run continues the iteration count,
optimizer, normalizers, RNG streams and curriculum (not the simulator's state: its envs restart);
one progress line per iteration, and a metrics.csv beside the TensorBoard logs. It runs rsl-rl's learn() one
iteration per call, so that a wall-clock budget ends a run after any iteration."""

from __future__ import annotations

import contextlib
import io
import logging
import os
import tempfile
import time
from pathlib import Path
from typing import TYPE_CHECKING, Callable

import numpy as np
from rsl_rl.runners import OnPolicyRunner

from locomotion.errors import ConfigError, RunError
from locomotion.learn.io import checkpoints, trackers
from locomotion.learn.ppo.run_logger import RunLogger

log = logging.getLogger(__name__)

if TYPE_CHECKING:
    from locomotion.env import LocomotionEnv


class Runner(OnPolicyRunner):
    env: LocomotionEnv  # what it steps (OnPolicyRunner types it as any VecEnv)
    logger: RunLogger

    def __init__(
        self,
        env,
        train_cfg: dict,
        log_dir: str | None,
        *,
        resolved_cfg: dict | None = None,
        device: str = "cpu",
        quiet_build: bool = True,
    ):
        out = io.StringIO()
        with contextlib.redirect_stdout(out) if quiet_build else contextlib.nullcontext():
            super().__init__(env, train_cfg, log_dir=log_dir, device=device)
        self.logger = RunLogger(  # rsl-rl's, built as OnPolicyRunner builds it, with our progress line after each log
            self._progress,
            log_dir=log_dir,
            cfg=self.cfg,
            env_cfg=self.env.cfg,
            num_envs=self.env.num_envs,
            is_distributed=self.is_distributed,
            gpu_world_size=self.gpu_world_size,
            gpu_global_rank=self.gpu_global_rank,
            device=self.device,
        )
        self.resolved_cfg = resolved_cfg
        trackers.attach(self.logger, resolved_cfg)  # the config a tracker stores, this project's git state
        self.extra_infos = {}  # more for every checkpoint's infos (distill: its settings, the teacher's config)
        # called with the number of finished iterations (curricula that follow it)
        self.on_iteration: Callable[[int], None] | None = None
        self.total_iterations: int | None = None
        self.deadline: float | None = None  # time.time() after which training stops (max_time_min)
        self.video_every = 0  # record a video every this many iterations (0: never)...
        self.video_length_s = 0.0  # ... of this many seconds
        self.checkpoint_key = "checkpoint"  # the setting a loaded file came from, for error messages
        self.last_checkpoint: str | None = None  # the newest checkpoint this runner wrote
        self._t0 = None
        self._rows = []
        self._saving = True  # False while rsl-rl's learn() runs: learn() below saves

    # ------------------------------------------------------------------ multi-process
    def _configure_multi_gpu(self) -> None:
        """rsl-rl's multi-process path, on CPU too: torchrun sets WORLD_SIZE/RANK/LOCAL_RANK; CPU uses gloo.

        Each process steps its own env batch; rsl-rl all-reduces gradients (and normalizer stats,
        KL) and broadcasts the initial weights from rank 0, which alone logs and saves."""
        world = int(os.getenv("WORLD_SIZE", "1"))
        if world <= 1 or str(self.device).startswith("cuda"):
            return super()._configure_multi_gpu()
        import torch.distributed as dist

        self.gpu_world_size, self.is_distributed = world, True
        self.gpu_local_rank = int(os.getenv("LOCAL_RANK", "0"))
        self.gpu_global_rank = int(os.getenv("RANK", "0"))
        self.cfg["multi_gpu"] = {
            "global_rank": self.gpu_global_rank,
            "local_rank": self.gpu_local_rank,
            "world_size": world,
        }
        if not dist.is_initialized():
            dist.init_process_group(backend="gloo", rank=self.gpu_global_rank, world_size=world)

    # ------------------------------------------------------------------ logging
    def _progress(self, kw: dict, extras: dict) -> None:
        """After rsl-rl's log of iteration kw["it"]: one progress line, a metrics.csv row, the curricula, a video."""
        if getattr(self, "gpu_global_rank", 0) != 0:
            return
        lg = self.logger
        it, total = kw["it"], self.total_iterations or kw["total_it"]
        now = time.time()
        if self._t0 is None:
            self._t0 = now - (kw["collect_time"] + kw["learn_time"])
            self._it0 = kw["start_it"]
        elapsed = now - self._t0
        done = it - self._it0 + 1
        eta = elapsed / done * (total - 1 - it)
        if self.deadline is not None:
            eta = min(eta, max(0.0, self.deadline - now))
        steps = self.cfg["num_steps_per_env"] * self.env.num_envs * getattr(self, "gpu_world_size", 1)
        fps = steps / (kw["collect_time"] + kw["learn_time"])
        ret = float(np.mean(lg.rewbuffer)) if len(lg.rewbuffer) else float("nan")
        eplen = float(np.mean(lg.lenbuffer)) if len(lg.lenbuffer) else float("nan")
        terms = {k.split("/", 1)[1]: v for k, v in extras.items() if k.startswith("Episode_Reward/")}
        top = sorted(terms.items(), key=lambda kv: -abs(kv[1]))[:3]
        top_s = " ".join(f"{k} {v:+.3f}" for k, v in top)
        err = extras.get("Metrics/lin_vel_error_m_s", float("nan"))
        log.info(
            f"it {it + 1}/{total} | ETA {int(eta // 60)}:{int(eta % 60):02d} | {fps:,.0f} steps/s | "
            f"return {trackers.or_dash(ret, '.2f')} | ep len {trackers.or_dash(eplen, '.0f')} | lin err {trackers.or_dash(err, '.3f')} m/s | "
            f"{top_s}"
        )
        row = {
            "iteration": it + 1,
            "wall_time_s": round(elapsed, 2),
            "env_steps": (it + 1) * steps,
            "steps_per_s": round(fps, 1),
            "mean_return": ret,
            "mean_episode_length": eplen,
            "collect_time_s": kw["collect_time"],
            "learn_time_s": kw["learn_time"],
            **{k: float(v) for k, v in kw["loss_dict"].items()},
            **extras,
        }
        self._write_row(row)
        if self.on_iteration is not None:
            self.on_iteration(it + 1)
        self._maybe_start_video(it + 1, steps_left=(total - 1 - it) * self.cfg["num_steps_per_env"])

    def _maybe_start_video(self, iteration: int, steps_left: int) -> None:
        """Every video_every iterations, record env 0 during the next rollout(s) (env.step feeds the recorder),
        if the training has that many steps left. The MP4 is written elsewhere and moved into <run>/videos/ when
        complete, then logged: rsl-rl's writers upload every MP4 they find there, half-written ones too."""
        every = int(getattr(self, "video_every", 0) or 0)
        if not every or iteration % every or self.logger.log_dir is None or getattr(self, "_recording", False):
            return
        steps = int(round(self.video_length_s / self.env.step_dt))
        if steps > steps_left:
            return
        from locomotion.learn.io.replay import VideoRecorder

        path = Path(self.logger.log_dir) / "videos" / f"it_{iteration:05d}.mp4"
        partial = Path(tempfile.mkdtemp(prefix="locomotion-video-")) / path.name
        try:
            recorder = VideoRecorder(self.env, partial)
        except Exception as e:  # no offscreen OpenGL: training goes on without videos
            log.info(f"video disabled: {str(e).splitlines()[0]}")
            self.video_every = 0
            partial.parent.rmdir()
            return
        self._recording = True
        frames_left = [steps]

        def record(env) -> None:
            recorder.log_step()
            frames_left[0] -= 1
            if frames_left[0] <= 0:
                recorder.close()
                env.post_step_hooks.remove(record)
                self._recording = False
                # the iteration whose rollout is running (learn() sets it before each one)
                trackers.log_video(self.logger.writer, partial, path, it=self.current_learning_iteration)

        self.env.post_step_hooks.append(record)

    def _write_row(self, row: dict) -> None:
        if self.logger.log_dir is None:
            return
        path = Path(self.logger.log_dir) / "metrics.csv"
        self._rows.append(row)
        try:
            self._append_row(path)
        except OSError as e:
            raise RunError(
                f"cannot write {path}: {e.strerror or e}; the last checkpoint {self.last_checkpoint} is intact"
            ) from e

    def _append_row(self, path: Path) -> None:
        trackers.append_csv_row(path, self._rows)

    # ------------------------------------------------------------------ checkpoints
    def save(self, path: str, infos: dict | None = None) -> None:
        if not self._saving:  # rsl-rl's learn() saving at its end: of one iteration here, not of the run
            return
        saved = self.alg.save()
        saved["iter"] = self.current_learning_iteration
        saved["infos"] = {
            **self.extra_infos,
            **(infos or {}),
            "format_version": checkpoints.FORMAT_VERSION,
            "rng": checkpoints.rng_state(self.env),
            "config": self.resolved_cfg,
            "env_state": self.env.state_dict() if hasattr(self.env, "state_dict") else None,
        }
        try:
            checkpoints.atomic_save(saved, path)
        except OSError as e:
            raise checkpoints.write_error(path, e, self.last_checkpoint) from e
        self.last_checkpoint = path
        self.logger.save_model(path, self.current_learning_iteration)  # W&B, Neptune: upload it

    # OnPolicyRunner.load's signature, which this overrides
    def load(self, path: str, load_cfg: dict | None = None, strict: bool = True, map_location=None) -> dict:  # noqa: PLR0917
        """Load a checkpoint (through checkpoints.read_checkpoint); the next learn() continues with the
        iteration after the saved one. Weights that do not fit this run's networks are a ConfigError."""
        loaded = checkpoints.read_checkpoint(path, self.checkpoint_key)
        load_iteration = self._load_weights(loaded, path, load_cfg, strict)
        if load_iteration:
            self.current_learning_iteration = loaded["iter"]
        infos = loaded.get("infos") or {}
        if load_cfg is None or load_cfg.get("iteration", False):  # resuming training, not just loading a policy
            self.current_learning_iteration += 1
            if infos.get("rng") is not None:
                checkpoints.set_rng_state(self.env, infos["rng"])
            if infos.get("env_state") is not None and hasattr(self.env, "load_state_dict"):
                self.env.load_state_dict(infos["env_state"])
        return infos

    def init_weights(self, path: str) -> list[str]:
        """init_from: the checkpoint's actor, critic and normalizers, not its optimizer or iteration; observation
        terms this run adds start at zero weight (learn/ppo/widen.py). Returns those, as `group.term`."""
        from locomotion.learn.ppo import widen

        self.checkpoint_key = "init_from"
        loaded = checkpoints.read_checkpoint(path, self.checkpoint_key)
        added = widen.widen_checkpoint(loaded, env=self.env, obs_groups=self.cfg["obs_groups"])
        self._load_weights(loaded, path, {"actor": True, "critic": True, "optimizer": False, "iteration": False}, True)
        return added

    def _load_weights(self, loaded: dict, path: str, load_cfg: dict | None, strict: bool):  # noqa: PLR0917
        """rsl-rl's load of a read checkpoint; weights that do not fit this run's networks are a ConfigError."""
        try:
            return self.alg.load(loaded, load_cfg, strict)
        except (RuntimeError, KeyError) as e:  # state_dict size mismatch, missing keys
            lines = [line.strip() for line in str(e).splitlines() if line.strip()]  # torch's: "...:" then what
            why = " ".join(lines[:2])[:300] if lines else repr(e)
            raise ConfigError(self.checkpoint_key, f"{path} does not fit this run's networks: {why}") from None

    def resume(self, path: str) -> None:
        """Continue a run from its checkpoint: the next learn starts at the iteration after the saved one."""
        self.checkpoint_key = "resume"
        self.load(path)
        self.last_checkpoint = path
        log.info(f"resumed from {path} at iteration {self.current_learning_iteration}")

    def learn_timed(
        self, *, max_iterations: int, max_time_min: float | None, startup_s: float, label: str, timing_file=None
    ) -> float:
        """learn_until with the budget in minutes; prints the wall time (start-up excluded) and writes both
        to timing_file (a run dir's timing.txt) when given. Returns the wall time (s)."""
        t = time.time()
        self.learn_until(max_iterations, None if max_time_min is None else 60.0 * max_time_min)
        wall = time.time() - t
        log.info(f"{label} wall time {wall:.1f} s (start-up {startup_s:.1f} s excluded)")
        if timing_file is not None:
            Path(timing_file).write_text(f"startup_s {startup_s:.2f}\ntrain_wall_s {wall:.2f}\n")
        return wall

    def learn_until(self, total_iterations: int, max_time_s: float | None = None) -> None:
        """Run until total_iterations are done (counting those a resumed checkpoint already did),
        or until max_time_s of wall-clock time has passed; either way the last iteration is saved."""
        self.deadline = None if max_time_s is None else time.time() + max_time_s
        remaining = total_iterations - self.current_learning_iteration
        if remaining > 0:
            self.learn(remaining, init_at_random_ep_len=self.current_learning_iteration == 0)

    def learn(self, num_learning_iterations: int, init_at_random_ep_len: bool = False) -> None:
        """rsl-rl's learn() for num_learning_iterations, one iteration per call; it stops early after the
        iteration that reaches self.deadline. Checkpoints every save_interval iterations and at the end."""
        first = self.current_learning_iteration
        self.total_iterations = first + num_learning_iterations
        for it in range(first, self.total_iterations):
            self.current_learning_iteration = it
            self._saving = False
            try:
                super().learn(1, init_at_random_ep_len=init_at_random_ep_len and it == first)
            finally:
                self._saving = True
            last = it + 1 == self.total_iterations
            time_up = self.deadline is not None and time.time() >= self.deadline and not last
            if self.logger.writer is not None and (it % self.cfg["save_interval"] == 0 or last or time_up):
                self.save(os.path.join(str(self.logger.log_dir), f"model_{it}.pt"))
            if time_up:
                log.info(f"time budget reached after iteration {it + 1}")
                break
        self.logger.close()
