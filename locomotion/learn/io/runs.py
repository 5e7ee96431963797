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
    "distill": {"teacher": "train", "resume": "distill"},
    "adapt": {"teacher": "train", "resume": "adapt"},
    "evaluate": {"checkpoint": None},
    "replay": {"checkpoint": None},
}


@dataclass
class Run:
    path: Path
    kind: str  # train, distill or adapt (the two students: `student` names either)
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
    cfg = yaml.safe_load(cfg_file.read_text()) or {}
    kind = "adapt" if "adaptation" in cfg else "distill" if "teacher" in cfg else "train"
    return Run(path, kind, ckpts)


def _is(run: Run, kind: str | None) -> bool:
    return kind is None or run.kind == kind or (kind == "student" and run.kind in ("distill", "adapt"))


def _a(kind: str | None) -> str:
    return f"an {kind}" if str(kind)[0] in "aeiou" else f"a {kind}"


def _check_kind(run: Run | None, value: str, key: str, *, kind: str | None) -> None:
    """A checkpoint of another kind of run (an adapt run to distill's resume=) fails later as a state_dict
    mismatch: here it is one line naming both kinds."""
    if run is not None and not _is(run, kind):
        raise ConfigError(
            key, f"{value}: from {_a(run.kind)} run ({run.path}); {key}= takes {_a(kind)} run's checkpoint"
        )


def find_runs(roots=RUN_ROOTS) -> list[Run]:
    """Every run under roots, oldest first (by its newest checkpoint)."""
    found = [read_run(c.parent) for r in roots if Path(r).is_dir() for c in Path(r).absolute().rglob("config.yaml")]
    return sorted((r for r in found if r is not None), key=lambda r: r.mtime)


def resolve_checkpoint(value: str, key: str = "checkpoint", *, kind: str | None = None, roots=RUN_ROOTS) -> str:
    """A checkpoint file as given; a run dir: its latest checkpoint; `latest`: the newest run's (of `kind`);
    any other name: the run whose dir path ends with it (e.g. `teacher5/run`, `14-02-11_velocity_go1`)."""
    p = Path(value)
    if p.is_file():
        _check_kind(read_run(p.parent), value, key, kind=kind)
        return value
    if p.is_dir():
        run = read_run(p)
        if run is None:
            raise ConfigError(key, f"{value} is a directory without config.yaml and model_<it>.pt (not a run dir)")
        _check_kind(run, value, key, kind=kind)
        return str(run.latest)
    every = find_runs(roots)
    runs = [r for r in every if _is(r, kind)]
    what = f"{kind} run" if kind else "run"
    if value == "latest":
        if not runs:
            others = sorted({r.kind for r in every})
            found = f" (found: {', '.join(f'{k} runs' for k in others)})" if others else ""
            raise ConfigError(key, f"latest: no {what} under {', '.join(roots)}{found}")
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

            out.append(f"checkpoint={_quoted(_from_here(pretrained.checkpoint(value)))}")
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


def _from_here(path: Path) -> str:
    """path relative to the working directory when under it: what a result file records (not this machine's)."""
    return str(path.relative_to(Path.cwd())) if path.is_relative_to(Path.cwd()) else str(path)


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
