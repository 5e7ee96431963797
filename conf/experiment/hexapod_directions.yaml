# @package _global_
# Our recipe for seed 003's direction-bits task on the hexapod (conf/task/hexapod_directions.yaml), with PPO.
#   train +experiment=hexapod_directions
#   evaluate checkpoint=<run>/model_<last>.pt scenario=directions
defaults:
  - override /algo: ppo   # the recipe this experiment was measured with (not the default's ppo_fast)
  - override /sim: 200hz   # the physics this experiment was measured with (not the default's 100 Hz)
  - override /randomization: none   # measured without randomization (not the default's robust)
  - override /robot: hexapod
  - override /task: hexapod_directions
algo:
  init_noise_std: 0.5   # the pattern generator walks at zero action: explore around it (1.0 tipped it over)
  ppo:
    entropy_coef: 0.005
