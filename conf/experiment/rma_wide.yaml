# @package _global_
# RMA's phase 1 under widened dynamics (issue #62 item 5; conf/randomization/rma_wide.yaml): as rma_flat, with
# mu the 8 randomized_params, the payload (7) and model_params (latency, joint friction loss and damping: 3),
# budgeted by iterations. Its baseline is rma_wide_baseline (the same, without z); phase 2 is `adapt`.
#   train +experiment=rma_wide seed=0                               # phase 1, 300 iterations
#   train +experiment=rma_wide_baseline seed=0                      # the same randomization, no z
#   adapt teacher=outputs/<phase-1 run>/model_299.pt max_iterations=300 max_time_min=null   # phase 2
#   bash benchmarks/rma_wide.sh outputs/rma_wide 0                  # all three and their evaluations
defaults:
  - override /algo: ppo
  - override /sim: 200hz   # latency in 5 ms substeps
  - override /randomization: rma_wide
task:
  commands: {sidestep_fraction: 0.0}
  observations:
    env_params:
      enable_noise: false
      terms:
        randomized_params: {}
        payload_params: {}
        model_params: {}
    critic:
      terms:
        randomized_params: {}
        payload_params: {}
        model_params: {}
algo:
  env_encoder: {group: env_params, latent_dim: 8, hidden_dims: [64, 32]}
max_iterations: 300
max_time_min: null
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_rma_wide_${robot.name}
