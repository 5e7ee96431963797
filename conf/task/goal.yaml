# Goal reaching (seed 002): walk to a goal 1.5-5 m away at a random bearing; a new goal when it is reached
# (within 0.3 m). The goal steers the velocity command (terms/goals.py), so legged_gym's tracking terms shape
# the walk; seed 002's own terms (forward, progress, upright, action L2; its SAC weights 0.6, 1.2, 0.5, -0.001)
# sit beside them.
#   train task=goal robot=aliengo
#   train task=goal task.rewards.tracking_lin_vel.weight=0 task.rewards.tracking_ang_vel.weight=0   # seed 002's terms alone
name: goal
episode_length_s: 20.0
goal:
  distance_m: [1.5, 5.0]
  bearing_rad: [-3.14159, 3.14159]
  reach_radius_m: 0.3
  end_on_reach: false
  speed_m_s: 0.8
commands:   # resampled commands are overwritten by the goal every step
  heading_command: false
  standing_fraction: 0.0
actions:
  kind: joint_position
observations:
  policy:
    enable_noise: true
    terms:
      base_lin_vel: {scale: 2.0, noise: 0.1}
      base_ang_vel: {scale: 0.25, noise: 0.2}
      projected_gravity: {noise: 0.05}
      goal_position_b: {scale: 0.2, clip: 10.0}
      goal_distance: {scale: 0.2, clip: 10.0}
      episode_time_left: {scale: 0.05}
      joint_pos_rel: {noise: 0.01}
      joint_vel: {scale: 0.05, noise: 1.5}
      last_action: {}
  critic:
    enable_noise: false
    terms:
      base_lin_vel: {scale: 2.0}
      base_ang_vel: {scale: 0.25}
      projected_gravity: {}
      goal_position_b: {scale: 0.2, clip: 10.0}
      goal_distance: {scale: 0.2, clip: 10.0}
      episode_time_left: {scale: 0.05}
      joint_pos_rel: {}
      joint_vel: {scale: 0.05}
      last_action: {}
      base_height: {}
      foot_contact: {}
rewards:   # per second (the env multiplies by dt)
  tracking_lin_vel: {weight: 1.0, params: {sigma: 0.25}}
  tracking_ang_vel: {weight: 0.5, params: {sigma: 0.25}}
  goal_progress: {weight: 1.2}
  forward_speed: {weight: 0.6}
  upright: {weight: 0.5}
  goal_reached: {weight: 10.0}
  action_l2: {weight: -0.001}
  lin_vel_z: {weight: -2.0}
  ang_vel_xy: {weight: -0.05}
  torques: {weight: -1.0e-5}
  dof_acc: {weight: -2.5e-7}
  action_rate: {weight: -0.01}
  feet_air_time: {weight: 1.0, params: {target_s: 0.5}}
  collision: {weight: -1.0}
  dof_pos_limits: {weight: -10.0}
terminations:
  time_out: {time_out: true}
  illegal_contact: {}
  bad_orientation: {params: {max_roll_rad: 1.0, max_pitch_rad: 1.0}}
  out_of_terrain: {}
clip_reward_at_zero: true
