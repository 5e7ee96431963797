# @package _global_
# Seed 001 section 4.2's first observation variant: section 3.2's 59 values plus four foot-contact indicators
# (1 in contact), s in R^63; all else as conf/experiment/seed001.yaml. The seed trained it five times: the robot
# stabilized for long periods, then leaned forward and ended the episode.
#   train +experiment=seed001_foot_contacts seed=0
defaults:
  - seed001
task:
  observations:
    policy:
      terms:
        foot_contact: {}
    critic:
      terms:
        foot_contact: {}
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_seed001_foot_contacts_${robot.name}
