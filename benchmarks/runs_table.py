"""One scenario table over training runs (or checkpoints): each one's success and falls, their mean and spread.

    .venv/bin/python benchmarks/runs_table.py s0=outputs/blocks33/eval_s0 s1=outputs/speed/teacher60_eval ...

Each LABEL=PATH is a JSON that eval_scenarios.py wrote (--out), or a folder of them; every row found in the
first PATH is a table row. The spread is the sample standard deviation across runs (n - 1), with min-max beside
it. Not a test; results go in docs/benchmarks.md.
"""

import json
import statistics
import sys
from pathlib import Path


def rows_of(path: Path) -> dict:
    """(scenario, row, physics) -> (success, falls) for every row of the JSON at path, or of every JSON in it."""
    out = {}
    for f in [path] if path.is_file() else sorted(path.glob("*.json")):
        for scen, res in json.loads(f.read_text())["results"].items():
            for r in res["rows"]:
                out[(scen, r.get("terrain", r["row"]), r.get("randomization", ""))] = (
                    r["success_rate"],
                    r["fall_rate"],
                )
    return out


def spread(values: list[float]) -> str:
    pct = [100 * v for v in values]
    mean = statistics.fmean(pct)
    sd = statistics.stdev(pct) if len(pct) > 1 else 0.0
    return f"{mean:.1f} +- {sd:.1f} ({min(pct):.1f}-{max(pct):.1f})"


def main(args: list[str]) -> None:
    pairs = [a.split("=", 1) for a in args]
    if not pairs or any(len(p) != 2 for p in pairs):
        sys.exit("usage: runs_table.py LABEL=PATH [LABEL=PATH ...]")
    data = {label: rows_of(Path(d)) for label, d in pairs}
    for label, d in pairs:
        if not data[label]:
            sys.exit(f"runs_table.py: no eval_scenarios.py JSON in {d} ({label})")
    labels = [label for label, _ in pairs]
    print(
        "| scenario | row | physics | "
        + " | ".join(f"{x}: success / falls" for x in labels)
        + " | success, mean +- sd (min-max) | falls, mean +- sd (min-max) |"
    )
    print("|---|---|---|" + "---|" * (len(labels) + 2))
    for key in data[labels[0]]:
        runs = [data[x][key] for x in labels if key in data[x]]
        cells = [
            f"{100 * data[x][key][0]:.1f} / {100 * data[x][key][1]:.1f} %" if key in data[x] else "-" for x in labels
        ]
        print(
            f"| {key[0]} | {key[1]} | {key[2]} | "
            + " | ".join(cells)
            + f" | {spread([s for s, _ in runs])} | {spread([f for _, f in runs])} |"
        )


if __name__ == "__main__":
    main(sys.argv[1:])
