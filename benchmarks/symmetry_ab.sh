#!/usr/bin/env bash
# The default 5-minute training with and without algo.symmetry (rsl-rl's mirror data augmentation), seeds 0-2,
# one run at a time, interleaved (off, on) per seed so that machine drift hits both; each run evaluated as
# docs/benchmarks.md section 1 does (evaluate's defaults: 32 envs per command, 20 s episodes, noise off).
#   bash benchmarks/symmetry_ab.sh outputs/symmetry      # ~40 min on 2 cores; then:
#   .venv/bin/python benchmarks/compare_runs.py ...      # or read <out>/summary.md
set -euo pipefail
out=${1:-outputs/symmetry}
mkdir -p "$out"
export PATH="$PWD/.venv/bin:$PATH" MUJOCO_GL=egl
for s in 0 1 2; do
  for arm in off on; do
    d="$out/${arm}_s$s"
    [ -f "$d/eval_velocity_grid.json" ] && continue
    extra=$([ "$arm" = on ] && echo "algo.symmetry.enabled=true" || true)
    train algo=ppo sim=200hz task.commands.sidestep_fraction=0 seed=$s $extra hydra.run.dir="$d" > "$out/train_${arm}_s$s.log" 2>&1   # section 15 ran on ppo.yaml at 200 Hz
    evaluate checkpoint="$d" > "$out/eval_${arm}_s$s.log" 2>&1
  done
done
python3 - "$out" <<'PY'
import json, statistics, sys
from pathlib import Path
out = Path(sys.argv[1])
lines = ["| arm | seed | iterations | lin err (m/s) | yaw err (rad/s) | falls |", "|---|---|---|---|---|---|"]
per = {"off": [], "on": []}
for arm in ("off", "on"):
    for s in (0, 1, 2):
        d = out / f"{arm}_s{s}"
        r = json.loads((d / "eval_velocity_grid.json").read_text())["summary"]
        its = max(int(p.stem.split("_")[1]) for p in d.glob("model_*.pt")) + 1
        per[arm].append(r)
        lines.append(f"| {arm} | {s} | {its} | {r['lin_vel_error_m_s']:.3f} | {r['yaw_rate_error_rad_s']:.3f} | "
                     f"{100 * r['fall_rate']:.1f} % |")
for arm, rs in per.items():
    med = lambda k: statistics.median(r[k] for r in rs)
    lines.append(f"| {arm} | median | | {med('lin_vel_error_m_s'):.3f} | {med('yaw_rate_error_rad_s'):.3f} | "
                 f"{100 * med('fall_rate'):.1f} % |")
(out / "summary.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
PY
