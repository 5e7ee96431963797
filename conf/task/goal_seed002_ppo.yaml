# Seed 002's PPO standing and balancing as written (its section 4.1): the goal task with the seed's PPO reward,
# 0.5 forward_reward + 1.0 height + 2.0 up_vector + 0.8 forward_vel - 5 distance_to_target - 10 backward_penalty,
# terminations on pitch, roll, and the base's height too low and too high (section 5.1; thresholds ours, the seed
# gives none), the 4000-step limit of its SAC runs (80 s at 50 Hz; its PPO runs name none).
#   train +experiment=seed002_ppo
name: goal_seed002_ppo
episode_length_s: 80.0
goal:
  distance_m: [1.5, 5.0]
  bearing_rad: [-3.14159, 3.14159]
  reach_radius_m: 0.3
  end_on_reach: false
  speed_m_s: 0.8
commands:
  heading_command: false
  standing_fraction: 0.0
actions:
  kind: joint_position
observations:
  policy:
    enable_noise: false
    terms:
      projected_gravity: {}
      goal_position_b: {scale: 0.2, clip: 10.0}
      goal_distance: {scale: 0.2, clip: 10.0}
      joint_pos_rel: {}
      joint_vel: {scale: 0.05}
  critic:
    enable_noise: false
    terms:
      projected_gravity: {}
      goal_position_b: {scale: 0.2, clip: 10.0}
      goal_distance: {scale: 0.2, clip: 10.0}
      joint_pos_rel: {}
      joint_vel: {scale: 0.05}
rewards:   # per second (the env multiplies by dt); the seed names the terms, our readings of each:
  forward_speed: {weight: 0.5}      # forward_reward: forward speed when positive (m/s), as its SAC r_forward
  height_m: {weight: 1.0}           # height: the base above the ground (m)
  upright: {weight: 2.0}            # up_vector: the cosine of the base's tilt
  forward_vel: {weight: 0.8}        # forward_vel: forward speed, signed (m/s)
  distance_to_goal: {weight: -5.0}  # distance_to_target (m)
  backward_speed: {weight: -10.0}   # backward_penalty: backward speed (m/s)
terminations:
  time_out: {time_out: true}
  bad_orientation: {params: {max_roll_rad: 0.8, max_pitch_rad: 0.8}}
  base_too_low: {params: {min_height_m: 0.2}}
  base_too_high: {params: {max_height_m: 0.5}}
  out_of_terrain: {}
clip_reward_at_zero: false
