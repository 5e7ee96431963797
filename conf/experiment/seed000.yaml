# @package _global_
# Seed 000 as written: its task (the 48-dim observation with roll/pitch and the z_ref command, its reward set,
# roll/pitch/height terminations: conf/task/velocity_seed000.yaml) under section 5.1's randomization list
# (conf/randomization/seed000.yaml), with the default's robot (Go1), PPO recipe and flat ground.
#   train +experiment=seed000 seed=0      # seeds 0, 1, 2 for a headline number
#   train task=velocity_seed000 randomization=robust   # the same task under the default's randomization
defaults:
  - override /task: velocity_seed000
  - override /randomization: seed000
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_seed000_${robot.name}
