# The perceptive teacher (seed 004 section 4, after Miki et al. 2022) on the rough curriculum grid.
# Actor: proprioception + histories (seed 004 Table 4.1) + the star heights around each foot (4 x 52).
# Critic: the same, noise-free, + privileged state (Table 4.3) + the randomized physics.
# Rewards, commands and terminations: the flat-ground recipe (conf/task/velocity.yaml).
defaults:
  - velocity
  - _self_
name: rough_teacher
commands:
  # legged_gym's rough-terrain commands: a heading to hold, not a yaw rate. The curriculum promotes an env
  # that walked half a tile; with sampled yaw rates robots walk circles (0.5 m radius at 0.5 m/s, 1 rad/s)
  # and were demoted for "not walking" (measured: mean stairs level fell from 2 to 0.2 in 13 minutes).
  heading_command: true
  sidestep_fraction: 0.0   # the teacher's recipe as measured (section 26's sidesteps are a flat-ground lever)
rewards:
  feet_clearance: {weight: 0.3, params: {target_m: 0.12}}   # lift swing feet 12 cm over the ground below them
observations:
  policy:
    enable_noise: true
    terms:
      joint_pos_rel_history: {func: joint_pos_rel, history_length: 3, noise: 0.01}
      joint_vel_history: {func: joint_vel, history_length: 2, scale: 0.05, noise: 1.5}
      action_history: {func: last_action, history_length: 2}
      height_scan_feet: {noise: 0.02, clip: 1.0}
  critic:
    enable_noise: false
    terms:
      joint_pos_rel_history: {func: joint_pos_rel, history_length: 3}
      joint_vel_history: {func: joint_vel, history_length: 2, scale: 0.05}
      action_history: {func: last_action, history_length: 2}
      height_scan_feet: {clip: 1.0}
      foot_contact_forces: {scale: 0.01, clip: 500.0}
      foot_normals: {}
      leg_contact: {}
      foot_air_time: {}
      randomized_params: {}
