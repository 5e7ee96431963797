"""Training curves from a run's metrics.csv, as PNGs (`plot-run outputs/<run>`)."""

from __future__ import annotations

import csv
import sys
from pathlib import Path


def read_metrics(run_dir: str | Path) -> dict:
    rows = list(csv.DictReader(open(Path(run_dir) / "metrics.csv")))
    cols = {k: [] for k in rows[0]} if rows else {}
    for r in rows:
        for k in cols:
            v = r.get(k, "")
            cols[k].append(float(v) if v not in ("", None) else float("nan"))
    return cols


RUN_PANELS = [
    ("mean_return", "mean return"),
    ("Metrics/lin_vel_error_m_s", "lin-vel error (m/s)"),
    ("Metrics/ang_vel_error_rad_s", "yaw-rate error (rad/s)"),
    ("mean_episode_length", "episode length"),
]


def plot_runs(
    run_dirs, out_png: str | Path, *, labels=None, x: str = "wall_time_s", panels=RUN_PANELS, log_y: tuple = ()
) -> Path:
    """One panel per (metrics column, title) against wall-clock minutes (or another column, e.g. env_steps);
    by default return, lin/yaw tracking error and episode length. log_y: columns drawn on a log axis."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.4))
    for i, run in enumerate(run_dirs):
        m = read_metrics(run)
        label = labels[i] if labels else Path(run).name
        xs = [v / 60 for v in m[x]] if x == "wall_time_s" else m[x]
        for ax, (key, title) in zip(axes, panels, strict=True):
            if key in m:
                ax.plot(xs, m[key], label=label)
            ax.set_title(title)
            ax.set_xlabel("wall-clock minutes" if x == "wall_time_s" else x)
            ax.grid(alpha=0.3)
            if key in log_y:
                ax.set_yscale("log")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    out = Path(out_png)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def compare_runs_main(
    argv,
    doc: str,
    *,
    eval_json: str,
    evaluate_hint: str,
    header: list[str],
    rows,
    panels=RUN_PANELS,
    plots=(("env_steps", ""), ("wall_time_s", "_wall")),
) -> int:
    """The benchmarks' side-by-side command: `out.png LABEL=RUN_DIR ...` -> a Markdown table (header's columns,
    then rows(label, run_dir) -> list of lines for each run) and one PNG per (x column, file-name suffix) of
    plots. Every RUN_DIR must hold eval_json (made by `evaluate ... evaluate_hint`). Returns the exit code."""
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        print(doc)
        return 2
    out, runs = argv[0], [(label, Path(d)) for label, d in (a.split("=", 1) for a in argv[1:])]
    for label, d in runs:
        if not (d / eval_json).is_file():
            print(f"error: {label}={d}: no {eval_json} (run `evaluate checkpoint=...{evaluate_hint}`)", file=sys.stderr)
            return 2
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for label, d in runs:
        print("\n".join(rows(label, d)))
    labels, dirs = [label for label, _ in runs], [str(d) for _, d in runs]
    pngs = []
    for x, suffix in plots:
        pngs.append(str(Path(out).with_name(Path(out).stem + suffix + Path(out).suffix)))
        plot_runs(dirs, pngs[-1], labels=labels, x=x, panels=panels)
    print(*pngs)
    return 0


def plot_terms(run_dir: str | Path, out_png: str | Path) -> Path:
    """Each reward term's per-second episode contribution, and terrain levels if any."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    m = read_metrics(run_dir)
    xs = [v / 60 for v in m["wall_time_s"]]
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
    for k in m:
        if k.startswith("Episode_Reward/"):
            axes[0].plot(xs, m[k], label=k.split("/", 1)[1])
        if k.startswith("Curriculum/"):
            axes[1].plot(xs, m[k], label=k.split("/", 1)[1])
    axes[0].set_title("reward terms (per second of episode)")
    axes[1].set_title("mean terrain level")
    for ax in axes:
        ax.set_xlabel("wall-clock minutes")
        ax.grid(alpha=0.3)
        if ax.lines:
            ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)
    return Path(out_png)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if not argv:
        print("usage: plot-run RUN_DIR [RUN_DIR ...]  (writes RUN_DIR/curves.png and RUN_DIR/reward_terms.png)")
        return 2
    for run in argv:
        if not (Path(run) / "metrics.csv").is_file():
            print(f"error: {run}: no metrics.csv (is it a train run dir?)", file=sys.stderr)
            return 2
    for run in argv:
        print(plot_runs([run], Path(run) / "curves.png"))
        print(plot_terms(run, Path(run) / "reward_terms.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
