# @package _global_
# Goal reaching on the rough grid (seed 002's task where the perceptive teacher walks): the rough teacher,
# fine-tuned with goals that steer its velocity command (terms/goals.py); its observations unchanged, so it starts
# from the shipped teacher's weights.
#   train +experiment=teacher_rough_goal
#   evaluate checkpoint=latest scenario=goal goal_terrains=[flat,pyramid_stairs,discrete_blocks]
defaults:
  - teacher_rough
task:
  goal:
    distance_m: [1.5, 5.0]
    bearing_rad: [-3.14159, 3.14159]
    reach_radius_m: 0.3
    speed_m_s: 0.6   # near the teacher's stairs speed (its scenarios command 0.5 m/s); 3 m in about 6 s
init_from: pretrained/teacher_rough/model_732.pt
max_time_min: 15.0
algo:   # the shipped teacher's networks and rollouts (teacher_rough before its 60-minute recipe)
  num_steps_per_env: 24
  symmetry: {enabled: false}
  ppo: {num_learning_epochs: 5}
  actor_hidden_dims: [512, 256, 128]
  critic_hidden_dims: [512, 256, 128]
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_teacher_rough_goal_${robot.name}
