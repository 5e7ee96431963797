"""Students (and their teacher) side by side from eval_scenarios.py JSONs, as one markdown table.

    .venv/bin/python benchmarks/student_table.py teacher=outputs/student/teacher \\
        student=outputs/student/main_s4 "no reconstruction=outputs/student/no_recon" ...

Each LABEL=PREFIX names PREFIX_eval.json (stairs_up and stairs_down within 10 s, fractal) and, if present,
PREFIX_down20.json (stairs_down within 20 s), written by the commands in docs/benchmarks.md section 13. The first
label is the reference: every other column shows success (success / reference).
"""
import json
import sys
from pathlib import Path


def rows_of(prefix: str) -> dict:
    out = {}
    for suffix, limit_s in (("_eval.json", 10), ("_down20.json", 20)):  # the limits those commands set
        f = Path(prefix + suffix)
        if not f.exists():
            continue
        for scen, res in json.loads(f.read_text())["results"].items():
            tag = f" ({res.get('time_limit_s', limit_s):g} s)" if scen.startswith("stairs") else ""
            for r in res["rows"]:
                physics = f" [{r['randomization']}]" if "randomization" in r else ""
                out[(scen + tag, r["row"] + physics)] = (r["success_rate"], r["fall_rate"])
    return out


def main(args):
    pairs = [a.split("=", 1) for a in args]
    if not pairs or any(len(p) != 2 for p in pairs):
        sys.exit("usage: student_table.py LABEL=PREFIX [LABEL=PREFIX ...]")
    data = {label: rows_of(prefix) for label, prefix in pairs}
    ref_label = pairs[0][0]
    keys = [k for k in data[ref_label]]
    print("| scenario | row | " + " | ".join(label for label, _ in pairs) + " |")
    print("|---|---|" + "---|" * len(pairs))
    for k in keys:
        ref = data[ref_label][k][0]
        cells = []
        for label, _ in pairs:
            if k not in data[label]:
                cells.append("-")
                continue
            s, f = data[label][k]
            ratio = f" ({s / ref:.2f})" if label != ref_label and ref > 0 else ""
            cells.append(f"{100 * s:.1f} %{ratio}" + (f", {100 * f:.1f} % falls" if f > 0 else ""))
        print(f"| {k[0]} | {k[1]} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
