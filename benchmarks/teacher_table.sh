#!/usr/bin/env bash
# The rough teacher's table (issue #33, docs/benchmarks.md section 29) for one training run: its last checkpoint on
# 12 cm stairs up and down (256 robots), blocks 5-20 cm (128 x 5 layouts), fractal and pushes (64 x 5); blocks also
# on earlier checkpoints (falls move between checkpoints, section 25): the iterations given, else the two saved
# before the last. Nominal physics. One evaluation at a time; JSONs already written are skipped when rerun.
#   bash benchmarks/teacher_table.sh outputs/t33/t2250_s0 outputs/t33/table_s0 2000 2100   # ~7 min on 2 cores
#   .venv/bin/python benchmarks/runs_table.py s0=outputs/t33/table_s0/last s1=... s2=...   # across runs
set -euo pipefail
usage="usage: teacher_table.sh RUN_DIR OUT_DIR [ITERATION ...]"
run=${1:?$usage}; out=${2:?$usage}; shift 2
export PATH="$PWD/.venv/bin:$PATH" MUJOCO_GL=egl
mapfile -t saved < <(ls "$run"/model_*.pt 2>/dev/null | sort -V)
[ ${#saved[@]} -gt 0 ] || { echo "teacher_table.sh: no model_*.pt in $run" >&2; exit 1; }
last=${saved[-1]}
if [ $# -gt 0 ]; then
  ckpts=()
  for it in "$@"; do
    [ -f "$run/model_$it.pt" ] || { echo "teacher_table.sh: no $run/model_$it.pt (iteration $it)" >&2; exit 1; }
    ckpts+=("$run/model_$it.pt")
  done
  ckpts+=("$last")
else
  ckpts=("${saved[@]: -3}")
fi
mkdir -p "$out/last"
ev() {  # JSON, then eval_scenarios.py's arguments
  local json=$1; shift
  [ -f "$json" ] || python benchmarks/eval_scenarios.py "$@" --physics nominal --out "$json" > "${json%.json}.log" 2>&1
}
ev "$out/last/stairs.json" "$last" --envs 256 --scenarios stairs_up stairs_down --step-heights 0.12
ev "$out/last/blocks.json" "$last" --envs 128 --scenarios blocks --difficulties 0.75
ev "$out/last/fractal_push.json" "$last" --envs 64 --scenarios fractal push --difficulties 1.0
labels=()
for ck in "${ckpts[@]}"; do
  it=$(basename "$ck" .pt); it=${it#model_}
  if [ "$ck" = "$last" ]; then labels+=("it$it=$out/last/blocks.json"); continue; fi
  ev "$out/blocks_$it.json" "$ck" --envs 128 --scenarios blocks --difficulties 0.75
  labels+=("it$it=$out/blocks_$it.json")
done
{
  echo "$last"
  python benchmarks/runs_table.py "last=$out/last"
  echo
  python benchmarks/runs_table.py "${labels[@]}"
} | tee "$out/summary.md"
