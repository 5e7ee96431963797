# @package _global_
# The perceptive teacher: PPO on the rough curriculum grid (fractal, stairs up and down, blocks,
# slopes) with star heights, privileged critic inputs and domain randomization, 2 hours at most.
#   train +experiment=teacher_rough
#   train +experiment=teacher_rough max_time_min=30 num_envs=512    # a shorter try
defaults:
  - override /task: rough_teacher
  - override /terrain: rough
  - override /randomization: teacher
max_iterations: 100000
max_time_min: 110.0
save_interval: 100
algo:
  actor_hidden_dims: [512, 256, 128]
  critic_hidden_dims: [512, 256, 128]
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_teacher_rough_${robot.name}
