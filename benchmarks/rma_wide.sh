#!/usr/bin/env bash
# RMA under widened dynamics (issue #62 item 5), one training seed: phase 1 (`+experiment=rma_wide`, z = e(mu)),
# the baseline (`+experiment=rma_wide_baseline`: the same randomization, critic and 300 iterations, no z) and
# phase 2 (`adapt`, phi, 300 iterations), each on scenario=dynamics: rows inside conf/randomization/rma_wide.yaml's
# ranges, at their ends and beyond. Prints the three arms side by side and, over the rows, the oracle's gap to the
# baseline and the share of it phi closes. One run at a time; finished steps are skipped when rerun.
#   bash benchmarks/rma_wide.sh outputs/rma_wide 0       # then <out>/s<seed>/summary.md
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
python3 - "$d" $arms <<'PY'
import json, sys
from pathlib import Path
d, arms = Path(sys.argv[1]), sys.argv[2:]
label = {"phase1": "true z = e(mu)", "phase2": "RMA: phi(history)", "baseline": "no adaptation"}
res = {a: {r["row"]: r for r in json.loads((d / a / "eval_dynamics.json").read_text())["rows"]} for a in arms}
rows = list(res["phase1"])
out = ["| physics | " + " | ".join(f"{label[a]}: lin err m/s, falls %" for a in arms) + " |", "|---" * (len(arms) + 1) + "|"]
for r in rows:
    out.append(f"| {r} | " + " | ".join(f"{res[a][r]['lin_vel_error_all_m_s']:.3f}, {100 * res[a][r]['fall_rate']:.1f}" for a in arms) + " |")
mean = {a: sum(res[a][r]["lin_vel_error_all_m_s"] for r in rows) / len(rows) for a in arms}
falls = {a: 100 * sum(res[a][r]["fall_rate"] for r in rows) / len(rows) for a in arms}
out.append("")
out.append("mean over the rows (lin err over every robot, m/s; falls %): " + "; ".join(f"{a} {mean[a]:.3f}, {falls[a]:.1f}" for a in arms))
gap = mean["baseline"] - mean["phase1"]
beats = sum(res["phase1"][r]["lin_vel_error_all_m_s"] < res["baseline"][r]["lin_vel_error_all_m_s"] for r in rows)
out.append(f"oracle's gap to the baseline: {gap:+.3f} m/s (phase 1 tracks better in {beats} of {len(rows)} rows)")
if "phase2" in arms and gap > 0:
    out.append(f"phi closes {(mean['baseline'] - mean['phase2']) / gap:.0%} of that gap")
(d / "summary.md").write_text("\n".join(out) + "\n")
print("\n".join(out))
PY
