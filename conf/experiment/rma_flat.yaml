# @package _global_
# RMA's phase 1 (seed 000 section 5.2.1-5.2.2; learn/distill/rma.py): PPO on flat ground under widened dynamics
# randomization, the actor reading z = e(mu) (mu: the randomized parameters, 8 values) beside its
# proprioception; then phase 2 fits phi to z from the state/action history.
#   train +experiment=rma_flat                             # phase 1
#   adapt teacher=outputs/<this run>/model_<it>.pt         # phase 2 (conf/adapt.yaml)
#   train algo=ppo sim=200hz task.commands.sidestep_fraction=0 randomization=rma max_time_min=15   # the baseline
defaults:
  - override /algo: ppo   # the recipe this experiment was measured with (not the default's ppo_fast)
  - override /sim: 200hz   # the physics this experiment was measured with (not the default's 100 Hz)
  - override /randomization: rma
task:
  commands: {sidestep_fraction: 0.0}   # as measured (before section 26's sidesteps)
  observations:
    env_params:   # mu: what phase 1's encoder reads (a robot cannot measure it; phi estimates its encoding)
      enable_noise: false
      terms:
        randomized_params: {}
    critic:
      terms:
        randomized_params: {}
algo:
  env_encoder: {group: env_params, latent_dim: 8, hidden_dims: [64, 32]}
max_iterations: 100000
max_time_min: 15.0
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_rma_flat_${robot.name}
