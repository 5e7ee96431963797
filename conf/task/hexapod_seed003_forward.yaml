# Seed 003's one success, stage 1 (section 5.1): its task (conf/task/hexapod_seed003.yaml) with the bits fixed at
# [c0, c1, c2, c3] = [1, 0, 0, 0], forward in the episode's frame, never changed.
#   train +experiment=hexapod_seed003_forward
defaults:
  - hexapod_seed003
  - _self_
name: hexapod_seed003_forward
commands:
  directions: [forward]
  direction_change_prob: 0.0
