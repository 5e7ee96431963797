"""RMA's table over training seeds (issues #25 and #62 item 5, docs/benchmarks.md sections 36 and 51): what
benchmarks/rma_table.sh or benchmarks/rma_wide.sh wrote per seed.

    .venv/bin/python benchmarks/rma_seeds.py outputs/rma      # reads <dir>/s<seed>/<arm>/eval_dynamics.json
    .venv/bin/python benchmarks/rma_seeds.py outputs/rma eval_far.json   # another scenario=dynamics JSON per arm
    .venv/bin/python benchmarks/rma_seeds.py outputs/rma_wide --metric lin_vel_error_all_m_s   # section 51
    .venv/bin/python benchmarks/rma_seeds.py outputs/rma_wide --metric lin_vel_error_all_m_s \
        --rows payload_mass_kg=4 payload_mass_kg=8 payload_mass_kg=10   # the comparison over some rows

One row per physics row of scenario=dynamics, over the arms every seed has (phase1 and baseline at least); each
cell is every seed's lin err (m/s) and falls (%), and their mean. Below it, per seed: issue #62's comparison (the
oracle's gap to the baseline over the rows' mean, and the share of it phi closes where the gap is positive) and
issue #25's counts (phi within 10 % of the true z; phi against the baseline). Not a test.
"""

import argparse
import json
import statistics
import sys
from pathlib import Path

ARMS = {
    "phase1": "true z = e(mu)",
    "phase2": "RMA: z_hat = phi(history)",
    "student": "DAgger student",
    "baseline": "no adaptation",
}


def load(root: Path, name: str) -> dict[str, dict[str, dict[str, dict]]]:
    """seed dir name -> arm -> physics row -> that row's summary, for the seed dirs with phase1 and baseline
    evaluated, over the arms they all have."""
    found = sorted(d for d in root.glob("s*") if d.is_dir())
    dirs = [d for d in found if (d / "phase1" / name).is_file() and (d / "baseline" / name).is_file()]
    if not dirs:
        sys.exit(f"rma_seeds.py: no s<seed>/phase1/{name} with s<seed>/baseline/{name} under {root}")
    if len(dirs) < len(found):
        print(f"left out (not evaluated yet): {', '.join(d.name for d in found if d not in dirs)}")
    arms = [a for a in ARMS if all((d / a / name).is_file() for d in dirs)]
    return {
        d.name: {a: {r["row"]: r for r in json.loads((d / a / name).read_text())["rows"]} for a in arms} for d in dirs
    }


def cell(values: list[float], fmt: str) -> str:
    return f"{' / '.join(f'{v:{fmt}}' for v in values)} ({statistics.fmean(values):{fmt}})"


def spread(values: list[float], fmt: str) -> str:
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return f"{statistics.fmean(values):{fmt}} +- {sd:{fmt}}"


def main(root: Path, name: str, metric: str, *, subset: list[str]) -> None:
    seeds = load(root, name)
    arms = list(next(iter(seeds.values())))
    rows = list(next(iter(seeds.values()))["phase1"])
    unknown = [r for r in subset if r not in rows]
    if unknown:
        sys.exit(f"rma_seeds.py: --rows {unknown} not among the evaluated rows {rows}")
    print(f"seeds: {', '.join(seeds)}; metric {metric}; each cell: per seed (mean)\n")
    print("| physics | " + " | ".join(f"{ARMS[a]}: lin err m/s; falls %" for a in arms) + " |")
    print("|---" * (len(arms) + 1) + "|")
    for row in rows:
        cells = []
        for arm in arms:
            lin = [s[arm][row][metric] for s in seeds.values()]
            falls = [100 * s[arm][row]["fall_rate"] for s in seeds.values()]
            cells.append(f"{cell(lin, '.3f')}; {cell(falls, '.1f')}")
        print(f"| {row} | " + " | ".join(cells) + " |")
    print()
    if subset:
        rows = subset
        print(f"below, over the rows {rows} only")
    means: dict[str, list[float]] = {a: [] for a in arms}
    for seed, s in seeds.items():
        mean = {a: statistics.fmean(s[a][r][metric] for r in rows) for a in arms}
        for a in arms:
            means[a].append(mean[a])
        p1, base = s["phase1"], s["baseline"]
        gap = mean["baseline"] - mean["phase1"]
        beats = sum(p1[r][metric] < base[r][metric] for r in rows)
        line = f"{seed}: row means " + ", ".join(f"{a} {mean[a]:.3f}" for a in arms)
        line += f"; the oracle's gap to the baseline {gap:+.3f} m/s (it tracks better in {beats}/{len(rows)} rows)"
        if "phase2" in arms:
            p2 = s["phase2"]
            share = f"{(mean['baseline'] - mean['phase2']) / gap:.0%}" if gap > 0 else "undefined (gap <= 0)"
            within = sum(abs(p2[r][metric] - p1[r][metric]) <= 0.1 * p1[r][metric] for r in rows)
            tracks = sum(p2[r][metric] < base[r][metric] for r in rows)
            falls = sum(p2[r]["fall_rate"] <= base[r]["fall_rate"] for r in rows)
            fewer = sum(p2[r]["fall_rate"] < base[r]["fall_rate"] for r in rows)
            line += (
                f"; phi closes {share} of it; phi within 10 % of the true z in {within}/{len(rows)} rows, tracks"
                f" better than the baseline in {tracks}/{len(rows)}, falls no more in {falls}/{len(rows)}"
                f" (fewer in {fewer})"
            )
        print(line)
    print("\nover the seeds, the row mean (mean +- sd): " + "; ".join(f"{a} {spread(means[a], '.3f')}" for a in arms))


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("root", nargs="?", default="outputs/rma", type=Path)
    p.add_argument("name", nargs="?", default="eval_dynamics.json")
    p.add_argument("--metric", default="lin_vel_error_m_s", choices=["lin_vel_error_m_s", "lin_vel_error_all_m_s"])
    p.add_argument("--rows", nargs="+", default=[], help="the per-seed comparison over these physics rows only")
    a = p.parse_args()
    main(a.root, a.name, a.metric, subset=a.rows)
