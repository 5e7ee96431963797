"""Direction-bits runs side by side (seed 003: PPO vs SAC, with and without the death wall, our recipe): the
`evaluate scenario=directions` table of each and their training curves against wall-clock minutes (<out>.png)
and env-steps (<out>_steps.png).

    .venv/bin/python benchmarks/direction_curves.py out.png LABEL=RUN_DIR [LABEL=RUN_DIR ...]

Each RUN_DIR is a run of a direction-bits task with eval_directions.json beside its checkpoints. The curves'
common measure is the velocity error to the bit's command (every env, every step: episodes of any length); the
table's "training error" is its mean over the last 10 iterations (the stochastic policy).
"""
import json
import sys
from pathlib import Path

from locomotion.learn.io.plots import compare_runs_main, read_metrics

PANELS = [
    ("Metrics/lin_vel_error_m_s", "error to the bit's velocity (m/s)"),
    ("Metrics/ang_vel_error_rad_s", "yaw rate (rad/s)"),
    ("mean_episode_length", "episode length (steps)"),
    ("mean_return", "mean return"),
]


def rows(label: str, run: Path) -> list[str]:
    m = read_metrics(run)
    ev = json.loads((run / "eval_directions.json").read_text())
    err = [v for v in m["Metrics/lin_vel_error_m_s"] if v == v][-10:]  # SAC logs it only when episodes end
    train_err = sum(err) / len(err) if err else float("nan")
    out = []
    for r in ev["rows"]:
        contact = " ".join(f"{c:.2f}" for c in r["contact_fraction"])
        out.append(
            f"| {label} | {r['direction']} | {int(m['iteration'][-1])} | {int(m['env_steps'][-1]):,} "
            f"| {m['wall_time_s'][-1] / 60:.1f} | {train_err:.3f} | {100 * r['success_rate']:.1f} % | {100 * r['fall_rate']:.1f} % "
            f"| {r['progress_m']:.2f} | {r['heading_drift_deg']:.1f} | {contact} | {r['tripod_index']:.2f} "
            f"| {r['envs']} |"
        )
    return out


HEADER = ["run", "bit", "iterations", "env-steps", "train min", "training error (m/s)", "success", "falls",
          "progress in 20 s (m)", "heading drift (deg)", "contact fraction L1 L2 L3 R1 R2 R3", "tripod index", "envs"]


def main(argv) -> int:
    return compare_runs_main(argv, __doc__, eval_json="eval_directions.json", evaluate_hint=" scenario=directions",
                             header=HEADER, rows=rows, panels=PANELS,
                             plots=(("wall_time_s", ""), ("env_steps", "_steps")))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
