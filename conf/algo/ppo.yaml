# rsl-rl PPO. Defaults chosen from measurements on a 2-core CPU (docs/benchmarks.md).
name: ppo
num_steps_per_env: 24
actor_hidden_dims: [256, 128, 64]
critic_hidden_dims: [256, 128, 64]
activation: elu
obs_normalization: true
init_noise_std: 1.0
ppo:
  num_learning_epochs: 5
  num_mini_batches: 4
  clip_param: 0.2
  gamma: 0.99
  lam: 0.95
  value_loss_coef: 1.0
  entropy_coef: 0.01
  learning_rate: 1.0e-3
  max_grad_norm: 1.0
  schedule: adaptive
  desired_kl: 0.01
  use_mixed_precision: true   # bf16 autocast in the update
