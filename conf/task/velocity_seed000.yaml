# Seed 000's task: its 48-dim observation (roll/pitch instead of gravity, absolute joint
# positions, z_ref command), its reward set, and its roll/pitch/height terminations.
name: velocity_seed000
episode_length_s: 20.0
commands:
  lin_vel_x: [-1.0, 1.0]
  lin_vel_y: [-0.5, 0.5]
  ang_vel_z: [-1.0, 1.0]
  heading_command: false
  resampling_time_s: 10.0
  standing_fraction: 0.02
  base_height: [0.25, 0.32]
actions:
  kind: joint_position
observations:
  policy:   # 3 + 3 + 2 + 12 + 12 + 12 + 3 + 1 = 48
    enable_noise: true
    terms:
      base_lin_vel: {scale: 2.0, noise: 0.1}
      base_ang_vel: {scale: 0.25, noise: 0.2}
      roll_pitch: {noise: 0.05}
      joint_pos: {noise: 0.01}
      joint_vel: {scale: 0.05, noise: 1.5}
      last_action: {}
      velocity_command: {}
      base_height_command: {}
  critic:
    enable_noise: false
    terms:
      base_lin_vel: {scale: 2.0}
      base_ang_vel: {scale: 0.25}
      roll_pitch: {}
      joint_pos: {}
      joint_vel: {scale: 0.05}
      last_action: {}
      velocity_command: {}
      base_height_command: {}
      base_height: {}
rewards:
  tracking_lin_vel: {weight: 1.0, params: {sigma: 1.0}}   # exp(-|err|^2) as written in seed 000
  tracking_ang_vel: {weight: 0.5, params: {sigma: 1.0}}
  base_height_to_ref: {weight: -10.0}
  pose_similarity: {weight: -0.1}
  action_rate: {weight: -0.01}
  lin_vel_z: {weight: -2.0}
  roll_pitch: {weight: -1.0}
terminations:
  time_out: {time_out: true}
  bad_orientation: {params: {max_roll_rad: 0.4, max_pitch_rad: 0.5}}   # seed 001 section 3.4: 23 and 30 degrees
  base_too_low: {params: {min_height_m: 0.15}}
clip_reward_at_zero: false
