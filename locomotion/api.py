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

from locomotion.apps.registry import app_of_config, load
from locomotion.learn.io.runs import expand_checkpoint_overrides, new_run_dir, resolve_checkpoint
from locomotion.schemas import compose as _compose


def compose(app: str = "train", overrides: list[str] | tuple[str, ...] = ()) -> DictConfig:
    """App `app`'s config (its config name: train, distill, adapt, evaluate, replay, terrain_export) with
    command-line overrides (checkpoint shortcuts resolved), validated by the app's own check."""
    spec = app_of_config(app)
    cfg = _compose(app, expand_checkpoint_overrides(list(overrides), app))
    if spec.validate:
        load(spec.validate)(cfg)
    return cfg


def _run(config: str, overrides, run_dir: str | Path | None) -> Path:
    """What the app's command line runs (apps/registry.py's `run`), into run_dir or a new one."""
    cfg = overrides if isinstance(overrides, DictConfig) else compose(config, overrides)
    path = Path(run_dir) if run_dir else new_run_dir(config)
    path.mkdir(parents=True, exist_ok=True)
    spec = app_of_config(config)
    assert spec.run is not None, f"{config} has no Python run"
    return load(spec.run)(cfg, path)


def train(overrides: list[str] | tuple[str, ...] | DictConfig = (), *, run_dir: str | Path | None = None) -> Path:
    """A training run (`train <overrides>`, or a config from `compose`): PPO, or SAC with algo=sac; returns
    its run dir."""
    return _run("train", overrides, run_dir)


def distill(overrides: list[str] | tuple[str, ...] | DictConfig = (), *, run_dir: str | Path | None = None) -> Path:
    """A DAgger student (`distill teacher=... <overrides>`); returns its run dir."""
    return _run("distill", overrides, run_dir)


def adapt(overrides: list[str] | tuple[str, ...] | DictConfig = (), *, run_dir: str | Path | None = None) -> Path:
    """RMA's phase 2 (`adapt teacher=<phase-1 checkpoint> <overrides>`); returns its run dir."""
    return _run("adapt", overrides, run_dir)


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
