# @package _global_
# Seed 001 as written (its section 3) on A1: task-space foot positions at 200 Hz tracked by Cartesian PD
# (Kp 500, Kd 10) at 1 kHz, Table 1's reward, Table 2's randomization, Table 3's PPO ([128, 128] tanh,
# lr 1e-4, 10 epochs, mini-batches of 128 samples: 4096 samples per update in 32 mini-batches), and the
# fractal terrain its results were trained on (section 4.4: 2 octaves, 0.02 m, frequency 10, gain 0.25,
# lacunarity 2, a fresh terrain at every reset: here a random tile of a 10 x 4 grid of 8 m fractal tiles).
#   train +experiment=seed001                       # task space
#   train +experiment=seed001_joint_space           # its joint-space baseline (Kp 55, Kd 0.8)
#   train +experiment=seed001_torque                # its torque baseline
defaults:
  - override /algo: ppo   # the recipe this experiment was measured with (not the default's ppo_fast)
  - override /robot: a1
  - override /task: velocity_seed001
  - override /randomization: seed001_table2
  - override /terrain: fractal
terrain:
  params: {fractal: {preset: seed001, amplitude_min_m: 0.02}}   # every tile 0.02 m (no difficulty ramp)
  curriculum: false
curriculum: {random_tile_at_reset: true}
sim:
  timestep_s: 0.001
  decimation: 5
num_envs: 256
algo:
  num_steps_per_env: 16          # 256 x 16 = 4096 samples per update (the seed's horizon)
  actor_hidden_dims: [128, 128]
  critic_hidden_dims: [128, 128]
  activation: tanh
  ppo:
    learning_rate: 1.0e-4
    schedule: fixed
    num_learning_epochs: 10
    num_mini_batches: 32         # 4096 / 128
    gamma: 0.99
    lam: 0.95
    clip_param: 0.2
    value_loss_coef: 1.0
    entropy_coef: 0.0            # SB3's PPO default
