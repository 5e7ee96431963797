# @package _global_
# Seed 003's forward walker, stage 1 (section 5.1): its SAC preset (hexapod_seed003.yaml) with the bits fixed at
# [1, 0, 0, 0] and the random-search weights [w0, w1, w2, w3] = [10833.473, 0.81, 65.764, 18.75]. Stage 2
# fine-tunes it: +experiment=hexapod_seed003_forward_finetune. Its drift and steering:
#   train +experiment=hexapod_seed003_forward seed=0 max_iterations=...   # the seed: 1.5M frames (about 3 hours)
#   python benchmarks/hexapod_forward.py <run>/model_<last>.pt              # lateral drift (m) over an episode
defaults:
  - hexapod_seed003
  - override /task: hexapod_seed003_forward
  - _self_
algo:
  sac_options:   # seed 003's policy network from section 5.1 on: a 20-neuron side branch, frozen in simulation
    side_branch_width: 20
    train_branch: main
