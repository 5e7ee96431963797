# @package _global_
# A payload on the teacher's back (seed 004 section 6.2, issue #25): pretrained/teacher_rough (the 110-minute
# teacher of 2026-12-15, [512, 256, 128] nets; not the current preset's teacher_rough_mirror, whose networks differ:
# docs/benchmarks.md section 28 measured the fine-tune from this one) fine-tuned with 0-5 kg
# at a random point of its base (terms/randomization.py) and the payload's mass and inertia, each off by up to
# 10 % per episode, among its inputs (payload_estimate, added at zero weight: learn/ppo/widen.py); the critic reads
# the true payload. 51 iterations (~8 min on 2 cores). Without the estimate, the same fine-tune:
#   train +experiment=teacher_rough_payload '~task.observations.policy.terms.payload_estimate'
defaults:
  - teacher_rough
init_from: pretrained/teacher_rough/model_732.pt
randomization:
  payload_mass_kg: [0.0, 5.0]
task:
  observations:
    policy:
      terms:
        payload_estimate: {params: {noise_fraction: 0.1}}
    critic:
      terms:
        payload_params: {}
curriculum:
  max_init_level: 9   # the robots spread over all levels: the teacher starts where it ended
max_iterations: 51   # model_0, model_25, model_50
max_time_min: 1000.0  # by iterations
save_interval: 25
algo:   # the shipped teacher's networks and rollouts
  ppo:
    # not ppo.yaml's 1e-3: from a fresh optimizer, one update at 1e-3 made the teacher fall on every 12 cm
    # climb (100 % of 256), at 1e-4 it still climbs 99.6 % (docs/benchmarks.md section 28)
    learning_rate: 1.0e-4
    num_learning_epochs: 5
  num_steps_per_env: 24
  symmetry: {enabled: false}
  actor_hidden_dims: [512, 256, 128]
  critic_hidden_dims: [512, 256, 128]
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_teacher_rough_payload_${robot.name}
