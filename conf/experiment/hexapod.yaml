# @package _global_
# The default recipe at the hexapod's scale (a 1.9 kg robot with 0.1 m legs, seed 003): Go1's commands and
# kernels are sized for a 0.3 m tall robot walking at 1 m/s.
#   train +experiment=hexapod
# - commands: +-0.3 m/s forward, +-0.15 m/s sideways (yaw rates as Go1's);
# - lin-vel kernel sigma 0.25 * 0.3^2: with Go1's 0.25, standing still earns 70 % of the tracking reward at 0.3 m/s;
# - air-time target 0.25 s: its steps are short, and every touchdown under 0.5 s was a penalty (in a first try,
#   the default recipe's 5 minutes ended with legs held in the air and no walking);
# - dof_acc / 10: its light links accelerate about 3x Go1's for the same motion, so the penalty was half the return.
defaults:
  - override /algo: ppo   # the recipe this experiment was measured with (not the default's ppo_fast)
  - override /sim: 200hz   # the physics this experiment was measured with (not the default's 100 Hz)
  - override /randomization: none   # measured without randomization (not the default's robust)
  - override /robot: hexapod
task:
  commands:
    lin_vel_x: [-0.3, 0.3]
    lin_vel_y: [-0.15, 0.15]
    sidestep_fraction: 0.0   # as measured (before section 26's sidesteps)
  rewards:
    tracking_lin_vel: {params: {sigma: 0.0225}}
    feet_air_time: {params: {target_s: 0.25}}
    dof_acc: {weight: -2.5e-8}
