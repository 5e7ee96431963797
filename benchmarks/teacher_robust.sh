#!/usr/bin/env bash
# The teacher preset with the default recipe's model terms (issue #62 item 2, `+experiment=teacher_rough_robust`),
# one training seed: 2,029 iterations, then benchmarks/teacher_table.sh's nominal table on the last checkpoint and
# the same rows under the training randomization (teacher_robust's ranges, its 1 m/s pushes every 15 s included:
# section 43's protocol). One job at a time; finished steps are skipped when rerun.
#   bash benchmarks/teacher_robust.sh outputs/teacher_robust 0    # ~2 h on the 2-core AMD EPYC (docs/benchmarks.md 52)
#   .venv/bin/python benchmarks/runs_table.py s0=outputs/teacher_robust/s0/table/last s1=... s2=...
set -euo pipefail
out=${1:-outputs/teacher_robust}; seed=${2:-0}
d="$out/s$seed"; mkdir -p "$d"
export PATH="$PWD/.venv/bin:$PATH" MUJOCO_GL=egl
[ -f "$d/run/timing.txt" ] || train +experiment=teacher_rough_robust seed="$seed" hydra.run.dir="$d/run" > "$d/train.log" 2>&1
bash benchmarks/teacher_table.sh "$d/run" "$d/table"
last=$(ls "$d"/run/model_*.pt | sort -V | tail -1)
ev() {  # JSON, then eval_scenarios.py's arguments
  local json=$1; shift
  [ -f "$json" ] || python benchmarks/eval_scenarios.py "$@" --physics training --out "$json" > "${json%.json}.log" 2>&1
}
mkdir -p "$d/training"
ev "$d/training/stairs.json" "$last" --envs 256 --scenarios stairs_up stairs_down --step-heights 0.12
ev "$d/training/blocks.json" "$last" --envs 128 --scenarios blocks --difficulties 0.75
ev "$d/training/fractal_push.json" "$last" --envs 64 --scenarios fractal push --difficulties 1.0
{ echo "$last"; python benchmarks/runs_table.py "nominal=$d/table/last"; echo
  python benchmarks/runs_table.py "training=$d/training"; } | tee "$d/summary.md"
