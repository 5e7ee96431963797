"""Compose an env config without Hydra's CLI (tests, benchmarks, notebooks)."""
from __future__ import annotations

from pathlib import Path

from omegaconf import OmegaConf

from locomotion.config import EnvCfg

CONF_DIR = Path(__file__).resolve().parent.parent / "conf"


def make_env_cfg(robot: str = "go1", task: str = "velocity", terrain: str | None = None, **overrides):
    """EnvCfg from conf/ groups plus dotted overrides, e.g. make_env_cfg(num_envs=16, **{"sim.decimation": 2})."""
    cfg = OmegaConf.structured(EnvCfg)
    parts = {"robot": OmegaConf.load(CONF_DIR / "robot" / f"{robot}.yaml"),
             "task": OmegaConf.load(CONF_DIR / "task" / f"{task}.yaml")}
    if terrain is not None:
        parts["terrain"] = OmegaConf.load(CONF_DIR / "terrain" / f"{terrain}.yaml")
    cfg = OmegaConf.merge(cfg, parts)
    for key, value in overrides.items():
        OmegaConf.update(cfg, key, value, merge=True)
    return cfg


def make_train_cfg(overrides: list[str] | None = None, config_name: str = "train"):
    """The composed training config, exactly as `train <overrides>` would see it."""
    from hydra import compose, initialize_config_dir

    import locomotion.apps._cli  # noqa: F401  (registers the schema)
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3", job_name="api"):
        return compose(config_name=config_name, overrides=list(overrides or []))
