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

from locomotion.learn.plots import plot_runs, read_metrics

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


def main(argv) -> int:
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        print(__doc__)
        return 2
    out, runs = argv[0], [(label, Path(d)) for label, d in (a.split("=", 1) for a in argv[1:])]
    for label, d in runs:
        if not (d / "eval_directions.json").is_file():
            print(f"error: {label}={d}: no eval_directions.json (run `evaluate checkpoint=... scenario=directions`)",
                  file=sys.stderr)
            return 2
    print("| run | bit | iterations | env-steps | train min | training error (m/s) | success | falls | progress in 20 s (m) "
          "| heading drift (deg) | contact fraction L1 L2 L3 R1 R2 R3 | tripod index | envs |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for label, d in runs:
        print("\n".join(rows(label, d)))
    labels, dirs = [label for label, _ in runs], [str(d) for _, d in runs]
    plot_runs(dirs, out, labels=labels, x="wall_time_s", panels=PANELS)
    steps = str(Path(out).with_name(Path(out).stem + "_steps.png"))
    plot_runs(dirs, steps, labels=labels, x="env_steps", panels=PANELS)
    print(out, steps)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
