"""RMA's table over training seeds (issue #25, docs/benchmarks.md): what benchmarks/rma_table.sh wrote per seed.

    .venv/bin/python benchmarks/rma_seeds.py outputs/rma      # reads <dir>/s<seed>/<arm>/eval_dynamics.json
    .venv/bin/python benchmarks/rma_seeds.py outputs/rma eval_far.json   # another scenario=dynamics JSON per arm

One row per physics row of scenario=dynamics; each cell is every seed's lin err (m/s) and falls (%), and their
mean. Below it, per seed, the issue's two comparisons counted over the rows: phi (phase 2) within 10 % of the
true z (phase 1) on tracking error, and phi against the no-adaptation baseline on tracking error and falls.
Not a test; results go in docs/benchmarks.md.
"""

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
    """seed dir name -> arm -> physics row -> that row's summary, for every seed with all four arms evaluated."""
    out = {}
    for d in sorted(root.glob("s*")):
        files = {a: d / a / name for a in ARMS}
        if all(f.is_file() for f in files.values()):
            out[d.name] = {a: {r["row"]: r for r in json.loads(f.read_text())["rows"]} for a, f in files.items()}
    return out


def cell(values: list[float], fmt: str) -> str:
    return f"{' / '.join(f'{v:{fmt}}' for v in values)} ({statistics.fmean(values):{fmt}})"


def main(root: Path, name: str = "eval_dynamics.json") -> None:
    seeds = load(root, name)
    if not seeds:
        sys.exit(f"rma_seeds.py: no s<seed>/<arm>/{name} with all of {list(ARMS)} under {root}")
    rows = list(next(iter(seeds.values()))["phase1"])
    print(f"seeds: {', '.join(seeds)}; each cell: per seed (mean)\n")
    print("| physics | " + " | ".join(f"{v}: lin err m/s; falls %" for v in ARMS.values()) + " |")
    print("|---" * (len(ARMS) + 1) + "|")
    for row in rows:
        cells = []
        for arm in ARMS:
            lin = [s[arm][row]["lin_vel_error_m_s"] for s in seeds.values()]
            falls = [100 * s[arm][row]["fall_rate"] for s in seeds.values()]
            cells.append(f"{cell(lin, '.3f')}; {cell(falls, '.1f')}")
        print(f"| {row} | " + " | ".join(cells) + " |")
    print()
    for seed, s in seeds.items():
        p1, p2, base = s["phase1"], s["phase2"], s["baseline"]
        within = sum(
            abs(p2[r]["lin_vel_error_m_s"] - p1[r]["lin_vel_error_m_s"]) <= 0.1 * p1[r]["lin_vel_error_m_s"]
            for r in rows
        )
        tracks = sum(p2[r]["lin_vel_error_m_s"] < base[r]["lin_vel_error_m_s"] for r in rows)
        falls = sum(p2[r]["fall_rate"] <= base[r]["fall_rate"] for r in rows)
        fewer = sum(p2[r]["fall_rate"] < base[r]["fall_rate"] for r in rows)
        print(
            f"{seed}: phi within 10 % of the true z on lin err in {within}/{len(rows)} rows; phi tracks better than"
            f" the baseline in {tracks}/{len(rows)}; falls no more in {falls}/{len(rows)} (fewer in {fewer})"
        )


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "outputs/rma"), *sys.argv[2:3])
