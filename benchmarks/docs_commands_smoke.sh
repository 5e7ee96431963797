#!/usr/bin/env bash
# Every README/docs command line, shortened (few envs, 1-2 iterations); prints OK/FAIL per line and a
# closing count. About 5 minutes on 2 cores: bash benchmarks/docs_commands_smoke.sh (logs in outputs/smoke/).
# The checkout this script is in, and its .venv (when there is one; else the console scripts on PATH).
# Every README command with a tiny budget, in one process: tests/test_docs_commands.py (`pytest -m docs`);
# this script adds the docs/ pages' commands and the multi-process ones (torchrun, joblib sweeps).
cd "$(dirname "$0")/.."
[ -d .venv/bin ] && export PATH=$PWD/.venv/bin:$PATH
export MUJOCO_GL=${MUJOCO_GL:-egl}
mkdir -p outputs/smoke; S=outputs/smoke; Q="num_envs=32 max_iterations=2 max_time_min=null sim.num_threads=1 save_interval=1"
n=0; bad=0
run() { n=$((n+1)); if timeout 600 bash -c "$1" > $S/log_$n.txt 2>&1; then echo "OK   $1"; else bad=$((bad+1)); echo "FAIL $1 (see $S/log_$n.txt)"; tail -3 $S/log_$n.txt; fi; }
run "train $Q hydra.run.dir=$S/base"
CK=$S/base/model_1.pt
run "train robot=go1 task=velocity_seed000 $Q hydra.run.dir=$S/r1"
run "train $Q algo.ppo.learning_rate=3e-4 seed=1 hydra.run.dir=$S/r2"
run "train task.rewards.feet_air_time.weight=0.5 $Q hydra.run.dir=$S/r3"
run "train +task.rewards.stand_still.weight=-0.5 $Q hydra.run.dir=$S/r4"
run "train resume=$CK $Q max_iterations=3 hydra.run.dir=$S/base"
run "evaluate checkpoint=$CK envs_per_command=2 episode_length_s=2 num_threads=1"
run "replay checkpoint=$CK video=true duration_s=1 num_threads=1"
run "replay checkpoint=$CK terrain=stairs duration_s=1 num_threads=1"
run "plot-run $S/base"
run "terrain terrain=stairs terrain.num_rows=2 terrain.num_cols=2 out_dir=$S/stairs"
run "train terrain=rough terrain.num_rows=2 terrain.num_cols=4 init_from=$CK $Q hydra.run.dir=$S/r5"
run "train -m seed=0,1 hydra/launcher=joblib hydra.launcher.n_jobs=2 $Q hydra.sweep.dir=$S/sweep && sweep-summary $S/sweep"
run "torchrun --nproc_per_node=2 --master_port=29517 -m locomotion.apps.train num_envs=32 max_iterations=2 max_time_min=null sim.num_threads=1 torch_threads=1 hydra.run.dir=$S/tr"
run "train robot=anymal_c $Q hydra.run.dir=$S/r6"
run "train +experiment=hexapod $Q hydra.run.dir=$S/r7"
run "train robot=a1 task.actions.kind=task_space $Q hydra.run.dir=$S/r8"
run "train +experiment=hexapod_seed003 $Q hydra.run.dir=$S/seed003"
run "train +experiment=hexapod_seed003_ppo $Q hydra.run.dir=$S/seed003_ppo"
run "train +experiment=hexapod_seed003_forward $Q hydra.run.dir=$S/seed003_fw && python benchmarks/hexapod_forward.py $S/seed003_fw/model_1.pt --envs 2 --seconds 2 --steer -0.3 0 0.3"
run "train +experiment=seed002_ppo $Q algo.num_steps_per_env=24 algo.ppo.num_mini_batches=4 hydra.run.dir=$S/seed002_ppo"
run "train +experiment=seed002_sac $Q hydra.run.dir=$S/seed002_sac"
run "train +experiment=hexapod_directions $Q hydra.run.dir=$S/hexdir && evaluate checkpoint=$S/hexdir/model_1.pt scenario=directions envs_per_command=2 episode_length_s=2 num_threads=1"
run "train task=goal robot=aliengo $Q hydra.run.dir=$S/goal && evaluate checkpoint=$S/goal/model_1.pt scenario=goal envs_per_command=8 goal_time_limit_s=1 num_threads=1"
run "train +experiment=rma_flat $Q hydra.run.dir=$S/rma && adapt teacher=$S/rma/model_1.pt num_envs=16 max_iterations=2 max_time_min=null num_threads=1 hydra.run.dir=$S/rma_adapt && evaluate checkpoint=$S/rma_adapt/model_1.pt scenario=dynamics \"dynamics=[nominal,'motor_strength=0.6']\" envs_per_command=1 episode_length_s=2 num_threads=1"
run "train +experiment=teacher_rough_goal terrain.num_rows=2 terrain.num_cols=5 init_from=pretrained/teacher_rough/model_732.pt $Q hydra.run.dir=$S/teacher_goal && evaluate checkpoint=$S/teacher_goal/model_1.pt scenario=goal goal_terrains=[pyramid_stairs] envs_per_command=8 goal_time_limit_s=1 num_threads=1"
run "train +experiment=teacher_rough terrain.num_rows=2 terrain.num_cols=5 $Q hydra.run.dir=$S/teacher"
TK=$S/teacher/model_1.pt
run "evaluate checkpoint=$TK scenario=stairs_up step_heights_m=[0.12] envs_per_command=2 num_threads=1"
run "distill teacher=$TK num_envs=16 max_iterations=2 max_time_min=null num_threads=1 hydra.run.dir=$S/student"
run "evaluate checkpoint=$S/student/model_1.pt scenario=stairs_up envs_per_command=2 num_threads=1 step_heights_m=[0.12]"
run "train -m +experiment=optuna_ppo hydra.sweeper.n_trials=2 $Q hydra.sweep.dir=$S/optuna"
run "train -m algo.init_noise_std=0.7,1.0 max_time_min=0.1 num_envs=32 max_iterations=2 sim.num_threads=1 evaluate_at_end=true hydra/launcher=joblib hydra.launcher.n_jobs=2 hydra.sweep.dir=$S/sweep_demo && sweep-summary $S/sweep_demo"
mkdir -p $S/pkg/my_pkg && touch $S/pkg/my_pkg/__init__.py && sed -n '/^# my_pkg\/rewards.py/,/^```$/p' docs/architecture.md | head -n -1 > $S/pkg/my_pkg/rewards.py
run "PYTHONPATH=$S/pkg train '+task.rewards.feet_too_close.func=\"my_pkg.rewards:feet_too_close\"' +task.rewards.feet_too_close.weight=-1 $Q hydra.run.dir=$S/user"
run "PYTHONPATH=$S/pkg train -m '+task.rewards.feet_too_close.func=\"my_pkg.rewards:feet_too_close\"' +task.rewards.feet_too_close.weight=-1,-10 +task.rewards.feet_too_close.params.min_distance_m=0.2 $Q hydra.sweep.dir=$S/user_sweep"
run "runs outputs/smoke"
run "PYTHONPATH=$S/pkg evaluate checkpoint=latest envs_per_command=2 episode_length_s=2 num_threads=1"  # latest: the user-term sweep
run "distill teacher=smoke/teacher resume=latest num_envs=16 max_iterations=3 max_time_min=null num_threads=1 hydra.run.dir=$S/student2"
run "WANDB_MODE=offline WANDB_DIR=$S train logger=wandb $Q hydra.run.dir=$S/wandb"
run "train algo.symmetry.enabled=true $Q hydra.run.dir=$S/sym"
run "train verbose=0 $Q hydra.run.dir=$S/quiet"
run "python -c 'from locomotion import api; run = api.train([\"num_envs=32\", \"max_iterations=2\"]); print(api.evaluate(run, envs_per_command=2, episode_length_s=2.0)[\"summary\"])'"
run "export-policy checkpoint=$CK out_dir=$S/exported"
run "sim2sim policy=$S/exported/policy.onnx envs_per_command=1 episode_length_s=1 settle_s=0.2"
run "sim2sim policy=$S/exported/policy.onnx envs_per_command=1 episode_length_s=1 settle_s=0.2 timestep_s=0.002 cone=elliptic"
run "export-policy checkpoint=$TK out_dir=$S/teacher_exported && sim2sim policy=$S/teacher_exported/policy.onnx scenario=stairs_up step_heights_m=[0.12] envs_per_command=1 stairs_time_limit_s=1"
run "play policy=$S/exported/policy.onnx keys=WWAA duration_s=1"
run "play checkpoint=$CK terrain=stairs keys=WW duration_s=1"
run "play policy=$S/exported/policy.onnx rerun=true duration_s=1"
for name in $(ls pretrained 2>/dev/null); do
  run "sim2sim pretrained=$name envs_per_command=1 episode_length_s=1 settle_s=0.2"
  run "evaluate pretrained=$name envs_per_command=2 episode_length_s=2 num_threads=1"
  run "replay pretrained=$name duration_s=1 num_threads=1"
  run "play pretrained=$name keys=W duration_s=1"
done
run "train bogus_key=1; test \$? -eq 2"
echo "$((n-bad)) passed, $bad failed"
