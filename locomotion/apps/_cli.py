"""Shared CLI plumbing: compose and validate before any simulation, one-line errors, exit code 2.

An app is `run(config_name, job, validate)`: a single run is composed and validated once here, before
Hydra sets up its run dir; a multirun's jobs are validated each in its own process, before its simulation.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path

import hydra
from omegaconf import DictConfig

from locomotion.envcfg import CONF_DIR
from locomotion.errors import ConfigError
from locomotion.schemas import expand_term_overrides, register_schemas

USAGE_EXIT = 2


def one_line(exc: BaseException) -> str:
    """Hydra/OmegaConf messages span lines (message, full_key, object_type); keep what names the key."""
    msgs = []
    e = exc
    while e is not None:
        for line in str(e).splitlines():
            line = line.strip()
            if line.startswith("Config search path"):
                break
            if (
                line
                and not line.startswith(("object_type", "reference_type", "To append", "provider="))
                and line not in msgs
            ):
                msgs.append(line)
        e = e.__cause__ or e.__context__
    return "; ".join(msgs) or type(exc).__name__


def fail(message: str) -> None:
    print(f"error: {message}", file=sys.stderr, flush=True)
    sys.exit(USAGE_EXIT)


def check_writable_dir(key: str, path: str) -> None:
    """path (or its nearest existing parent) must be a writable directory."""
    import os

    p = Path(path).absolute()
    while not p.exists():
        p = p.parent
    if not p.is_dir() or not os.access(p, os.W_OK | os.X_OK):
        raise ConfigError(key, f"cannot write under {p}")


def precheck(config_name: str, argv: list[str], validate: Callable) -> None:
    """Compose the config the way Hydra will and validate it; exits 2 with one line on the first bad key."""
    from hydra import compose, initialize_config_dir
    from hydra.errors import HydraException
    from omegaconf.errors import OmegaConfBaseException

    overrides = [a for a in argv if not a.startswith(("hydra.", "hydra/", "+hydra", "-"))]
    try:
        for a in argv:
            if a.startswith("hydra.run.dir="):
                check_writable_dir("hydra.run.dir", a.split("=", 1)[1])
        check_writable_dir("hydra.run.dir", ".")
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3", job_name=config_name):
            cfg = compose(config_name=config_name, overrides=overrides)
        validate(cfg)
    except ConfigError as e:
        fail(str(e))
    except (HydraException, OmegaConfBaseException, ValueError, TypeError) as e:
        fail(one_line(e))


def run(
    config_name: str,
    job: Callable[[DictConfig], object],
    validate: Callable,
    *,
    prepare: Callable[[DictConfig], None] | None = None,
) -> None:
    """The app's main: job(cfg) under hydra.main, cfg validated once. prepare(cfg) runs in the job when
    the precheck has already validated (what validation would have filled in: robot=custom's mapping)."""
    register_schemas()
    argv = expand_term_overrides(sys.argv[1:])
    sys.argv[1:] = argv  # what Hydra composes (and records in .hydra/overrides.yaml)
    multirun = any(a in ("-m", "--multirun") for a in argv)
    info = any(a in ("--help", "-h", "--hydra-help", "--info", "--cfg", "-c") or a.startswith("--cfg") for a in argv)
    checked_here = not multirun and not info
    if checked_here:
        precheck(config_name, argv, validate)

    def checked(cfg: DictConfig):
        if checked_here:
            if prepare is not None:
                prepare(cfg)
        else:
            try:
                validate(cfg)  # multirun jobs are checked here, each before its own simulation
            except ConfigError as e:
                fail(str(e))
        return job(cfg)

    hydra.main(config_path=str(CONF_DIR), config_name=config_name, version_base="1.3")(checked)()


def run_dir(cfg, default: str) -> Path:
    """Hydra's output dir for this job (created); outside Hydra (tests) cfg.run_dir or default."""
    from hydra.core.hydra_config import HydraConfig

    try:
        path = Path(HydraConfig.get().runtime.output_dir)
    except ValueError:
        path = Path(cfg.get("run_dir", default))
    path.mkdir(parents=True, exist_ok=True)
    return path
