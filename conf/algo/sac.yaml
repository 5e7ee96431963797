# @package _global_
# stable-baselines3 SAC (locomotion/learn/sac/sac.py; the library pick and these settings: docs/algorithms.md).
#   train algo=sac max_time_min=30
num_envs: 256   # the update is the bottleneck: 256 envs, 1 update per batched step (docs/algorithms.md)
task:
  rewards:   # a fall costs 100 x dt = 2: with the reward clipped at zero and no penalty, SAC's random warm-up
    termination: {weight: -100.0}   # returns are all 0; unclipped, it learns to fall at once (docs/algorithms.md)
algo:
  name: sac
  num_steps_per_env: 24        # batched env steps per iteration (a progress line, a metrics.csv row)
  actor_hidden_dims: [256, 256]
  critic_hidden_dims: [256, 256]
  activation: relu
  obs_normalization: true      # running mean/std of the observations (SB3's VecNormalize), clipped at 10
  action_bound: 3.0            # tanh's +-1 is +-3 action units (0.75 rad on Go1) from the default pose;
                               # the shipped PPO Go1 walks within +-2.8 (99 % within +-1.6)
  sac:                         # stable_baselines3.SAC keywords, verbatim
    learning_rate: 3.0e-4
    buffer_size: 1000000       # transitions
    learning_starts: 5120      # uniform random actions for this many transitions, then learning
    batch_size: 1024
    tau: 0.005
    gamma: 0.99
    train_freq: 1
    gradient_steps: 1          # updates per batched env step (num_envs transitions)
    n_steps: 1                 # n-step returns (SB3's NStepReplayBuffer)
    ent_coef: auto_0.001       # the rewards are per step (x dt, ~0.03 at best): an initial 1.0 drowns them
    target_entropy: auto
