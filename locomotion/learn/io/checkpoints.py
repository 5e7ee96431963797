"""Reading and writing our checkpoints: the one place that calls torch.load on them.

A checkpoint is rsl-rl's dict (model and optimizer state, `iter`) plus `infos`: the format version, the
resolved config of the run (`config`), the RNG state, the env's schedule (`env_state`), and for a student
its distillation settings and its teacher's config. Every reader (resume, init_from, evaluate, replay,
distill teacher=) goes through `read_checkpoint`, which refuses a missing, truncated, corrupt, foreign or
newer-format file with one line naming the key and the file.
"""

from __future__ import annotations

import fcntl
import os
import random
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf

from locomotion.errors import ConfigError, RunError

FORMAT_VERSION = 1  # infos["format_version"]; a reader refuses a newer one
MODEL_KEYS = ("actor_state_dict", "student_state_dict")  # a train checkpoint has the first, a student the second


def atomic_save(obj, path: str | Path) -> None:
    """Write to a temporary file in the same directory, fsync, then rename over the target. On failure
    (disk full, directory gone unwritable) the temporary file is removed and the target is untouched."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        with open(tmp, "wb") as f:
            torch.save(obj, f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_error(path, e: OSError, last_checkpoint: str | None) -> RunError:
    """The one-line error of a checkpoint that could not be written, naming the last one to resume from."""
    last = f"{last_checkpoint} is intact: resume={last_checkpoint}" if last_checkpoint else "no earlier checkpoint"
    return RunError(f"cannot write checkpoint {path}: {e.strerror or e}; {last}")


def rng_state(env) -> dict:
    return {
        "torch": torch.get_rng_state(),
        "numpy": np.random.get_state(),
        "python": random.getstate(),
        "env": env.gen.get_state(),
    }


def set_rng_state(env, s: dict) -> None:
    torch.set_rng_state(s["torch"])
    np.random.set_state(s["numpy"])
    random.setstate(s["python"])
    env.gen.set_state(s["env"])


def require_file(path: str | Path, key: str = "checkpoint") -> None:
    if not Path(path).is_file():
        raise ConfigError(key, f"checkpoint not found: {path}")


def read_checkpoint(path: str | Path, key: str = "checkpoint") -> dict:
    """The checkpoint's dict; anything but one of our checkpoints is a ConfigError on `key`."""
    require_file(path, key)
    try:
        d = torch.load(str(path), map_location="cpu", weights_only=False)
    except Exception as e:
        raise ConfigError(key, f"cannot read {path} (truncated or corrupt?): {str(e).splitlines()[0]}") from None
    if not isinstance(d, dict) or not any(k in d for k in MODEL_KEYS) or "iter" not in d:
        raise ConfigError(key, f"{path} is not one of our checkpoints (no {' or '.join(MODEL_KEYS)} and iter)")
    version = (d.get("infos") or {}).get("format_version", 1)
    if not isinstance(version, int) or version > FORMAT_VERSION:
        raise ConfigError(key, f"{path} has checkpoint format {version}; this version reads up to {FORMAT_VERSION}")
    return d


def stored_config(path: str | Path, key: str = "checkpoint") -> dict:
    """The resolved config stored in a checkpoint ({} if it has none)."""
    return (read_checkpoint(path, key).get("infos") or {}).get("config") or {}


def run_config_node(path: str | Path, key: str = "checkpoint") -> DictConfig:
    """The run's config: stored inside the checkpoint, else its run dir's config.yaml (older runs)."""
    stored = stored_config(path, key)
    if stored:
        return OmegaConf.create(stored)
    yaml_path = Path(path).parent / "config.yaml"
    if not yaml_path.is_file():
        raise ConfigError(key, f"{path} carries no config and there is no {yaml_path} beside it")
    node = OmegaConf.load(yaml_path)
    if not isinstance(node, DictConfig):
        raise ConfigError(key, f"{yaml_path} is not a mapping")
    return node


@contextmanager
def run_dir_lock(run_dir: Path) -> Iterator[None]:
    """Held while a run writes into run_dir: a second run pointed at the same dir is refused in one line.
    An advisory lock (flock) on run_dir/.lock, released by the OS when the process dies."""
    lock = open(run_dir / ".lock", "a+")
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        lock.seek(0)
        holder = lock.read().strip() or "another process"
        lock.close()
        raise RunError(f"{run_dir} is in use by another run ({holder}); give this one its own hydra.run.dir") from None
    lock.truncate(0)
    lock.write(f"pid {os.getpid()}\n")
    lock.flush()
    try:
        yield
    finally:
        lock.close()


def check_checkpoint_fits(key: str, path: str, cfg) -> None:
    """A checkpoint to resume or start from was trained on this robot, with this action term and the same
    observation columns for the actor and the critic (else its weights would not fit, or mean other things);
    init_from may add terms (learn/ppo/widen.py)."""
    from locomotion.terms import observations

    other = stored_config(path, key)
    if not other:
        return  # an older checkpoint without its config: its weights are checked when loaded
    if other.get("robot", {}).get("name") not in (None, cfg.robot.name):
        raise ConfigError(
            key, f"checkpoint was trained on robot {other['robot']['name']!r}, this run is robot {cfg.robot.name!r}"
        )
    task = other.get("task", {})
    if task.get("actions", {}).get("kind") not in (None, cfg.task.actions.kind):
        raise ConfigError(
            key, f"checkpoint drives actions {task['actions']['kind']!r}, this run {cfg.task.actions.kind!r}"
        )
    for group in ("policy", "critic"):
        theirs = task.get("observations", {}).get(group)
        if theirs is not None and group in cfg.task.observations:
            observations.check_same_layout(
                f"task.observations.{group}",
                cfg.task.observations[group],
                theirs,
                whose=f"the {key} checkpoint's {group}",
                allow_added=key == "init_from",
            )
