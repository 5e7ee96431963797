# @package _global_
# Seed 003's hexapod task as written (conf/task/hexapod_seed003.yaml) on our hexapod, with PPO instead of the
# seed's SAC: the algorithm docs/benchmarks.md section 22 compared SAC with (the bits were learnt by our recipe,
# +experiment=hexapod_directions, also PPO).
#   train +experiment=hexapod_seed003_ppo
defaults:
  - override /algo: ppo   # the recipe this experiment was measured with (not the default's ppo_fast)
  - override /sim: 200hz   # the physics this experiment was measured with (not the default's 100 Hz)
  - override /randomization: none   # measured without randomization (not the default's robust)
  - override /robot: hexapod
  - override /task: hexapod_seed003
