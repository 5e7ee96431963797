# @package _global_
# The perceptive teacher: PPO on the rough curriculum grid (fractal, stairs up and down, blocks,
# slopes) with star heights, privileged critic inputs, domain randomization and mirror augmentation, 2,029 iterations
# (90 minutes on the 2-core AMD EPYC).
#   train +experiment=teacher_rough
#   train +experiment=teacher_rough algo.symmetry.enabled=false algo.ppo.num_learning_epochs=5 max_time_min=60
#     # the 60-minute recipe of docs/benchmarks.md sections 24-30
#   train +experiment=teacher_rough max_time_min=110 algo.num_steps_per_env=24 algo.actor_hidden_dims=[512,256,128] \
#     algo.critic_hidden_dims=[512,256,128] algo.symmetry.enabled=false algo.ppo.num_learning_epochs=5
#     # the recipe before that (110 min, pretrained/teacher_rough)
#   train +experiment=teacher_rough max_time_min=30 num_envs=512    # a shorter try
defaults:
  - override /algo: ppo   # ppo.yaml with the levers under algo: below (mirror augmentation among them), not ppo_fast
  - override /sim: 200hz   # 5 ms physics: stairs and boxes are not the same at 10 ms (docs/benchmarks.md section 26)
  - override /task: rough_teacher
  - override /terrain: rough
  - override /randomization: teacher
terrain:
  proportions:   # rough.yaml's types, weighted towards the scenarios the teacher is judged on (stairs, blocks)
    pyramid_stairs: 0.25
    pyramid_stairs_inverted: 0.25
    discrete_blocks: 0.4
    fractal: 0.05
    pyramid_slope: 0.05
    pyramid_slope_inverted: 0.0   # 0: left out
    random_uniform: 0.0
  params:
    # rough.yaml: 20 cm; at 20 cm robots that pass the top level go to a random one, so few train at the frontier
    discrete_blocks: {block_height_max_m: 0.25}
task:
  rewards:
    # a foot pushing into a riser or a block's side (legged_gym's stumble); the teacher without it fell on
    # blocks, its front legs caught on an edge (docs/benchmarks.md section 9)
    feet_stumble: {weight: -1.0, params: {ratio: 5.0}}
  terminations:
    out_of_terrain: {time_out: true}   # walking off the grid's edge is not a fall: not penalized, bootstrapped
# seed 0 of the 60-minute recipe stalled on the stairs and, run to 2,250 iterations (108 min), still fell on
# 6.6 % of blocks; with mirror augmentation it met the teacher table in 90 minutes (2,029 iterations on 2 cores;
# over seeds 0-2, time-budgeted to 2,029, 1,927 and 1,645 iterations, each run meets it at its last checkpoint,
# blocks 3.1 +- 1.9 % falls: docs/benchmarks.md sections 31-33). Budgeted by iterations since 2026-12-25: 2,029,
# the shipped teacher_rough_mirror's count, so a slower CPU trains as long, not less
max_iterations: 2029
max_time_min: null
save_interval: 100
algo:
  # rsl-rl's mirror augmentation doubles each mini-batch; 3 epochs instead of ppo.yaml's 5 keep the update's cost
  # near what it was without it
  symmetry: {enabled: true}
  ppo: {num_learning_epochs: 3}
  # the fp32 update of [512, 256, 128] was half of each iteration; [256, 128, 64] made it 2.3x cheaper, and the
  # 12-step rollouts give twice the updates: the end curriculum levels of 110 minutes in 60 (docs section 24)
  num_steps_per_env: 12
  actor_hidden_dims: [256, 128, 64]
  critic_hidden_dims: [256, 128, 64]
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_teacher_rough_${robot.name}
