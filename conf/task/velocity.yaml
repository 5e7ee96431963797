# Joystick velocity tracking (legged_gym's flat-ground recipe).
name: velocity
episode_length_s: 20.0
commands:
  lin_vel_x: [-1.0, 1.0]
  lin_vel_y: [-0.5, 0.5]
  ang_vel_z: [-1.0, 1.0]
  heading: [-3.14159, 3.14159]
  heading_command: false   # yaw rate sampled directly: learned ~2x faster than heading steering (docs/benchmarks.md)
  resampling_time_s: 10.0
  standing_fraction: 0.02
  turn_in_place_fraction: 0.1   # in-place turning is learned last; give it its own share of commands
  turn_in_place_min_rad_s: 0.5  # ...and make those turns real ones (uniform |yaw| would ask many for ~0)
  sidestep_fraction: 0.1        # pure sidesteps (vx = 0, no yaw) are rare under uniform sampling and learned
  sidestep_min_m_s: 0.3         # last: falling on them was the commonest 3-minute failure (benchmarks s. 26)
actions:
  kind: joint_position
observations:
  policy:
    enable_noise: true
    terms:
      base_lin_vel: {scale: 2.0, noise: 0.1}
      base_ang_vel: {scale: 0.25, noise: 0.2}
      projected_gravity: {noise: 0.05}
      velocity_command: {}
      joint_pos_rel: {noise: 0.01}
      joint_vel: {scale: 0.05, noise: 1.5}
      last_action: {}
  critic:
    enable_noise: false
    terms:
      base_lin_vel: {scale: 2.0}
      base_ang_vel: {scale: 0.25}
      projected_gravity: {}
      velocity_command: {}
      joint_pos_rel: {}
      joint_vel: {scale: 0.05}
      last_action: {}
      base_height: {}
      foot_contact: {}
rewards:   # legged_gym's velocity set; weights are per second (the env multiplies by dt)
  tracking_lin_vel: {weight: 1.0, params: {sigma: 0.25}}
  tracking_ang_vel: {weight: 0.5, params: {sigma: 0.25}}
  lin_vel_z: {weight: -2.0}
  ang_vel_xy: {weight: -0.05}
  orientation: {weight: -0.0}
  torques: {weight: -1.0e-5}
  dof_acc: {weight: -2.5e-7}
  action_rate: {weight: -0.01}
  feet_air_time: {weight: 1.0, params: {target_s: 0.5}}
  collision: {weight: -1.0}
  dof_pos_limits: {weight: -10.0}
  base_height: {weight: -0.0}
terminations:
  time_out: {time_out: true}
  illegal_contact: {}
  bad_orientation: {params: {max_roll_rad: 1.0, max_pitch_rad: 1.0}}
  out_of_terrain: {}   # never fires on a plane
clip_reward_at_zero: true
