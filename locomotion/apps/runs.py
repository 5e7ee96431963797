"""`runs [ROOT ...]`: every run under outputs/ and multirun/ (or the given roots), oldest first, with its
task, robot, iterations, best training tracking error and latest checkpoint: the names that
`checkpoint=`, `resume=`, `init_from=` and `teacher=` accept besides a path and `latest`."""

from __future__ import annotations

import math
import sys

from locomotion.learn.io.runs import RUN_ROOTS, find_runs, summary


def main(argv=None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if any(a in ("-h", "--help") for a in args):  # not a root named --help
        from locomotion.apps.help import app_help

        print(app_help("runs"))
        return 0
    roots = args or list(RUN_ROOTS)
    runs = [summary(r) for r in find_runs(roots)]
    if not runs:
        print(f"no runs under {', '.join(roots)}", file=sys.stderr)
        return 1
    print("| run | kind | task | robot | iterations | best lin err (m/s) | latest |")
    print("|---|---|---|---|---|---|---|")
    for r in runs:
        err = "-" if math.isnan(r["best_lin_err_m_s"]) else f"{r['best_lin_err_m_s']:.3f}"
        print(f"| {r['run']} | {r['kind']} | {r['task']} | {r['robot']} | {r['iterations']} | {err} | {r['latest']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
