# @package _global_
# rma_wide's baseline (issue #62 item 5): the same randomization, critic and budget, and no z: the actor reads
# only its proprioception, as the default recipe's does.
#   train +experiment=rma_wide_baseline seed=0
defaults:
  - override /algo: ppo
  - override /sim: 200hz
  - override /randomization: rma_wide
task:
  commands: {sidestep_fraction: 0.0}
  observations:
    critic:
      terms:
        randomized_params: {}
        payload_params: {}
        model_params: {}
max_iterations: 300
max_time_min: null
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_rma_wide_baseline_${robot.name}
