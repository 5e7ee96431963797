#!/usr/bin/env bash
# RMA under widened dynamics (issue #62 item 5), one training seed: phase 1 (`+experiment=rma_wide`, z = e(mu)),
# the baseline (`+experiment=rma_wide_baseline`: the same randomization, critic and 300 iterations, no z) and
# phase 2 (`adapt`, phi, 300 iterations), each on scenario=dynamics: rows inside conf/randomization/rma_wide.yaml's
# ranges, at their ends and beyond. Then benchmarks/rma_seeds.py over every seed evaluated so far: the arms side by
# side and, per seed, the oracle's gap to the baseline and the share of it phi closes. One run at a time; finished
# steps are skipped when rerun.
#   bash benchmarks/rma_wide.sh outputs/rma_wide 0       # then <out>/summary.md (benchmarks/rma_seeds.py)
#   RMA_WIDE_PHASE2=0 bash benchmarks/rma_wide.sh ...     # phase 1 and the baseline only
set -euo pipefail
out=${1:-outputs/rma_wide}; seed=${2:-0}
d="$out/s$seed"; mkdir -p "$d"
export PATH="$PWD/.venv/bin:$PATH" MUJOCO_GL=egl
ROWS="dynamics=[nominal,'friction=0.2','friction=1.5','motor_strength=0.6','motor_strength=1.2','payload_mass_kg=4','payload_mass_kg=8','action_latency_steps=4','joint_friction_loss_Nm=0.5','friction=0.1','motor_strength=0.5','payload_mass_kg=10']"
E="scenario=dynamics envs_per_command=8"
[ -f "$d/phase1/timing.txt" ] || train +experiment=rma_wide seed=$seed hydra.run.dir="$d/phase1" > "$d/phase1.log" 2>&1
[ -f "$d/baseline/timing.txt" ] || train +experiment=rma_wide_baseline seed=$seed hydra.run.dir="$d/baseline" > "$d/baseline.log" 2>&1
arms="phase1 baseline"
if [ "${RMA_WIDE_PHASE2:-1}" = 1 ]; then
  P1=$(ls "$d"/phase1/model_*.pt | sort -V | tail -1)
  [ -f "$d/phase2/timing.txt" ] || adapt teacher="$P1" seed=$seed max_iterations=300 max_time_min=null \
    hydra.run.dir="$d/phase2" > "$d/phase2.log" 2>&1
  arms="phase1 phase2 baseline"
fi
for arm in $arms; do
  [ -f "$d/$arm/eval_dynamics.json" ] || evaluate checkpoint="$d/$arm" $E "$ROWS" > "$d/eval_$arm.log" 2>&1
done
python benchmarks/rma_seeds.py "$out" --metric lin_vel_error_all_m_s | tee "$out/summary.md"   # every seed evaluated so far
