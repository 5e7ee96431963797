#!/usr/bin/env bash
# Issue #30's harder-ground table for one checkpoint, about 256 robots per row, nominal physics: stairs up at 16 and
# 20 cm risers (within 10 s), down at 16 cm (within 20 s), blocks at difficulty 1 (5-25 cm with the teacher's
# terrain), gaps at difficulty 0.5556 (30 cm with the gaps defaults) and stepping stones at difficulty 0.5, each on
# 52 robots x 5 layouts. The row names say the terrain measured (e.g. "gaps 30 cm"). One evaluation at a time; JSONs
# already written are skipped when rerun. The 12 cm rows are teacher_table.sh's.
#   bash benchmarks/hard_table.sh outputs/t34/sym_s0/model_2028.pt outputs/t34/hard_sym_s0   # ~4 min on 2 cores
#   .venv/bin/python benchmarks/runs_table.py s0=outputs/t34/hard_sym_s0 s1=...                # across runs
set -euo pipefail
usage="usage: hard_table.sh CHECKPOINT OUT_DIR [--height-noise-scale S]"
ckpt=${1:?$usage}; out=${2:?$usage}; shift 2
[ -f "$ckpt" ] || { echo "hard_table.sh: no checkpoint $ckpt" >&2; exit 1; }
export PATH="$PWD/.venv/bin:$PATH" MUJOCO_GL=egl
mkdir -p "$out"
ev() {  # JSON, then eval_scenarios.py's arguments
  local json=$1; shift
  [ -f "$json" ] || python benchmarks/eval_scenarios.py "$ckpt" "$@" --physics nominal --out "$json" > "${json%.json}.log" 2>&1
}
ev "$out/stairs_up.json" --envs 256 --scenarios stairs_up --step-heights 0.16 0.2 --stairs-time-limit 10 "$@"
ev "$out/stairs_down.json" --envs 256 --scenarios stairs_down --step-heights 0.16 --stairs-time-limit 20 "$@"
ev "$out/blocks.json" --envs 52 --scenarios blocks --difficulties 1.0 "$@"
ev "$out/gaps.json" --envs 52 --scenarios gaps --difficulties 0.5556 "$@"
ev "$out/stepping_stones.json" --envs 52 --scenarios stepping_stones --difficulties 0.5 "$@"
{
  echo "$ckpt"
  python benchmarks/runs_table.py "run=$out"
} | tee "$out/summary.md"
