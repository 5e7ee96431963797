"""Finding runs and their checkpoints: `checkpoint=latest`, `resume=<run name>`, `teacher=<run dir>`, and
the `runs` listing. A run is a directory holding config.yaml and model_<it>.pt files, under outputs/ or
multirun/ (of the working directory); a student's config.yaml names its teacher."""

from __future__ import annotations

import csv
import math
import re
import time
from dataclasses import dataclass
from pathlib import Path

import yaml

from locomotion.errors import ConfigError

RUN_ROOTS = ("outputs", "multirun")
# the settings that name a checkpoint, per app, and which kind of run each must come from (None: any)
CHECKPOINT_KEYS = {
    "train": {"resume": "train", "init_from": "train"},
    "distill": {"teacher": "train", "resume": "student"},
    "adapt": {"teacher": "train", "resume": "student"},
    "evaluate": {"checkpoint": None},
    "replay": {"checkpoint": None},
}


@dataclass
class Run:
    path: Path
    kind: str  # train or student
    checkpoints: list[Path]  # by iteration

    @property
    def latest(self) -> Path:
        return self.checkpoints[-1]

    @property
    def mtime(self) -> float:
        return self.latest.stat().st_mtime


def _iteration(p: Path) -> int:
    it = p.stem.split("_", 1)[1]
    return int(it) if it.isdigit() else -1


def read_run(path: Path) -> Run | None:
    cfg_file = path / "config.yaml"
    ckpts = sorted((p for p in path.glob("model_*.pt") if _iteration(p) >= 0), key=_iteration)
    if not cfg_file.is_file() or not ckpts:
        return None
    kind = "student" if "teacher" in (yaml.safe_load(cfg_file.read_text()) or {}) else "train"
    return Run(path, kind, ckpts)


def find_runs(roots=RUN_ROOTS) -> list[Run]:
    """Every run under roots, oldest first (by its newest checkpoint)."""
    found = [read_run(c.parent) for r in roots if Path(r).is_dir() for c in Path(r).absolute().rglob("config.yaml")]
    return sorted((r for r in found if r is not None), key=lambda r: r.mtime)


def resolve_checkpoint(value: str, key: str = "checkpoint", *, kind: str | None = None, roots=RUN_ROOTS) -> str:
    """A checkpoint file as given; a run dir: its latest checkpoint; `latest`: the newest run's (of `kind`);
    any other name: the run whose dir path ends with it (e.g. `teacher5/run`, `14-02-11_velocity_go1`)."""
    p = Path(value)
    if p.is_file():
        return value
    if p.is_dir():
        run = read_run(p)
        if run is None:
            raise ConfigError(key, f"{value} is a directory without config.yaml and model_<it>.pt (not a run dir)")
        return str(run.latest)
    runs = [r for r in find_runs(roots) if kind is None or r.kind == kind]
    what = f"{kind} run" if kind else "run"
    if value == "latest":
        if not runs:
            raise ConfigError(key, f"latest: no {what} under {', '.join(roots)}")
        return str(runs[-1].latest)
    named = [r for r in runs if r.path.as_posix().endswith("/" + value.strip("/")) or r.path.name == value]
    if len(named) == 1:
        return str(named[0].latest)
    if named:
        listed = ", ".join(str(r.path) for r in named[:3])
        raise ConfigError(key, f"{value!r} names {len(named)} runs ({listed}...); give more of the path")
    raise ConfigError(
        key, f"checkpoint not found: {value} (not a file, a run dir, `latest`, or a {what} name; `runs` lists them)"
    )


def expand_checkpoint_overrides(argv: list[str], app: str) -> list[str]:
    """key=latest / key=<run name> / key=<run dir> -> key=<checkpoint file>, and pretrained=<name> ->
    checkpoint=<its file>, before Hydra composes (so the run's .hydra/overrides.yaml records the file). A
    sweep's values are resolved one by one."""
    keys = CHECKPOINT_KEYS.get(app, {})
    out = []
    for a in argv:
        key, eq, value = a.partition("=")
        bare = key.lstrip("+")
        if eq and bare == "pretrained" and "checkpoint" in keys:  # a shipped policy by name (pretrained/<name>/)
            from locomotion import pretrained

            out.append(f"checkpoint={_quoted(str(pretrained.checkpoint(value)))}")
            continue
        if eq and bare in keys and value not in ("", "null"):
            values = [value] if Path(value).exists() else value.split(",")  # a path may hold a comma
            value = ",".join(_quoted(resolve_checkpoint(v, bare, kind=keys[bare])) for v in values)
        out.append(f"{key}{eq}{value}" if eq else a)
    return out


def new_run_dir(app: str, root: str = "outputs") -> Path:
    """A fresh run dir outputs/<date>/<time>_<app>, with _2, _3, ... when one was made this second."""
    stamp = time.strftime("%Y-%m-%d/%H-%M-%S")
    for n in range(1, 1000):
        path = Path(root) / f"{stamp}_{app}{'' if n == 1 else f'_{n}'}"
        try:
            path.mkdir(parents=True)
            return path
        except FileExistsError:
            continue
    raise RuntimeError(f"no free run dir under {root}/{stamp}")


def _quoted(path: str) -> str:
    """path as a Hydra override value: quoted when it holds what the override grammar reads as syntax."""
    return path if re.fullmatch(r"[\w./-]+", path) else "'" + path.replace("'", "\\'") + "'"


def summary(run: Run) -> dict:
    """What `runs` shows of a run: task, robot, iterations, and its best training tracking error."""
    cfg = yaml.safe_load((run.path / "config.yaml").read_text()) or {}
    rows = list(csv.DictReader(open(run.path / "metrics.csv"))) if (run.path / "metrics.csv").is_file() else []
    errs = [float(r.get("Metrics/lin_vel_error_m_s") or "nan") for r in rows]
    best = min((e for e in errs if not math.isnan(e)), default=math.nan)
    task = (cfg.get("task") or {}).get("name", "") if run.kind == "train" else f"student of {cfg.get('teacher', '?')}"
    return {
        "run": str(run.path),
        "kind": run.kind,
        "task": task,
        "robot": (cfg.get("robot") or {}).get("name", ""),
        "iterations": int(rows[-1]["iteration"]) if rows else _iteration(run.latest) + 1,
        "best_lin_err_m_s": best,
        "latest": run.latest.name,
    }
