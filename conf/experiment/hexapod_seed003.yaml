# @package _global_
# Seed 003's hexapod task as written (conf/task/hexapod_seed003.yaml) on our hexapod, with PPO.
#   train +experiment=hexapod_seed003
defaults:
  - override /algo: ppo   # the recipe this experiment was measured with (not the default's ppo_fast)
  - override /sim: 200hz   # the physics this experiment was measured with (not the default's 100 Hz)
  - override /randomization: none   # measured without randomization (not the default's robust)
  - override /robot: hexapod
  - override /task: hexapod_seed003
