"""Side-by-side table and learning curves of finished training runs (robots, action spaces, recipes).

    .venv/bin/python benchmarks/compare_runs.py out.png LABEL=RUN_DIR [LABEL=RUN_DIR ...]

Each RUN_DIR is a `train` run dir that `evaluate` has been run on (it reads eval_velocity_grid.json there).
The PNG has return, tracking errors and episode length against env-steps, and <out>_wall.png the same against
wall-clock minutes; the Markdown table on stdout has
the run's length and the evaluation summary, with mean |torque| averaged over the grid's commands.
"""
import json
import math
import sys
from pathlib import Path

from locomotion.learn.io.plots import compare_runs_main, read_metrics


def row(label: str, run: Path) -> str:
    m = read_metrics(run)
    ev = json.loads((run / "eval_velocity_grid.json").read_text())
    s, rows = ev["summary"], ev["rows"]
    torque = sum(r["mean_abs_torque_Nm"] for r in rows) / len(rows)
    fwd = next((r for r in rows if r["command"].startswith("forward")), None)  # the slower forward row
    air = " ".join(f"{a:.2f}" for a in fwd["air_time_fraction"]) if fwd else "-"
    cot = fwd["cost_of_transport"] if fwd else math.nan
    return (f"| {label} | {int(m['iteration'][-1])} | {int(m['env_steps'][-1]):,} | {m['wall_time_s'][-1] / 60:.1f} "
            f"| {m['mean_return'][-1]:.2f} | {s['lin_vel_error_m_s']:.3f} | {s['yaw_rate_error_rad_s']:.3f} "
            f"| {100 * s['fall_rate']:.1f} % | {torque:.2f} | {cot:.2f} | {air} |")


HEADER = ["run", "iterations", "env-steps", "train min", "final return", "lin err (m/s)", "yaw err (rad/s)", "falls",
          "mean abs torque (N m)", "CoT, slow forward", "air-time fraction, slow forward"]


def main(argv) -> int:
    return compare_runs_main(argv, __doc__, eval_json="eval_velocity_grid.json", evaluate_hint="",
                             header=HEADER, rows=lambda label, d: [row(label, d)])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
