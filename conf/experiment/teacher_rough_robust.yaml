# @package _global_
# The teacher preset (teacher_rough.yaml, unchanged: terrain, rewards, PPO levers, 2,029 iterations) trained with
# the default recipe's model terms as well (conf/randomization/teacher_robust.yaml, issue #62 item 2): link masses
# and inertias, joint friction, damping and armature, 0-10 ms action latency, IMU bias, motor strength per joint.
#   train +experiment=teacher_rough_robust
#   bash benchmarks/teacher_robust.sh outputs/teacher_robust 0    # train, then the teacher table nominal and randomized
defaults:
  - teacher_rough
  - override /randomization: teacher_robust
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_teacher_rough_robust_${robot.name}
