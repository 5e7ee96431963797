"""Shared CLI plumbing: compose and validate before any simulation, one-line errors, exit code 2.

An app is `run(config_name, job, validate)`: a single run is composed and validated once here, before
Hydra sets up its run dir; a multirun's jobs are validated each in its own process, before its simulation.
A ConfigError exits 2 and a RunError 1, each with one line; in a multirun a failing job is recorded as
failed (failed.txt in its dir) and the other jobs go on.
"""

from __future__ import annotations

import logging
import math
import os
import sys
import traceback
from collections.abc import Callable
from typing import NoReturn
from pathlib import Path

import hydra
from omegaconf import DictConfig

from locomotion.envcfg import CONF_DIR
from locomotion.errors import ConfigError, RunError
from locomotion.learn.io.runs import expand_checkpoint_overrides, new_run_dir
from locomotion.schemas import expand_term_overrides, register_schemas

USAGE_EXIT = 2  # a bad config, found before any work
RUN_EXIT = 1  # a run stopped by its surroundings (disk full, run dir in use): RunError
VERBOSITY = {0: logging.WARNING, 1: logging.INFO, 2: logging.DEBUG}  # the apps' `verbose=`
FAILED_FILE = "failed.txt"  # in a multirun job's dir: the one-line reason it failed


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
    return "; ".join(m for m in msgs if m != "None") or type(exc).__name__


def fail(message: str, code: int = USAGE_EXIT) -> NoReturn:
    print(f"error: {message}", file=sys.stderr, flush=True)
    sys.exit(code)


def job_failed(message: str, details: str = "") -> float:
    """A multirun job that failed: its one line on stderr and in <job dir>/failed.txt (sweep-summary lists
    it), and NaN to the sweeper (Optuna records a failed trial; the basic sweeper goes on)."""
    from hydra.core.hydra_config import HydraConfig

    out = Path(HydraConfig.get().runtime.output_dir)
    out.mkdir(parents=True, exist_ok=True)
    (out / FAILED_FILE).write_text(message + "\n" + details)
    print(f"error: job {HydraConfig.get().job.num} failed: {message}", file=sys.stderr, flush=True)
    return math.nan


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
        message = one_line(e)
        keys = [o.split("=", 1)[0].lstrip("+~") for o in overrides]
        if not any(k and k in message for k in keys):  # e.g. a parse error: name the override it came from
            bad = _failing_override(config_name, overrides)
            message = f"{bad}: {message}" if bad else message
        fail(message)


def _failing_override(config_name: str, overrides: list[str]) -> str | None:
    """The first override that fails alone (to parse, or to compose), as the user wrote it."""
    from hydra import compose, initialize_config_dir
    from hydra.core.override_parser.overrides_parser import OverridesParser

    parser = OverridesParser.create()
    for o in overrides:
        try:
            parser.parse_overrides([o])
            with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3", job_name=config_name):
                compose(config_name=config_name, overrides=[o])
        except Exception:
            return o
    return None


def run(
    config_name: str,
    job: Callable[[DictConfig], object],
    validate: Callable,
    *,
    prepare: Callable[[DictConfig], None] | None = None,
) -> None:
    """The app's main: job(cfg) under hydra.main, cfg validated once. prepare(cfg) runs in the job when
    the precheck has already validated (what validation would have filled in: robot=custom's mapping)."""
    from locomotion.apps.help import app_help, wants_help
    from locomotion.apps.registry import app_of_config

    if wants_help(sys.argv[1:]):  # the app's own settings (Hydra's --help lists train's groups for every app)
        print(app_help(app_of_config(config_name).name))
        sys.exit(0)
    register_schemas()
    try:  # checkpoint=latest / <run name> / <run dir> -> the file
        argv = expand_checkpoint_overrides(expand_term_overrides(sys.argv[1:]), config_name)
    except ConfigError as e:
        fail(str(e))
    sys.argv[1:] = argv  # what Hydra composes (and records in .hydra/overrides.yaml)
    multirun = any(a in ("-m", "--multirun") for a in argv)
    info = any(a in ("--help", "-h", "--hydra-help", "--info", "--cfg", "-c") or a.startswith("--cfg") for a in argv)
    checked_here = not multirun and not info
    if checked_here:
        precheck(config_name, argv, validate)

    def checked(cfg: DictConfig):
        logging.getLogger("locomotion").setLevel(VERBOSITY.get(cfg.get("verbose", 1), logging.INFO))
        try:
            if checked_here:
                if prepare is not None:
                    prepare(cfg)
            else:
                validate(cfg)  # multirun jobs are checked here, each before its own simulation
            return job(cfg)
        except (ConfigError, RunError) as e:
            if multirun:
                return job_failed(str(e))
            remove_stub_run_dir(STARTED_FILES)
            fail(str(e), code=USAGE_EXIT if isinstance(e, ConfigError) else RUN_EXIT)
        except Exception as e:
            if multirun:  # one bad trial must not end the sweep: recorded, the sweep goes on
                return job_failed(one_line(e), traceback.format_exc())
            remove_stub_run_dir(STARTED_FILES)
            raise
        finally:
            if int(os.environ.get("RANK", "0")) != 0:  # torchrun: rank 0 alone writes the run
                remove_stub_run_dir(HYDRA_FILES)

    hydra.main(config_path=str(CONF_DIR), config_name=config_name, version_base="1.3")(checked)()


HYDRA_FILES = (".hydra", "*.log")  # what Hydra writes into a run dir before the job starts
STARTED_FILES = (*HYDRA_FILES, ".lock", "config.yaml", "git")  # and what a run writes before its first iteration


def remove_stub_run_dir(stub: tuple[str, ...]) -> None:
    """This job's run dir, if it holds nothing but stub (a run that failed before its first checkpoint, a
    torchrun rank other than 0): removed, so that no half run is left for `runs` or a user to find."""
    import shutil

    from hydra.core.hydra_config import HydraConfig

    path = Path(HydraConfig.get().runtime.output_dir)
    if not path.is_dir() or not all(any(p.match(pattern) for pattern in stub) for p in path.iterdir()):
        return
    if _held_by_another(path / ".lock"):  # a run dir in use (the RunError that ended this job): not ours
        return
    root = logging.getLogger()
    for h in list(root.handlers):  # the job's log file (Hydra's), closed before its dir goes
        if isinstance(h, logging.FileHandler) and Path(h.baseFilename).parent == path.absolute():
            root.removeHandler(h)
            h.close()
    shutil.rmtree(path, ignore_errors=True)
    if stub is STARTED_FILES:
        print(f"removed the unfinished run dir {path}", file=sys.stderr)


def keep_log_beside(result: Path) -> Path | None:
    """The app's log (Hydra's <run dir>/<app>.log, e.g. outputs/eval/<time>/) moved to result's name with
    .log, beside what the app writes, and logging goes on there; Hydra's emptied dir is removed."""
    import shutil

    from hydra.core.hydra_config import HydraConfig

    try:
        run = Path(HydraConfig.get().runtime.output_dir).absolute()
    except ValueError:  # outside Hydra: no log file
        return None
    root, target = logging.getLogger(), result.with_suffix(".log")
    for h in [h for h in root.handlers if isinstance(h, logging.FileHandler)]:
        if Path(h.baseFilename).parent != run:
            continue
        root.removeHandler(h)
        h.close()
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(h.baseFilename, target)
        moved = logging.FileHandler(target)
        moved.setFormatter(h.formatter)
        moved.setLevel(h.level)
        root.addHandler(moved)
    for d in (run, run.parent):  # outputs/eval/<time>, then outputs/eval if that was its last
        if d.is_dir() and not any(d.iterdir()):
            d.rmdir()
    return target


def announce(message: str) -> None:
    """Where the results went: logged, or printed when verbose=0 keeps the log to warnings."""
    logger = logging.getLogger("locomotion")
    if logger.isEnabledFor(logging.INFO):
        logger.info(message)
    else:
        print(message, flush=True)


def _held_by_another(lock: Path) -> bool:
    """Whether another live process holds lock (checkpoints.run_dir_lock's flock)."""
    import fcntl

    if not lock.exists():
        return False
    with open(lock, "a+") as f:
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            return True
        fcntl.flock(f, fcntl.LOCK_UN)
    return False


def run_dir(cfg, app: str) -> Path:
    """Hydra's output dir for this job (created); outside Hydra (a notebook, a test) cfg.run_dir if the
    config has one, else a new outputs/<date>/<time>_<app>[_<n>] per call (runs.new_run_dir)."""
    from hydra.core.hydra_config import HydraConfig

    try:
        path = Path(HydraConfig.get().runtime.output_dir)
    except ValueError:
        return Path(cfg["run_dir"]) if cfg.get("run_dir") else new_run_dir(app)
    path.mkdir(parents=True, exist_ok=True)
    return path
