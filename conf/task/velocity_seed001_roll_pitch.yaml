# Seed 001 section 4.2's second observation variant (+experiment=seed001_roll_pitch): velocity_seed001.yaml with
# the quaternion replaced by roll and pitch (57 dims) and r_orientation by eq. (4). Written out in full (a
# Hydra default cannot drop a key); tests/test_seed001_variants.py checks that nothing else differs.
name: velocity_seed001_roll_pitch
episode_length_s: 10.0          # 2000 policy steps at 200 Hz
commands:
  lin_vel_x: [0.35, 0.4]        # v_target
  lin_vel_y: [0.0, 0.0]
  ang_vel_z: [0.0, 0.0]
  heading_command: false
  resampling_time_s: 10.0       # once per episode
  standing_fraction: 0.0
  small_command_threshold: 0.0
actions:
  kind: task_space              # x [-0.2, 0.2], y [-0.05, 0.05], z [-0.33, -0.15] m per leg (robot.foot_box_m);
                                #   Kp 500 N/m, Kd 10 N s/m, no gravity compensation: task_space's defaults
                                #   (seed 001's), not repeated here, so the joint-space baselines
                                #   (experiment/seed001_*) can change the kind without dropping them
reset:
  yaw_rad: [0.0, 0.0]           # facing +x: r_orientation penalizes any yaw
observations:
  policy:   # section 4.2: 1 + 2 + 3 + 3 + 12 + 12 + 12 + 12 = 57, unscaled, no noise named
    enable_noise: false
    terms:
      base_height: {}
      roll_pitch: {}
      base_lin_vel: {}
      base_ang_vel: {}
      joint_pos: {}
      joint_vel: {}
      foot_pos_leg: {}
      last_action: {}           # the previous action before scaling
  critic:
    enable_noise: false
    terms:
      base_height: {}
      roll_pitch: {}
      base_lin_vel: {}
      base_ang_vel: {}
      joint_pos: {}
      joint_vel: {}
      foot_pos_leg: {}
      last_action: {}
rewards:   # Table 1 (each term x dt, the manager's convention: the seed's per-step sum / 200, same ratios)
  lin_vel_x_error: {weight: -1.0}
  lateral_vel_yaw_rate_sq: {weight: -0.2}   # eq. (4), alpha = 0.2, in place of quat_error
  joint_power: {weight: -0.0001}
  speed_target: {weight: 1.3}
terminations:
  time_out: {time_out: true}
  bad_orientation: {params: {max_roll_rad: 0.4014, max_pitch_rad: 0.5236}}   # 23 and 30 degrees
clip_reward_at_zero: false
