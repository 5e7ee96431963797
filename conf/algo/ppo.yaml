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
  # bf16 autocast in the update where bf16 is native (AVX512-BF16/AMX CPUs, CUDA): about 2x faster there;
  # emulated (AVX2-only CPUs) it is 17x slower than fp32 (docs/benchmarks.md section 1). true/false force it.
  use_mixed_precision: auto
# left-right mirror augmentation (rsl-rl's symmetry_cfg; mirrors from the robot's joint names and axes)
symmetry:
  enabled: false
  use_data_augmentation: true   # every mini-batch doubled with mirrored samples
  use_mirror_loss: false
  mirror_loss_coeff: 0.0
