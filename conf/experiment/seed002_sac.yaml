# @package _global_
# Seed 002's SAC goal reaching as written (its section 4.2 "best model", the "seal walk" after 50M steps): its
# reward and 4000-step limit (conf/task/goal_seed002_sac.yaml), 48 parallel envs, learning rate 1e-4, batch
# 256, replay buffer 1e6, tau 0.005, everything else stable-baselines3 SAC's defaults (256 x 256 ReLU, entropy
# coefficient auto from 1.0, 100 random steps first, one update per env step). Its 50M steps are
# 50M / 48 = 1.04M batched steps: max_iterations=43403 at 24 per iteration.
#   train +experiment=seed002_sac
#   evaluate checkpoint=<run>/model_<last>.pt scenario=goal    # success, speed, pitch and air time (seal walk)
# The lr 3e-4 / batch 64 set the issue names is the seed's PPO set (section 4.1): +experiment=seed002_ppo.
defaults:
  - override /algo: sac
  - override /robot: aliengo
  - override /task: goal_seed002_sac
  - override /randomization: none
num_envs: 48
task:
  rewards:
    termination: {weight: 0.0}   # the seed names no fall penalty (conf/algo/sac.yaml's -100 is ours)
algo:
  actor_hidden_dims: [256, 256]
  critic_hidden_dims: [256, 256]
  activation: relu
  obs_normalization: false      # DummyVecEnv, no VecNormalize for its SAC
  sac:
    learning_rate: 1.0e-4
    buffer_size: 1000000
    learning_starts: 100
    batch_size: 256
    tau: 0.005
    gamma: 0.99
    train_freq: 1
    gradient_steps: 1           # SB3's default: one update per batched step of 48 transitions
    ent_coef: auto
    target_entropy: auto
