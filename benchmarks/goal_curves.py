"""Goal-reaching runs side by side (seed 002: PPO vs SAC): the `evaluate scenario=goal` table of each and
their training curves against env-steps (<out>.png) and wall-clock minutes (<out>_wall.png).

    .venv/bin/python benchmarks/goal_curves.py out.png LABEL=RUN_DIR [LABEL=RUN_DIR ...]

Each RUN_DIR is a `train task=goal` run with eval_goal.json beside its checkpoints.
"""
import json
import math
import sys
from pathlib import Path

from locomotion.learn.plots import plot_runs, read_metrics

PANELS = [
    ("mean_return", "mean return"),
    ("Episode/goal_success", "episodes that reached a goal"),
    ("Metrics/lin_vel_error_m_s", "error to the goal's velocity command (m/s)"),
    ("mean_episode_length", "episode length"),
]


def rows(label: str, run: Path) -> list[str]:
    m = read_metrics(run)
    ev = json.loads((run / "eval_goal.json").read_text())
    out = []
    for r in ev["rows"]:
        t = "-" if math.isnan(r["time_to_goal_s"]) else f"{r['time_to_goal_s']:.1f}"
        p = "-" if math.isnan(r["path_over_straight"]) else f"{r['path_over_straight']:.2f}"
        air = " ".join(f"{a:.2f}" for a in r["air_time_fraction"])
        out.append(
            f"| {label} | {r['row']} ({r['randomization']}) | {int(m['iteration'][-1])} | {int(m['env_steps'][-1]):,} "
            f"| {m['wall_time_s'][-1] / 60:.1f} | {100 * r['success_rate']:.1f} % | {100 * r['fall_rate']:.1f} % | {t} "
            f"| {p} | {r['mean_abs_pitch_deg']:.1f} | {air} | {r['envs']} |"
        )
    return out


def main(argv) -> int:
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        print(__doc__)
        return 2
    out, runs = argv[0], [(label, Path(d)) for label, d in (a.split("=", 1) for a in argv[1:])]
    for label, d in runs:
        if not (d / "eval_goal.json").is_file():
            print(f"error: {label}={d}: no eval_goal.json (run `evaluate checkpoint=... scenario=goal`)", file=sys.stderr)
            return 2
    print("| run | terrain | iterations | env-steps | train min | success | falls | time to goal (s) | path / straight "
          "| mean abs pitch (deg) | air-time fraction per foot | envs |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for label, d in runs:
        print("\n".join(rows(label, d)))
    labels, dirs = [label for label, _ in runs], [str(d) for _, d in runs]
    plot_runs(dirs, out, labels=labels, x="env_steps", panels=PANELS)
    wall = str(Path(out).with_name(Path(out).stem + "_wall.png"))
    plot_runs(dirs, wall, labels=labels, x="wall_time_s", panels=PANELS)
    print(out, wall)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
