"""`sweep-summary <multirun dir>`: one table that says which run won.

Reads every job's overrides (.hydra/overrides.yaml) and final metrics (evaluate's JSON when
the job ran it, else the last row of metrics.csv), prints a ranked Markdown table, and writes
summary.md, summary.csv and curves.png (learning curves, one line per job) into the sweep dir.
"""

from __future__ import annotations

import csv
import json
import math
import sys
from pathlib import Path

import yaml

from locomotion.apps._cli import FAILED_FILE

KEYS = [
    ("eval_lin_vel_error_m_s", "eval lin err (m/s)"),
    ("eval_yaw_rate_error_rad_s", "eval yaw err (rad/s)"),
    ("eval_fall_rate", "eval falls"),
    ("train_lin_vel_error_m_s", "train lin err (m/s)"),
    ("mean_return", "return"),
    ("iterations", "iterations"),
    ("wall_time_s", "wall s"),
]


def read_job(job: Path) -> dict | None:
    metrics, failed = job / "metrics.csv", job / FAILED_FILE
    ov_file = job / ".hydra" / "overrides.yaml"
    overrides = yaml.safe_load(ov_file.read_text()) if ov_file.is_file() else []
    if failed.is_file():
        why = failed.read_text().splitlines()[0] if failed.read_text() else "failed"
        return {"job": job.name, "overrides": " ".join(overrides or []) or "(defaults)", "dir": str(job), "failed": why}
    if not metrics.is_file():
        return None
    rows = list(csv.DictReader(open(metrics)))
    last = rows[-1] if rows else {}
    num = lambda v: float(v) if v not in (None, "") else math.nan
    out = {
        "job": job.name,
        "overrides": " ".join(overrides or []) or "(defaults)",
        "dir": str(job),
        "iterations": int(num(last.get("iteration", "nan"))) if last else 0,
        "wall_time_s": num(last.get("wall_time_s")),
        "mean_return": num(last.get("mean_return")),
        "train_lin_vel_error_m_s": num(last.get("Metrics/lin_vel_error_m_s")),
    }
    ev = job / "eval_velocity_grid.json"
    if ev.is_file():
        s = json.loads(ev.read_text())["summary"]
        out.update(
            eval_lin_vel_error_m_s=s["lin_vel_error_m_s"],
            eval_yaw_rate_error_rad_s=s["yaw_rate_error_rad_s"],
            eval_fall_rate=s["fall_rate"],
        )
    return out


def rank_key(j: dict):
    """Evaluated lin-vel error first (NaN last), then the training-time error as a tie-break."""
    ev = j.get("eval_lin_vel_error_m_s", math.nan)
    tr = j.get("train_lin_vel_error_m_s", math.nan)
    return (math.isnan(ev), ev if not math.isnan(ev) else 0.0, math.isnan(tr), tr)


def summarize(sweep_dir: str | Path) -> list[dict]:
    """Every job under sweep_dir (a dir holding .hydra/, at any depth: an override value with a '/' nests
    its job dir), ranked; failed jobs last."""
    job_dirs = sorted({p.parent.parent for p in Path(sweep_dir).rglob(".hydra/overrides.yaml")})
    jobs = [j for j in (read_job(p) for p in job_dirs) if j]
    jobs.sort(key=lambda j: ("failed" in j, rank_key(j)))
    return jobs


def to_markdown(jobs) -> str:
    head = "| rank | job | overrides | " + " | ".join(t for _, t in KEYS) + " |"
    lines = [head, "|" + "---|" * (3 + len(KEYS))]
    for i, j in enumerate(jobs, 1):
        cells = []
        for k, _ in KEYS:
            v = j.get(k, math.nan)
            cells.append(
                "-" if isinstance(v, float) and math.isnan(v) else (f"{v:.3f}" if isinstance(v, float) else str(v))
            )
        if "failed" in j:
            cells = [f"failed: {j['failed']}"] + [""] * (len(KEYS) - 1)
        lines.append(f"| {i} | {j['job']} | {j['overrides']} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if any(a in ("-h", "--help") for a in argv):  # not a dir named --help
        from locomotion.apps.help import app_help

        print(app_help("sweep-summary"))
        return 0
    if len(argv) != 1:
        print("usage: sweep-summary MULTIRUN_DIR", file=sys.stderr)
        return 2
    sweep = Path(argv[0])
    if not sweep.is_dir():
        print(f"error: {sweep}: not a directory", file=sys.stderr)
        return 2
    jobs = summarize(sweep)
    if not jobs:
        print(f"error: {sweep}: no job with a metrics.csv (is it a multirun dir?)", file=sys.stderr)
        return 2
    md = to_markdown(jobs)
    print(md)
    (sweep / "summary.md").write_text(md + "\n")
    with open(sweep / "summary.csv", "w", newline="") as f:
        w = csv.DictWriter(f, ["job", "overrides", *[k for k, _ in KEYS], "failed", "dir"], extrasaction="ignore")
        w.writeheader()
        w.writerows(jobs)
    from locomotion.learn.io.plots import plot_runs

    done = [j for j in jobs if "failed" not in j]
    plot_runs([j["dir"] for j in done], sweep / "curves.png", labels=[j["overrides"] for j in done])
    print(f"wrote {sweep / 'summary.md'}, {sweep / 'summary.csv'}, {sweep / 'curves.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
