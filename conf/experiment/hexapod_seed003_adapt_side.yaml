# @package _global_
# Seed 003's parallel-branch adaptation (section 5.3): the stage-2 forward walker
# (+experiment=hexapod_seed003_forward_finetune) trained on in a changed simulator with its main branch frozen
# and only the 20-neuron side branch learning, 1M frames, stage 2's weights [6000, 100, 3000, 150]. The
# comparison, the same with the main branch learning and the side frozen: +experiment=hexapod_seed003_adapt_main.
#   train +experiment=hexapod_seed003_adapt_side init_from=<stage 2 run>/model_<last>.pt
# The change: the seed's g 10 -> 11 is +10 %, here 9.81 -> 10.79 m/s^2; its servo k_p 0.08 -> 0.12 (x1.5) is our
# PD's kp 6 -> 9 N m/rad; its new k_i 0.01 and k_d 0.001 have no counterpart (our servos are PD with kd 0.08
# already, no integral term), so kd stays.
defaults:
  - hexapod_seed003_forward_finetune
  - _self_
init_from: "required: a stage-2 checkpoint of +experiment=hexapod_seed003_forward_finetune"   # refused until given
max_iterations: 2605   # 1M transitions at 16 envs x 24 steps
max_time_min: null
sim:
  gravity_m_s2: 10.79
robot:
  kp: {".*": 9.0}
algo:
  sac_options:
    train_branch: side
