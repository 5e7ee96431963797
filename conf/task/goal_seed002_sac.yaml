# Seed 002's SAC goal reaching as written (its section 4.2 "best model"): the goal task (conf/task/goal.yaml:
# goals 1.5-5 m away at a random bearing, a new one when reached) with the seed's reward alone,
# 0.6 r_forward + 1.2 r_progress + 0.5 r_upright - 0.001 sum(a^2), and its 4000-step time limit (80 s at our
# 50 Hz control). The state is the seed's list: joint angles and velocities, body orientation, the goal.
#   train +experiment=seed002_sac
# Terminations on pitch, roll and the base's height as its section 5.1 names (thresholds ours: the seed gives
# none; AlienGo stands at 0.315 m and starts at 0.40 m).
name: goal_seed002_sac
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
rewards:   # per second (the env multiplies by dt)
  forward_speed: {weight: 0.6}
  goal_progress: {weight: 1.2}
  upright: {weight: 0.5}
  action_l2: {weight: -0.001}
terminations:
  time_out: {time_out: true}
  bad_orientation: {params: {max_roll_rad: 0.8, max_pitch_rad: 0.8}}
  base_too_low: {params: {min_height_m: 0.2}}
  base_too_high: {params: {max_height_m: 0.5}}
  out_of_terrain: {}
clip_reward_at_zero: false
