# Seed 001's task as written (its section 3): walk straight ahead at v_target, drawn in [0.35, 0.4] m/s at
# every reset; its 59-dim observation; Table 1's reward; 10 s episodes ended early by roll or pitch only.
#   train +experiment=seed001            (task-space foot positions, Cartesian PD at 1 kHz, policy at 200 Hz)
name: velocity_seed001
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
  policy:   # section 3.2: 1 + 4 + 3 + 3 + 12 + 12 + 12 + 12 = 59, unscaled, no noise named
    enable_noise: false
    terms:
      base_height: {}
      base_quat: {}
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
      base_quat: {}
      base_lin_vel: {}
      base_ang_vel: {}
      joint_pos: {}
      joint_vel: {}
      foot_pos_leg: {}
      last_action: {}
rewards:   # Table 1 (each term x dt, the manager's convention: the seed's per-step sum / 200, same ratios)
  lin_vel_x_error: {weight: -1.0}
  quat_error: {weight: -0.3}
  joint_power: {weight: -0.0001}
  speed_target: {weight: 1.3}
terminations:
  time_out: {time_out: true}
  bad_orientation: {params: {max_roll_rad: 0.4014, max_pitch_rad: 0.5236}}   # 23 and 30 degrees
clip_reward_at_zero: false
