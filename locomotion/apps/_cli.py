"""Shared CLI plumbing: compose and validate before any simulation, one-line errors, exit code 2."""
from __future__ import annotations

import re
import sys
from pathlib import Path
from typing import Callable

import hydra
from hydra.core.config_store import ConfigStore
from omegaconf import DictConfig, OmegaConf

from locomotion.config import TERM_KEY, ConfigError, TrainCfg

CONF_DIR = str(Path(__file__).resolve().parents[2] / "conf")
USAGE_EXIT = 2

cs = ConfigStore.instance()
cs.store(name="train_schema", node=TrainCfg)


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
        value = o[m.end():]
        if fld is None:  # +task.rewards.NAME={weight: -1, params: {...}}
            new.setdefault(table, {})[name] = value
            continue
        new.setdefault(table, {}).setdefault(name, "{}")
        out.append(f"{'++' if deeper else ''}{table}.{name}{fld}{deeper or ''}={value}")
    merges = [f"++{table}={{{', '.join(f'{n}: {v}' for n, v in names.items())}}}" for table, names in new.items()]
    return out if at is None else out[:at] + merges + out[at:]  # where the first one was: after any flags


def one_line(exc: BaseException) -> str:
    """Hydra/OmegaConf messages span lines (message, full_key, object_type); keep what names the key."""
    msgs = []
    e = exc
    while e is not None:
        for line in str(e).splitlines():
            line = line.strip()
            if line.startswith("Config search path"):
                break
            if line and not line.startswith(("object_type", "reference_type", "To append", "provider=")) \
                    and line not in msgs:
                msgs.append(line)
        e = e.__cause__ or e.__context__
    return "; ".join(msgs) or type(exc).__name__


def fail(message: str) -> None:
    print(f"error: {message}", file=sys.stderr, flush=True)
    sys.exit(USAGE_EXIT)


def precheck(config_name: str, argv: list[str], validate: Callable) -> None:
    """Compose the config the way Hydra will and validate it; exits 2 with one line on the first bad key."""
    from hydra import compose, initialize_config_dir
    from hydra.errors import HydraException
    from omegaconf.errors import OmegaConfBaseException

    overrides = [a for a in argv if not a.startswith(("hydra.", "hydra/", "+hydra", "-"))]
    from locomotion.config import check_writable_dir
    try:
        for a in argv:
            if a.startswith("hydra.run.dir="):
                check_writable_dir("hydra.run.dir", a.split("=", 1)[1])
        check_writable_dir("hydra.run.dir", ".")
        with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3", job_name=config_name):
            cfg = compose(config_name=config_name, overrides=overrides)
        validate(cfg)
    except ConfigError as e:
        fail(str(e))
    except (HydraException, OmegaConfBaseException, ValueError, TypeError) as e:
        fail(one_line(e))


def run(config_name: str, task: Callable[[DictConfig], None], validate: Callable) -> None:
    argv = expand_term_overrides(sys.argv[1:])
    sys.argv[1:] = argv  # what Hydra composes (and records in .hydra/overrides.yaml)
    multirun = any(a in ("-m", "--multirun") for a in argv)
    info = any(a in ("--help", "-h", "--hydra-help", "--info", "--cfg", "-c") or a.startswith("--cfg") for a in argv)
    if not multirun and not info:
        precheck(config_name, argv, validate)

    def checked(cfg: DictConfig):
        try:
            validate(cfg)  # multirun jobs are checked here, each before its own simulation
        except ConfigError as e:
            fail(str(e))
        return task(cfg)

    hydra.main(config_path=CONF_DIR, config_name=config_name, version_base="1.3")(checked)()


def run_dir(cfg, default: str) -> Path:
    """Hydra's output dir for this job (created); outside Hydra (tests) cfg.run_dir or default."""
    from hydra.core.hydra_config import HydraConfig
    try:
        path = Path(HydraConfig.get().runtime.output_dir)
    except ValueError:
        path = Path(cfg.get("run_dir", default))
    path.mkdir(parents=True, exist_ok=True)
    return path


def to_container(cfg) -> dict:
    return OmegaConf.to_container(cfg, resolve=True)
