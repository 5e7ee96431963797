"""The Python API: what the command lines do, from a notebook or a script (docs/api.md).

    from locomotion import api
    run = api.train(["num_envs=256", "max_iterations=20"])      # a new outputs/<date>/<time>_train per call
    result = api.evaluate(run, envs_per_command=8)               # a run dir, a checkpoint, "latest", a run name
    policy, cfg = api.load_policy("latest")
    actions = policy(observations)                               # observations: a TensorDict of the env's groups

Configs are composed exactly as on the command line (same overrides, same checks); a bad value raises a
ConfigError naming the key instead of exiting. Logging goes to the `locomotion` logger (INFO: progress).
"""

from __future__ import annotations

from pathlib import Path

from omegaconf import DictConfig

from locomotion.learn.io.runs import expand_checkpoint_overrides, new_run_dir, resolve_checkpoint
from locomotion.schemas import compose as _compose

_VALIDATORS = {
    "train": "locomotion.learn.ppo.ppo:validate_train",
    "distill": "locomotion.learn.distill.distill:validate_distill",
    "adapt": "locomotion.learn.distill.adapt:validate_adapt",
    "evaluate": "locomotion.eval.config:validate_evaluate",
    "replay": "locomotion.eval.replay:validate_replay",
    "terrain_export": "locomotion.terrain_export:validate",
}


def compose(app: str = "train", overrides: list[str] | tuple[str, ...] = ()) -> DictConfig:
    """App `app`'s config with command-line overrides (checkpoint shortcuts resolved), validated."""
    import importlib

    if app not in _VALIDATORS:
        raise ValueError(f"app: unknown {app!r}; known: {', '.join(_VALIDATORS)}")
    cfg = _compose(app, expand_checkpoint_overrides(list(overrides), app))
    module, func = _VALIDATORS[app].split(":")
    getattr(importlib.import_module(module), func)(cfg)
    return cfg


def train(overrides: list[str] | tuple[str, ...] | DictConfig = (), *, run_dir: str | Path | None = None) -> Path:
    """A PPO training run (`train <overrides>`, or a config from `compose`); returns its run dir."""
    from locomotion.learn.ppo.ppo import train as train_ppo

    cfg = overrides if isinstance(overrides, DictConfig) else compose("train", overrides)
    return train_ppo(cfg, Path(run_dir) if run_dir else new_run_dir("train"))


def distill(overrides: list[str] | tuple[str, ...] | DictConfig = (), *, run_dir: str | Path | None = None) -> Path:
    """A DAgger student (`distill teacher=... <overrides>`); returns its run dir."""
    from locomotion.learn.distill.distill import distill as distill_student

    cfg = overrides if isinstance(overrides, DictConfig) else compose("distill", overrides)
    path = Path(run_dir) if run_dir else new_run_dir("distill")
    path.mkdir(parents=True, exist_ok=True)
    return distill_student(cfg, path)


def adapt(overrides: list[str] | tuple[str, ...] | DictConfig = (), *, run_dir: str | Path | None = None) -> Path:
    """RMA's phase 2 (`adapt teacher=<phase-1 checkpoint> <overrides>`); returns its run dir."""
    from locomotion.learn.distill.adapt import adapt as adapt_module

    cfg = overrides if isinstance(overrides, DictConfig) else compose("adapt", overrides)
    path = Path(run_dir) if run_dir else new_run_dir("adapt")
    path.mkdir(parents=True, exist_ok=True)
    return adapt_module(cfg, path)


def evaluate(checkpoint: str | Path, **settings) -> dict:
    """`evaluate checkpoint=... <settings>` (settings: EvaluateCfg's fields, checked as on the command line):
    the result dict, also written as JSON beside the checkpoint."""
    from omegaconf import OmegaConf

    from locomotion.envcfg import to_typed
    from locomotion.eval import evaluate_checkpoint
    from locomotion.eval.config import validate_evaluate

    cfg = OmegaConf.merge(_compose("evaluate", [f"checkpoint={resolve_checkpoint(str(checkpoint))}"]), settings)
    validate_evaluate(cfg)
    return evaluate_checkpoint(cfg.checkpoint, to_typed(cfg))


def load_policy(checkpoint: str | Path):
    """(policy, training config) of a checkpoint, run dir, run name or "latest"; policy(obs) -> actions."""
    from locomotion.learn.io.policy import load_checkpoint

    return load_checkpoint(resolve_checkpoint(str(checkpoint)))
