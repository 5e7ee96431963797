# @package _global_
# Seed 001 section 4.5's body-height termination: an episode also ends when the base is below a constant
# fraction of the leg length (the seed tried 22-28 %). A1's leg (robots/a1/a1.xml): thigh 0.2 m + calf 0.2 m,
# thigh joint to foot centre with the knee straight = 0.400 m (tests/test_seed001_variants.py measures it
# from the model); 25 %, the middle of the range, is 0.100 m of base height above the ground under it
# (22 %: 0.088 m, 28 %: 0.112 m). All else as conf/experiment/seed001.yaml. The seed: episodes ended quickly,
# the robot tilting forward for the velocity reward.
#   train +experiment=seed001_height_termination seed=0
#   train +experiment=seed001_height_termination task.terminations.base_too_low.params.min_height_m=0.088
defaults:
  - seed001
task:
  terminations:
    base_too_low: {params: {min_height_m: 0.1}}
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_seed001_height_termination_${robot.name}
