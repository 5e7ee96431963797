# Our recipe for seed 003's task (conf/experiment/hexapod_directions.yaml): the hexapod walks in the direction
# its four control bits choose (forward, backward, left, right in the episode's frame), on all six legs.
# - actions: the tripod pattern generator (kind=cpg: {L1, L3, R2} swing while {L2, R1, R3} stand, then the
#   other way), foot lift and residuals sized to the hexapod's 0.1 m legs: every leg steps by construction
#   (with joint targets it walked on one diagonal pair, docs/benchmarks.md section 11);
# - the bits are the command: velocity tracking at 0.2 m/s in the bit's base-frame direction with the heading of
#   the episode's start held (heading_in_episode_frame), so base-frame and episode-frame directions agree;
# - 20 s episodes, a new direction with 0.5 % chance per step (every 4 s on average), no death wall (seed 003's
#   task as written, with it: conf/task/hexapod_seed003.yaml).
name: hexapod_directions
episode_length_s: 20.0
commands:
  lin_vel_x: [-0.2, 0.2]   # bounds only: the bits set the command
  lin_vel_y: [-0.2, 0.2]
  ang_vel_z: [0.0, 0.0]
  heading_command: false
  resampling_time_s: 1.0e9
  standing_fraction: 0.0
  directions: [forward, backward, left, right]
  direction_speed_m_s: 0.2
  direction_change_prob: 0.005
actions:
  kind: cpg
  base_frequency_hz: 2.5       # stance 0.2 s: 4 cm of travel at 0.2 m/s
  max_frequency_offset_hz: 0.0  # phases locked: the tripods alternate by construction (with +-0.5 Hz per leg
                                #   the policy pulled them apart, tripod index 0.01-0.48, and one leg of
                                #   three seeds stood at 0.18 contact); the action is the foot residuals
  swing_height_m: 0.03
  residual_scale_m: 0.025
observations:
  policy:
    enable_noise: true
    terms:
      base_ang_vel: {scale: 0.25, noise: 0.2}
      projected_gravity: {noise: 0.05}
      direction_bits: {}
      yaw_in_episode_frame: {noise: 0.02}
      cpg_phase: {}
      joint_pos_rel: {noise: 0.01}
      joint_vel: {scale: 0.05, noise: 1.5}
      last_action: {}
  critic:
    enable_noise: false
    terms:
      base_lin_vel: {scale: 2.0}
      base_ang_vel: {scale: 0.25}
      projected_gravity: {}
      direction_bits: {}
      yaw_in_episode_frame: {}
      cpg_phase: {}
      joint_pos_rel: {}
      joint_vel: {scale: 0.05}
      last_action: {}
      base_height: {}
      foot_contact: {}
rewards:   # per second; the hexapod's velocity set with its light, rocking body's penalties cut (a first try with
           # Go1's lin_vel_z, ang_vel_xy and action_rate: their sum beat the tracking terms, the clipped reward
           # was 0 and the policy's entropy grew for 30 iterations)
  tracking_lin_vel: {weight: 1.5, params: {sigma: 0.02}}   # 0.5 x 0.2^2: standing still earns exp(-2) of it
  tracking_ang_vel: {weight: 0.5, params: {sigma: 0.25}}
  heading_in_episode_frame: {weight: -0.5}
  lin_vel_z: {weight: -0.5}
  ang_vel_xy: {weight: -0.01}
  torques: {weight: -1.0e-5}
  dof_acc: {weight: -2.5e-8}
  action_rate: {weight: -0.005}
  collision: {weight: -1.0}
  dof_pos_limits: {weight: -10.0}
terminations:
  time_out: {time_out: true}
  illegal_contact: {}
  bad_orientation: {params: {max_roll_rad: 1.0, max_pitch_rad: 1.0}}
clip_reward_at_zero: true
