# @package _global_
# Seed 003's adaptation baseline (section 5.3): as +experiment=hexapod_seed003_adapt_side (the same changed
# simulator, 1M frames, weights and start), with the main branch learning and the side branch frozen, "same as
# all previous training sessions".
#   train +experiment=hexapod_seed003_adapt_main init_from=<stage 2 run>/model_<last>.pt
defaults:
  - hexapod_seed003_adapt_side
  - _self_
algo:
  sac_options:
    train_branch: main
