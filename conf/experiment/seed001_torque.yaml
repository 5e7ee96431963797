# @package _global_
# Seed 001's torque baseline (its section 4.1): joint torques, effort_limit x clip(a, -1, 1), all else as
# conf/experiment/seed001.yaml.
defaults:
  - seed001
task:
  actions:
    kind: torque
