# @package _global_
# teacher_rough_payload.yaml on seed 004's robot (issue #25): an ANYmal C teacher of
# `train +experiment=teacher_rough robot=anymal_c` fine-tuned with a payload and its noisy estimate.
# The seed's 0-100 kg is twice ANYmal's 50 kg; this is Go1's 0-5 kg (39 % of its 12.7 kg) scaled to the robot:
# 0-20 kg, anywhere on the trunk's top (its box is 0.53 x 0.27 x 0.18 m). The teacher's own networks, rollouts
# and mirror augmentation (teacher_rough.yaml), fine-tuned as the Go1 preset is.
#   train +experiment=teacher_rough_payload_anymal_c init_from=outputs/anymal/teacher_s0/model_1549.pt
#   train +experiment=teacher_rough_payload_anymal_c init_from=... '~task.observations.policy.terms.payload_estimate'
# Its payload lines repeat teacher_rough_payload.yaml's: built on that preset, its init_from (Go1's shipped
# teacher) would stand, since OmegaConf does not let a mandatory `???` replace a value already set.
defaults:
  - teacher_rough
  - override /robot: anymal_c
init_from: "required: an ANYmal C teacher checkpoint"   # none is shipped: refused until given
randomization:
  payload_mass_kg: [0.0, 20.0]
  payload_x_m: [-0.15, 0.15]
  payload_y_m: [-0.07, 0.07]
  payload_z_m: [0.12, 0.12]
task:
  observations:
    policy:
      terms:
        payload_estimate: {params: {noise_fraction: 0.1}}
    critic:
      terms:
        payload_params: {}
curriculum:
  max_init_level: 9
max_iterations: 51
max_time_min: 1000.0
save_interval: 25
algo:
  ppo: {learning_rate: 1.0e-4}   # 1e-3 from a fresh optimizer loses the stairs (teacher_rough_payload.yaml)
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_teacher_rough_payload_${robot.name}
