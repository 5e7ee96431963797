# @package _global_
# Seed 003's forward walker, stage 2 (section 5.1): stage 1's walker (+experiment=hexapod_seed003_forward)
# trained on with [w0, w1, w2, w3] = [6000, 100, 3000, 150], "to make punishment terms more significant"; the
# seed ran 4M frames, and from scratch with these weights its training failed.
#   train +experiment=hexapod_seed003_forward_finetune init_from=<stage 1 run>/model_<last>.pt
defaults:
  - hexapod_seed003_forward
  - _self_
init_from: "required: a stage-1 checkpoint of +experiment=hexapod_seed003_forward"   # refused until given
task:
  rewards:
    direction_progress: {weight: 6000.0}
    direction_sideways: {weight: -100.0}
    r2_rotation: {weight: -3000.0}
    r3_energy: {weight: -150.0}
