#!/usr/bin/env bash
# The robust default recipe over three training seeds (issue #62/#69; docs/benchmarks.md, "The default,
# randomized and budgeted by iterations"): train 800 iterations with checkpoints every 100, evaluate every
# checkpoint on the velocity grid (nominal physics, 32 robots per command), then the robustness table of the
# last one. One job at a time (2 cores).
#   bash benchmarks/robust_default.sh outputs/robust        # trains s0 s1 s2 if missing, then evaluates
set -euo pipefail
out=${1:-outputs/robust}
mkdir -p "$out"
for s in 0 1 2; do
  [ -f "$out/s$s/model_799.pt" ] || .venv/bin/train randomization=robust seed=$s max_iterations=800 \
      max_time_min=null save_interval=100 hydra.run.dir="$out/s$s" > "$out/s$s.log" 2>&1
done
for s in 0 1 2; do
  for it in 200 300 400 500 600 700 799; do   # model_<i>.pt: saved after iteration i + 1
    [ -f "$out/s$s/grid_$it.json" ] || .venv/bin/evaluate checkpoint="$out/s$s/model_$it.pt" \
        output_json="$out/s$s/grid_$it.json" verbose=0
  done
done
for s in 0 1 2; do
  [ -f "$out/s$s/robustness_799.json" ] || .venv/bin/evaluate checkpoint="$out/s$s/model_799.pt" scenario=robustness \
      output_json="$out/s$s/robustness_799.json" verbose=0
done
