#!/usr/bin/env bash
# Seed 000 as written (+experiment=seed000: task=velocity_seed000 under randomization=seed000, docs/seeds.md
# "Seed 000") over three training seeds, as section 42 ran the default: 400 iterations with checkpoints every 100,
# the velocity grid of each (nominal physics, 32 robots per command), the robustness table of the last.
# One job at a time (2 cores); about 8 minutes per run and 3 per grid on the AMD EPYC (an estimate: not yet run).
#   bash benchmarks/seed000_runs.sh outputs/s000
#   .venv/bin/python benchmarks/flat_target_table.py s0=outputs/s000/s0/grid_399.json s1=... s2=...
#   .venv/bin/python benchmarks/robustness_table.py s0=outputs/s000/s0/robustness_399.json s1=... s2=...
set -euo pipefail
out=${1:-outputs/s000}
py=.venv/bin/python
mkdir -p "$out"
for s in 0 1 2; do
  [ -f "$out/s$s/model_399.pt" ] || $py -m locomotion.apps.train +experiment=seed000 seed=$s max_iterations=400 \
      max_time_min=null save_interval=100 hydra.run.dir="$out/s$s" > "$out/s$s.log" 2>&1
done
for s in 0 1 2; do
  for it in 100 200 300 399; do   # model_<i>.pt: saved after iteration i + 1
    [ -f "$out/s$s/grid_$it.json" ] || $py -m locomotion.apps.evaluate checkpoint="$out/s$s/model_$it.pt" \
        output_json="$out/s$s/grid_$it.json" verbose=0
  done
  [ -f "$out/s$s/robustness_399.json" ] || $py -m locomotion.apps.evaluate checkpoint="$out/s$s/model_399.pt" \
      scenario=robustness output_json="$out/s$s/robustness_399.json" verbose=0
done
