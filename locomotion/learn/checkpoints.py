"""Reading and writing our checkpoints: the one place that calls torch.load on them.

A checkpoint is rsl-rl's dict (model and optimizer state, `iter`) plus `infos`: the resolved config of
the run (`config`), the RNG state, the env's schedule (`env_state`), and for a student its distillation
settings and its teacher's config.
"""

from __future__ import annotations

import os
from pathlib import Path

import torch
from omegaconf import DictConfig, OmegaConf

from locomotion.errors import ConfigError


def atomic_save(obj, path: str | Path) -> None:
    """Write to a temporary file in the same directory, fsync, then rename over the target."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    with open(tmp, "wb") as f:
        torch.save(obj, f)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def require_file(path: str | Path, key: str = "checkpoint") -> None:
    if not Path(path).is_file():
        raise ConfigError(key, f"checkpoint not found: {path}")


def read_checkpoint(path: str | Path, key: str = "checkpoint") -> dict:
    """The checkpoint's dict; a missing or unreadable file is a ConfigError on `key`."""
    require_file(path, key)
    try:
        d = torch.load(str(path), map_location="cpu", weights_only=False)
    except Exception as e:
        raise ConfigError(key, f"cannot read {path}: {str(e).splitlines()[0]}") from None
    if not isinstance(d, dict):
        raise ConfigError(key, f"{path} is not one of our checkpoints (a {type(d).__name__})")
    return d


def stored_config(path: str | Path, key: str = "checkpoint") -> dict:
    """The resolved config stored in a checkpoint ({} if it has none)."""
    return (read_checkpoint(path, key).get("infos") or {}).get("config") or {}


def run_config_node(path: str | Path, key: str = "checkpoint") -> DictConfig:
    """The run's config: stored inside the checkpoint, else its run dir's config.yaml (older runs)."""
    stored = stored_config(path, key)
    if stored:
        return OmegaConf.create(stored)
    node = OmegaConf.load(Path(path).parent / "config.yaml")
    assert isinstance(node, DictConfig), f"{Path(path).parent / 'config.yaml'} is not a mapping"
    return node
