"""Every app's schema under its config name, and composing an app's config from Python exactly as its
command line would (tests, benchmarks, notebooks):

    from locomotion.schemas import make_train_cfg
    cfg = make_train_cfg(["+experiment=teacher_rough", "num_envs=64"])
"""

from __future__ import annotations

import hashlib
import re

from hydra.core.config_store import ConfigStore
from omegaconf import OmegaConf

from locomotion.apps.registry import APPS, load
from locomotion.envcfg import CONF_DIR, TERM_KEY


def job_dirname(num: int, overrides: str) -> str:
    """A multirun job's dir (conf/train.yaml hydra.sweep.subdir): its number and overrides, floats to 4
    significant digits, '/' as '-', cut to 120 characters (with a hash of the whole) for the file system."""
    parts = []
    for item in overrides.split(","):
        key, eq, value = item.partition("=")
        try:
            value = value if float(value).is_integer() else f"{float(value):.4g}"
        except ValueError:
            pass
        parts.append(re.sub(r"[^\w.=,@-]", "", f"{key}{eq}{value}".replace("/", "-")))  # no quotes, braces, +
    name = f"{num}_{','.join(parts)}" if overrides else str(num)
    if len(name) > 120:
        name = f"{name[:110]}~{hashlib.sha1(name.encode()).hexdigest()[:8]}"
    return name


# at import: a joblib worker resolves its job dir after unpickling the app, which imports this module
OmegaConf.register_new_resolver("job_dirname", job_dirname, replace=True)

SCHEMAS = {a.config: load(a.schema) for a in APPS.values() if a.config and a.schema}  # the Hydra apps'


# Term tables are Dict[str, <term dataclass>] nodes, and OmegaConf cannot add a key to one from an override:
# `+task.rewards.stand_still.weight=-0.5` fails with "dict is not a subclass of RewardTermCfg", and a merge
# (`task.rewards={stand_still: {}}`) is refused by the struct flag. A forced merge of the bare name works and
# gives the term its defaults; then the user's override applies as a plain one, which the schema checks.
_NEW_TERM = re.compile(r"^\+\+?" + TERM_KEY.pattern + "=")


def expand_term_overrides(overrides: list[str]) -> list[str]:
    """`+task.rewards.NAME.FIELD=V` -> `++task.rewards={NAME:{}}`, `task.rewards.NAME.FIELD=V` (also for
    terminations and observation terms; `+task.rewards.NAME={...}` is merged whole); keys below a field
    (`.params.x`) keep a `++`, as params are free-form. A sweep (`=a,b`) stays a sweep. One merge per table,
    before the field overrides: a sweeper keeps one override per key."""
    new: dict[str, dict[str, str]] = {}  # table -> name -> "{}" or the user's dict
    out, at = [], None
    for o in overrides:
        m = _NEW_TERM.match(o)
        if not m:
            out.append(o)
            continue
        at = len(out) if at is None else at
        table, name, fld, deeper = m.groups()
        value = o[m.end() :]
        if fld is None:  # +task.rewards.NAME={weight: -1, params: {...}}
            new.setdefault(table, {})[name] = value
            continue
        new.setdefault(table, {}).setdefault(name, "{}")
        out.append(f"{'++' if deeper else ''}{table}.{name}{fld}{deeper or ''}={value}")
    merges = [f"++{table}={{{', '.join(f'{n}: {v}' for n, v in names.items())}}}" for table, names in new.items()]
    return out if at is None else out[:at] + merges + out[at:]  # where the first one was: after any flags


def register_schemas() -> None:
    """conf/<app>.yaml's `defaults: [<app>_schema, ...]` resolve to these (Hydra's ConfigStore)."""
    cs = ConfigStore.instance()
    for name, node in SCHEMAS.items():
        cs.store(name=f"{name}_schema", node=node)


def compose(config_name: str, overrides: list[str] | None = None):
    """The composed config of app config_name (train, distill, ...) with CLI-style overrides."""
    from hydra import compose as hydra_compose
    from hydra import initialize_config_dir

    register_schemas()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3", job_name="api"):
        return hydra_compose(config_name=config_name, overrides=expand_term_overrides(list(overrides or [])))


def make_train_cfg(overrides: list[str] | None = None, config_name: str = "train"):
    """The composed training config, exactly as `train <overrides>` would see it."""
    return compose(config_name, overrides)
