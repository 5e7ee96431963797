# RMA's phase 2 (seed 000 section 5.2.3-5.2.4): phi estimates the phase-1 policy's z = e(mu) from the last
# 0.5 s of states and actions, trained by MSE on the policy's own rollouts; the policy is frozen.
#   train +experiment=rma_flat                          # phase 1: PPO with z = e(mu)
#   adapt teacher=outputs/<phase-1 run>/model_<it>.pt   # phase 2: this
#   adapt teacher=... adaptation.every_k_steps=1        # phi at every policy step (default: every 5, 10 Hz)
# Robot, terrain, task and randomization come from the phase-1 run.
defaults:
  - adapt_schema
  - override hydra/job_logging: locomotion
  - _self_

observations:
  adaptation:   # x_{t-k:t-1}, a_{t-k:t-1}: what a robot measures, 25 steps (0.5 s at 50 Hz), newest first
    enable_noise: true
    terms:
      joint_pos_rel_history: {func: joint_pos_rel, history_length: 25, noise: 0.01}
      joint_vel_history: {func: joint_vel, history_length: 25, scale: 0.05, noise: 1.5}
      base_ang_vel_history: {func: base_ang_vel, history_length: 25, scale: 0.25, noise: 0.2}
      projected_gravity_history: {func: projected_gravity, history_length: 25, noise: 0.05}
      action_history: {func: last_action, history_length: 25}

hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_adapt
  job:
    name: adapt  # the log file: <run dir>/adapt.log
    chdir: false
