#!/usr/bin/env bash
# The robust default recipe over three training seeds (issue #62/#69; docs/benchmarks.md, "The default,
# randomized and budgeted by iterations"): train ITERS iterations (800 unless given) with checkpoints every 100,
# evaluate every checkpoint from 200 and the last on the velocity grid (nominal physics, 32 robots per command),
# then the robustness table of the last one. Further arguments are train overrides (a lever on the recipe).
# One job at a time (2 cores).
#   bash benchmarks/robust_default.sh outputs/robust        # trains s0 s1 s2 if missing, then evaluates
#   bash benchmarks/robust_default.sh outputs/robust_push15 400 randomization.push_velocity_m_s=1.5
set -euo pipefail
out=${1:-outputs/robust}; iters=${2:-800}; shift $(( $# < 2 ? $# : 2 ))
last=$((iters - 1))   # model_<i>.pt: saved after iteration i + 1
mkdir -p "$out"
for s in 0 1 2; do
  [ -f "$out/s$s/model_$last.pt" ] || .venv/bin/train randomization=robust seed=$s max_iterations="$iters" \
      max_time_min=null save_interval=100 hydra.run.dir="$out/s$s" "$@" > "$out/s$s.log" 2>&1
done
for s in 0 1 2; do
  for it in $(seq 200 100 $((last - 1))) "$last"; do
    [ -f "$out/s$s/grid_$it.json" ] || .venv/bin/evaluate checkpoint="$out/s$s/model_$it.pt" \
        output_json="$out/s$s/grid_$it.json" verbose=0
  done
done
for s in 0 1 2; do
  [ -f "$out/s$s/robustness_$last.json" ] || .venv/bin/evaluate checkpoint="$out/s$s/model_$last.pt" \
      scenario=robustness output_json="$out/s$s/robustness_$last.json" verbose=0
done
