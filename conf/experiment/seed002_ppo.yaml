# @package _global_
# Seed 002's PPO success as written (its section 4.1: standing and balancing on AlienGo): its reward and
# terminations (conf/task/goal_seed002_ppo.yaml), 16 parallel envs, learning rate 3e-4, batch size 64, 100,000
# time steps, everything else stable-baselines3 PPO's defaults, mapped onto rsl-rl's PPO: 2048 steps per env
# per rollout, 10 epochs of mini-batches of 64 (512 of them), clip 0.2, GAE 0.95, no entropy bonus, value
# coefficient 0.5, gradient norm 0.5, a fixed learning rate, 64 x 64 tanh networks, std 1 at the start;
# 4 iterations of 16 x 2048 (131,072 steps: SB3 also finishes its last rollout).
#   train +experiment=seed002_ppo
# Normalization: the observations through rsl-rl's empirical normalization (the seed's VecNormalize); rsl-rl
# has no reward normalization, so the rewards are not normalized (docs/seeds.md, Seed 002).
defaults:
  - override /algo: ppo
  - override /robot: aliengo
  - override /task: goal_seed002_ppo
  - override /randomization: none
num_envs: 16
max_iterations: 4
max_time_min: null
algo:
  num_steps_per_env: 2048
  actor_hidden_dims: [64, 64]
  critic_hidden_dims: [64, 64]
  activation: tanh
  obs_normalization: true
  init_noise_std: 1.0
  ppo:
    num_learning_epochs: 10
    num_mini_batches: 512
    clip_param: 0.2
    gamma: 0.99
    lam: 0.95
    value_loss_coef: 0.5
    entropy_coef: 0.0
    learning_rate: 3.0e-4
    max_grad_norm: 0.5
    schedule: fixed
