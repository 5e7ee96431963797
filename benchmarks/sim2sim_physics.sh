#!/bin/bash
# sim2sim of one exported policy under the training physics and three others (docs/benchmarks.md section 17),
# with evaluate's velocity grid beside it for the same commands.
#   bash benchmarks/sim2sim_physics.sh pretrained/go1_flat [robots per command, default 32]
set -euo pipefail
DIR=${1:?a pretrained or run dir holding exported/*.onnx and model_<it>.pt}
M=${2:-32}
OUT=${OUT:-outputs/sim2sim/$(basename "$DIR")}
mkdir -p "$OUT"
ONNX=$(ls "$DIR"/exported/*.onnx | head -1)
CKPT=$(ls -v "$DIR"/model_*.pt | tail -1)
BIN=${BIN:-.venv/bin}
$BIN/evaluate checkpoint="$CKPT" envs_per_command=$M output_json="$OUT/evaluate.json" > "$OUT/evaluate.out" 2>&1
for case in "dt5 timestep_s=0.005" "dt2 timestep_s=0.002" "dt1 timestep_s=0.001" "dt5_elliptic timestep_s=0.005 cone=elliptic"; do
  set -- $case
  name=$1; shift
  /usr/bin/time -f "%e s" -o "$OUT/$name.time" $BIN/sim2sim policy="$ONNX" envs_per_command=$M "$@" \
      output_json="$OUT/$name.json" > "$OUT/$name.log" 2>&1
done
$BIN/python - "$OUT" <<'PY'
import json, sys
from pathlib import Path
out = Path(sys.argv[1])
rows = [("evaluate (training env)", json.loads((out / "evaluate.json").read_text())["summary"], "")]
for name in ("dt5", "dt2", "dt1", "dt5_elliptic"):
    r = json.loads((out / f"{name}.json").read_text())
    rows.append((f"sim2sim {name}", r["summary"], (out / f"{name}.time").read_text().strip()))
print("| run | lin err (m/s) | yaw err (rad/s) | falls | wall |")
print("|---|---|---|---|---|")
for name, s, wall in rows:
    print(f"| {name} | {s['lin_vel_error_m_s']:.3f} | {s['yaw_rate_error_rad_s']:.3f} | {100 * s['fall_rate']:.1f} % | {wall} |")
PY
