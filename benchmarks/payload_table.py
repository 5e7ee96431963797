"""The payload study's tables (issue #25, docs/benchmarks.md): flat tracking over training seeds, and stairs.

    .venv/bin/python benchmarks/payload_table.py flat outputs/payload     # <dir>/flat_<arm>_s<seed>/eval_payload.json
    .venv/bin/python benchmarks/payload_table.py stairs outputs/payload/eval_stairs   # <policy>_<scenario>_<kg>kg.json

flat: `evaluate scenario=dynamics` JSONs, one per training run; each cell is every seed's value and their
median (lin err m/s, yaw err rad/s, falls %). stairs: `evaluate scenario=stairs_up|stairs_down` JSONs, one
row each, and for policies named <arm>_s<seed> each arm's mean and spread over its seeds. Not a test; results
go in docs/benchmarks.md.
"""

import json
import math
import re
import statistics
import sys
from pathlib import Path


KEYS = ("lin_vel_error_m_s", "yaw_rate_error_rad_s", "fall_rate")


def _median(values: list[float]) -> float:
    """The median, a nan (every robot of a command fell) sorting as the worst."""
    return sorted(values, key=lambda v: (math.isnan(v), v))[(len(values) - 1) // 2]


def _per_seed(values: list[float], fmt: str) -> str:
    """Each seed's value and their median."""
    return f"{' / '.join(f'{v:{fmt}}' for v in values)} (median {_median(values):{fmt}})"


def flat(root: Path) -> None:
    runs: dict[str, list[dict]] = {}
    for f in sorted(root.glob("flat_*_s*/eval_payload.json")):
        arm = re.match(r"flat_(.+)_s\d+$", f.parent.name).group(1)  # pyright: ignore[reportOptionalMemberAccess]
        runs.setdefault(arm, []).append({r["row"]: r for r in json.loads(f.read_text())["rows"]})
    if not runs:
        sys.exit(f"no flat_<arm>_s<seed>/eval_payload.json under {root}")
    print("| policy | payload | lin err (m/s) | yaw err (rad/s) | falls (%) | runs |")
    print("|---|---|---|---|---|---|")
    for arm, seeds in runs.items():
        for row in seeds[0]:
            cells = [s[row] for s in seeds if row in s]
            print(
                f"| {arm} | {row} | {_per_seed([c['lin_vel_error_m_s'] for c in cells], '.3f')} "
                f"| {_per_seed([c['yaw_rate_error_rad_s'] for c in cells], '.3f')} "
                f"| {_per_seed([100 * c['fall_rate'] for c in cells], '.1f')} | {len(cells)} |"
            )

    print("\nmedians over the seeds, lin err (m/s) / yaw err (rad/s) / falls (%):\n")
    arms = list(runs)
    print(f"| payload | {' | '.join(arms)} |")
    print(f"|---|{'---|' * len(arms)}")
    for row in runs[arms[0]][0]:
        cells = []
        for arm in arms:
            med = [_median([s[row][k] for s in runs[arm] if row in s]) for k in KEYS]
            cells.append(f"{med[0]:.3f} / {med[1]:.3f} / {100 * med[2]:.1f}")
        print(f"| {row} | {' | '.join(cells)} |")


def _mean_sd(values: list[float], fmt: str) -> str:
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return f"{statistics.fmean(values):{fmt}} +- {sd:{fmt}}"


def stairs(root: Path) -> None:
    print("| policy | scenario | payload (kg) | success (%) | falls (%) | lin err (m/s) | time to goal (s) | robots |")
    print("|---|---|---|---|---|---|---|---|")
    by_arm: dict[tuple[str, str, str], list[dict]] = {}  # policies named <arm>_s<seed>: one cell per arm
    for f in sorted(root.glob("*_stairs_*_*kg.json")):
        policy, scenario, kg = re.match(r"(.+)_(stairs_up|stairs_down)_(.+)kg$", f.stem).groups()  # pyright: ignore[reportOptionalMemberAccess]
        for r in json.loads(f.read_text())["rows"]:
            print(
                f"| {policy} | {scenario} {r['row']} | {kg} | {100 * r['success_rate']:.1f} | {100 * r['fall_rate']:.1f} "
                f"| {r['lin_vel_error_m_s']:.3f} | {r['time_to_goal_s']:.1f} | {r['envs']} |"
            )
            if seeded := re.match(r"(.+)_s\d+$", policy):
                by_arm.setdefault((seeded.group(1), f"{scenario} {r['row']}", kg), []).append(r)
    if not by_arm:
        return
    print("\nover training seeds (mean +- sd):\n")
    print("| arm | scenario | payload (kg) | success (%) | falls (%) | lin err (m/s) | runs |")
    print("|---|---|---|---|---|---|---|")
    for (arm, row, kg), rs in sorted(by_arm.items(), key=lambda kv: (kv[0][1], float(kv[0][2]), kv[0][0])):
        print(
            f"| {arm} | {row} | {kg} | {_mean_sd([100 * r['success_rate'] for r in rs], '.1f')} "
            f"| {_mean_sd([100 * r['fall_rate'] for r in rs], '.1f')} "
            f"| {_mean_sd([r['lin_vel_error_m_s'] for r in rs], '.3f')} | {len(rs)} |"
        )


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("flat", "stairs"):
        sys.exit("usage: payload_table.py flat|stairs DIR")
    (flat if sys.argv[1] == "flat" else stairs)(Path(sys.argv[2]))
