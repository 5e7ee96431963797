"""Compose an env config without Hydra's CLI (tests, benchmarks, notebooks)."""
from __future__ import annotations

from pathlib import Path

from omegaconf import OmegaConf

from locomotion.config import TERM_KEY, EnvCfg

CONF_DIR = Path(__file__).resolve().parent.parent / "conf"


def _load_group(group: str, name: str):
    """conf/<group>/<name>.yaml, with a `defaults: [base, _self_]` list applied as Hydra would."""
    node = OmegaConf.load(CONF_DIR / group / f"{name}.yaml")
    bases = [d for d in node.pop("defaults", []) if d != "_self_"]
    return OmegaConf.merge(*[_load_group(group, b) for b in bases], node) if bases else node


def make_env_cfg(robot: str = "go1", task: str = "velocity", terrain: str | None = None,
                 randomization: str | None = None, **overrides):
    """EnvCfg from conf/ groups plus dotted overrides, e.g. make_env_cfg(num_envs=16, **{"sim.decimation": 2})."""
    cfg = OmegaConf.structured(EnvCfg)
    parts = {"robot": _load_group("robot", robot), "task": _load_group("task", task)}
    if terrain is not None:
        parts["terrain"] = _load_group("terrain", terrain)
    if randomization is not None:
        parts["randomization"] = _load_group("randomization", randomization)
    cfg = OmegaConf.merge(cfg, parts)
    for key, value in overrides.items():
        m = TERM_KEY.fullmatch(key)
        if m:  # a term the preset may not have: merged in bare first (OmegaConf cannot create it from a dict)
            OmegaConf.update(cfg, m[1], {m[2]: {}}, merge=True)
        OmegaConf.update(cfg, key, value, merge=True)
    return cfg


def make_train_cfg(overrides: list[str] | None = None, config_name: str = "train"):
    """The composed training config, exactly as `train <overrides>` would see it."""
    from hydra import compose, initialize_config_dir

    import locomotion.apps._cli  # noqa: F401  (registers the schemas)
    import locomotion.apps.distill  # noqa: F401
    import locomotion.apps.evaluate  # noqa: F401
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3", job_name="api"):
        return compose(config_name=config_name,
                       overrides=locomotion.apps._cli.expand_term_overrides(list(overrides or [])))
