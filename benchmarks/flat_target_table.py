"""The default run's targets (issue #28) over training seeds: each run's grid result, the medians, and which meet.

    .venv/bin/python benchmarks/flat_target_table.py s0=outputs/speed28/dt10_s0 s1=... s2=...

Each LABEL=RUN_DIR is a `train` run dir that `evaluate` has been run on (eval_velocity_grid.json, metrics.csv),
or LABEL=JSON an evaluation of one checkpoint (`evaluate checkpoint=<run>/model_299.pt output_json=...`).
Targets: lin err <= 0.10 m/s, yaw err <= 0.15 rad/s, falls <= 1 %, every foot's air-time fraction at the
0.5 m/s forward command in 0.2-0.8. A nan error (every robot of a command fell) counts as failing. Not a test.
"""

import json
import math
import sys
from pathlib import Path

from locomotion.learn.io.plots import read_metrics

LIN_MAX_M_S, YAW_MAX_RAD_S, FALLS_MAX, AIR_RANGE = 0.10, 0.15, 0.01, (0.2, 0.8)


def run_result(path: Path) -> dict:
    ev = json.loads((path if path.is_file() else path / "eval_velocity_grid.json").read_text())
    rows = {r["command"]: r for r in ev["rows"]}
    if path.is_file():  # one checkpoint: model_<i>.pt is the end of iteration i + 1
        iterations, env_steps = int(Path(ev["checkpoint"]).stem.split("_")[1]) + 1, math.nan
    else:
        m = read_metrics(path)
        iterations, env_steps = int(m["iteration"][-1]), m["env_steps"][-1]
    s = ev["summary"]
    return {
        "iterations": iterations,
        "env_steps": env_steps,
        "lin": s["lin_vel_error_m_s"],
        "yaw": s["yaw_rate_error_rad_s"],
        "falls": s["fall_rate"],
        "turns": (rows["turn_left_1.0"]["yaw_rate_error_rad_s"], rows["turn_right_1.0"]["yaw_rate_error_rad_s"]),
        "air": rows["forward_0.5"]["air_time_fraction"],
    }


def meets(r: dict) -> bool:
    finite = all(math.isfinite(x) for x in (r["lin"], r["yaw"], *r["air"]))
    return (finite and r["lin"] <= LIN_MAX_M_S and r["yaw"] <= YAW_MAX_RAD_S and r["falls"] <= FALLS_MAX
            and all(AIR_RANGE[0] <= a <= AIR_RANGE[1] for a in r["air"]))


def median(values: list) -> float:
    """The middle value (the lower of the two middle ones for an even count); nan sorts last: a failed seed is
    the worst."""
    ordered = sorted(values, key=lambda v: math.inf if math.isnan(v) else v)
    return ordered[(len(ordered) - 1) // 2]


def main(argv: list[str]) -> int:
    if not argv or any("=" not in a for a in argv):
        print(__doc__)
        return 2
    runs = {label: run_result(Path(p)) for label, p in (a.split("=", 1) for a in argv)}
    print("| run | iterations | env-steps | lin err (m/s) | yaw err (rad/s) | falls | in-place turn yaw err (L / R) "
          "| air-time fraction at 0.5 m/s | meets |")
    print("|---|---|---|---|---|---|---|---|---|")
    for label, r in runs.items():
        air = " ".join(f"{a:.2f}" for a in r["air"])
        steps = "-" if math.isnan(r["env_steps"]) else f"{r['env_steps'] / 1e6:.2f}M"
        print(f"| {label} | {r['iterations']} | {steps} | {r['lin']:.3f} | {r['yaw']:.3f} "
              f"| {100 * r['falls']:.1f} % | {r['turns'][0]:.3f} / {r['turns'][1]:.3f} | {air} "
              f"| {'yes' if meets(r) else 'no'} |")
    rs = list(runs.values())
    med = {k: median([r[k] for r in rs]) for k in ("lin", "yaw", "falls")}
    n_ok = sum(meets(r) for r in rs)
    print(f"| median | {median([r['iterations'] for r in rs])} | | {med['lin']:.3f} | {med['yaw']:.3f} "
          f"| {100 * med['falls']:.1f} % | | | {n_ok} of {len(rs)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
