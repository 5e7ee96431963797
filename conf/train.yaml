# The default training: Go1 on flat ground tracking joystick commands, rsl-rl PPO.
#   train                                  # this
#   train robot=go1 task=velocity_seed000  # another task preset
#   train num_envs=512 algo.ppo.learning_rate=3e-4 seed=1
defaults:
  - train_schema
  - _self_       # first: a group may set a run setting (algo=sac sets num_envs); the command line still wins
  - robot: go1
  - task: velocity
  - terrain: flat
  - algo: ppo_fast   # conf/algo/ppo.yaml with the 2-core levers of docs/benchmarks.md section 24
  - sim: 100hz       # 10 ms physics on flat ground (section 26); sim=200hz: the 5 ms of every earlier experiment
  - randomization: robust   # friction, masses, gains, joints, latency, IMU bias, pushes (issue #62); none: off
  - override hydra/job_logging: locomotion

num_envs: 1024
seed: 0
max_iterations: 400   # 12-step iterations (ppo_fast): the fewest with which 3 of 3 seeds met the flat targets
                      # (docs/benchmarks.md section 42); a budget in iterations makes the result the CPU's to time, not to change
max_time_min: null     # or a wall-clock limit (minutes); the first limit reached wins
save_interval: 50
torch_threads: 2
logger: tensorboard   # or wandb / neptune (pip install -e .[trackers]); wandb_project, neptune_project
sim:
  num_threads: 0

hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_${task.name}_${robot.name}
  sweep:
    dir: multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
    subdir: ${job_dirname:${hydra.job.num},${hydra.job.override_dirname}}  # 0_algo.ppo.learning_rate=0.0003,seed=1
  job:
    name: train  # the log file: <run dir>/train.log
    chdir: false
