"""Goal-reaching runs side by side (seed 002: PPO vs SAC): the `evaluate scenario=goal` table of each and
their training curves against env-steps (<out>.png) and wall-clock minutes (<out>_wall.png).

    .venv/bin/python benchmarks/goal_curves.py out.png LABEL=RUN_DIR [LABEL=RUN_DIR ...]

Each RUN_DIR is a `train task=goal` run with eval_goal.json beside its checkpoints.
"""
import json
import math
import sys
from pathlib import Path

from locomotion.learn.io.plots import compare_runs_main, read_metrics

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


HEADER = ["run", "terrain", "iterations", "env-steps", "train min", "success", "falls", "time to goal (s)",
          "path / straight", "mean abs pitch (deg)", "air-time fraction per foot", "envs"]


def main(argv) -> int:
    return compare_runs_main(argv, __doc__, eval_json="eval_goal.json", evaluate_hint=" scenario=goal",
                             header=HEADER, rows=rows, panels=PANELS)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
