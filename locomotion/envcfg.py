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
