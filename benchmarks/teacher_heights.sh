#!/usr/bin/env bash
# Every shipped teacher on stairs of each height the docs discuss (8, 12, 16, 20 cm), up (10 s to climb) and down
# (20 s), 64 robots per row, under nominal physics and under the policy's training randomization (issue #69:
# "state each shipped teacher's rows for every height the docs discuss"). One evaluation at a time; JSONs already
# written are skipped when rerun; a markdown table is printed at the end.
#   bash benchmarks/teacher_heights.sh outputs/heights        # 8 evaluations, about 2 min each on 2 cores
set -euo pipefail
out=${1:-outputs/heights}; shift || true
teachers=("${@:-teacher_rough teacher_rough_2250 teacher_rough_mirror teacher_rough_anymal_c}")
export PATH="$PWD/.venv/bin:$PATH" MUJOCO_GL=egl
mkdir -p "$out"
for t in ${teachers[@]}; do
  for s in stairs_up stairs_down; do
    j="$out/${t}_$s.json"
    [ -f "$j" ] || evaluate pretrained="$t" scenario=$s "step_heights_m=[0.08,0.12,0.16,0.2]" envs_per_command=64 \
      physics=both output_json="$j" > "${j%.json}.log" 2>&1
  done
done
python3 - "$out" ${teachers[@]} <<'PY'
import json, sys
from pathlib import Path
out, names = Path(sys.argv[1]), sys.argv[2:]
print("| teacher | scenario | " + " | ".join(f"{h} cm nominal / randomized" for h in (8, 12, 16, 20)) + " |")
print("|---" * 6 + "|")
for n in names:
    for s in ("stairs_up", "stairs_down"):
        rows = json.loads((out / f"{n}_{s}.json").read_text())["rows"]
        cells = []
        for h in ("8", "12", "16", "20"):
            got = {r["randomization"]: r for r in rows if r["row"].startswith(f"step_{h}cm")}
            cells.append(" / ".join(f"{100 * got[p]['success_rate']:.1f} % ({100 * got[p]['fall_rate']:.1f})"
                                    for p in ("nominal", "training") if p in got))
        print(f"| {n} | {s} | " + " | ".join(cells) + " |")
PY
