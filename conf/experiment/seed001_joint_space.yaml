# @package _global_
# Seed 001's joint-space baseline (its section 4.1): joint targets tracked by PD with Kp 55, Kd 0.8, all else
# as conf/experiment/seed001.yaml.
defaults:
  - seed001
task:
  actions:
    kind: joint_position
robot:
  kp: {".*": 55.0}
  kd: {".*": 0.8}
