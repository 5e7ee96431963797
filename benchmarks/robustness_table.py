"""`evaluate scenario=robustness` JSONs of several runs as one table: each row's lin/yaw error, falls and falls
after the push, per run and as mean +- sd over the runs, with the targets of issue #62 checked.

    .venv/bin/python benchmarks/robustness_table.py s0=outputs/robust/s0/robustness_799.json s1=... s2=...

Targets (issue #62, for the default policy and pretrained/go1_flat): 1 m/s push <= 2 % falls, 1.5 m/s <= 10 %;
randomized rows lin <= 0.12 m/s and falls <= 1 %; the model variant falls <= 1 % and lin <= 0.12 m/s. Not a test.
"""

import json
import math
import statistics
import sys
from pathlib import Path


def target(row: str):
    """(max lin err, max falls) of a row, None where the issue sets none."""
    if row.startswith("push 1 m/s"):
        return None, 0.02
    if row.startswith("push 1.5 m/s"):
        return None, 0.10
    if row.startswith("randomized") or row.startswith("model variant"):
        return 0.12, 0.01
    return None, None


def meets(r: dict) -> bool | None:
    lin_max, falls_max = target(r["row"])
    if lin_max is None and falls_max is None:
        return None
    falls = r.get("push_fall_rate", r["fall_rate"])
    ok = falls_max is None or falls <= falls_max
    if lin_max is not None:
        ok = ok and math.isfinite(r["lin_vel_error_m_s"]) and r["lin_vel_error_m_s"] <= lin_max
    return ok


def mean_sd(xs: list[float]) -> str:
    xs = [x for x in xs if math.isfinite(x)]
    if not xs:
        return "nan"
    return f"{statistics.mean(xs):.3f} +- {statistics.stdev(xs):.3f}" if len(xs) > 1 else f"{xs[0]:.3f}"


def main(argv: list[str]) -> int:
    if not argv or any("=" not in a for a in argv):
        print(__doc__)
        return 2
    runs = {label: json.loads(Path(p).read_text()) for label, p in (a.split("=", 1) for a in argv)}
    names = [r["row"] for r in next(iter(runs.values()))["rows"]]
    print("| physics | run | lin err (m/s) | yaw err (rad/s) | falls | falls after the push | meets |")
    print("|---|---|---|---|---|---|---|")
    for name in names:
        rows = {label: next(r for r in res["rows"] if r["row"] == name) for label, res in runs.items()}
        for label, r in rows.items():
            push = f"{100 * r['push_fall_rate']:.1f} %" if "push_fall_rate" in r else "-"
            m = meets(r)
            print(f"| {name} | {label} | {r['lin_vel_error_m_s']:.3f} | {r['yaw_rate_error_rad_s']:.3f} | "
                  f"{100 * r['fall_rate']:.1f} % | {push} | {'-' if m is None else ('yes' if m else 'no')} |")
        if len(rows) > 1:
            pf = [r.get("push_fall_rate", math.nan) for r in rows.values()]
            push = mean_sd([100 * x for x in pf]) + " %" if any(math.isfinite(x) for x in pf) else "-"
            ok = [meets(r) for r in rows.values()]
            print(f"| {name} | mean +- sd | {mean_sd([r['lin_vel_error_m_s'] for r in rows.values()])} | "
                  f"{mean_sd([r['yaw_rate_error_rad_s'] for r in rows.values()])} | "
                  f"{mean_sd([100 * r['fall_rate'] for r in rows.values()])} % | {push} | "
                  f"{'-' if ok[0] is None else f'{sum(bool(x) for x in ok)} of {len(ok)}'} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
