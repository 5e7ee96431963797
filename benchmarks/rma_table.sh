#!/usr/bin/env bash
# RMA (issue #25) on flat Go1, one seed: phase 1 (z = e(mu)), phase 2 (phi), a blind DAgger student of phase 1
# (conf/student_obs/proprio.yaml, 15 min) and the baseline trained with the same randomization and no adaptation;
# each evaluated on scenario=dynamics (conf defaults: rma.yaml's range ends and
# one value beyond each). One run at a time; finished steps are skipped when rerun.
#   bash benchmarks/rma_table.sh outputs/rma 0      # ~65 min on 2 cores; then read <out>/s<seed>/summary.md
set -euo pipefail
out=${1:-outputs/rma}; seed=${2:-0}
d="$out/s$seed"; mkdir -p "$d"
export PATH="$PWD/.venv/bin:$PATH" MUJOCO_GL=egl
E="scenario=dynamics envs_per_command=8"
if [ ! -f "$d/phase1/timing.txt" ]; then
  train +experiment=rma_flat seed=$seed hydra.run.dir="$d/phase1" > "$d/phase1.log" 2>&1
fi
P1=$(ls "$d"/phase1/model_*.pt | sort -V | tail -1)
if [ ! -f "$d/phase2/timing.txt" ]; then
  adapt teacher="$P1" seed=$seed hydra.run.dir="$d/phase2" > "$d/phase2.log" 2>&1
fi
if [ ! -f "$d/student/timing.txt" ]; then
  distill teacher="$P1" student_obs=proprio max_time_min=15 seed=$seed hydra.run.dir="$d/student" > "$d/student.log" 2>&1
fi
if [ ! -f "$d/baseline/timing.txt" ]; then
  train algo=ppo sim=200hz task.commands.sidestep_fraction=0 randomization=rma max_time_min=15 max_iterations=100000 seed=$seed hydra.run.dir="$d/baseline" > "$d/baseline.log" 2>&1
fi
for arm in phase1 phase2 student baseline; do
  [ -f "$d/$arm/eval_dynamics.json" ] || evaluate checkpoint="$d/$arm" $E > "$d/eval_$arm.log" 2>&1
done
python3 - "$d" <<'PY'
import json, sys
from pathlib import Path
d = Path(sys.argv[1])
arms = {"phase1": "true z = e(mu)", "phase2": "RMA: z_hat = phi(history)", "student": "DAgger student",
        "baseline": "no adaptation"}
res = {a: json.loads((d / a / "eval_dynamics.json").read_text()) for a in arms}
names = [r["row"] for r in res["phase1"]["rows"]]
lines = ["| physics | " + " | ".join(f"{v} lin err / falls" for v in arms.values()) + " |", "|---" * (len(arms) + 1) + "|"]
for i, n in enumerate(names):
    cells = [f"{res[a]['rows'][i]['lin_vel_error_m_s']:.3f} / {100 * res[a]['rows'][i]['fall_rate']:.1f} %" for a in arms]
    lines.append(f"| {n} | " + " | ".join(cells) + " |")
(d / "summary.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
PY
