# Seed 003's hexapod task as written (D. Adamkovic, master thesis, University of Zilina, sections 3.2, 4.2 and
# 5): direction bits c0-c3 (forward, backward, left, right) chosen at the episode start and changed with 1 %
# chance per step; the state is joint angles and velocities, roll/pitch/yaw, the bits and the last output,
# extended with a history of N = 5 (the thesis's final N); R_tot = w0 R0 - w1 R1 - w2 R2 - w3 R3 with the
# weights of its random search; a roll past 90 degrees and the "death wall" end an episode, 150 s at most.
#   train +experiment=hexapod_seed003          (SAC, the seed's settings; PPO: +experiment=hexapod_seed003_ppo)
# R2 is roll and pitch (section 5.1's measured "non-zero roll and pitch punishment", and the Slovak summary's
# "roll a pitch uhly", appendix C.2); its one sentence "rotation of the body against the Z-axis" read as a yaw rate is the variant
# task=hexapod_seed003_yaw_rate. R3 is signed, sum_i omega_i tau_i dt as section 4.2 writes it.
# What differs: our hexapod and MuJoCo (not PyBullet), 50 Hz control; yaw is against the episode's frame (the
# heading it starts with) as the thesis's world axes; 331 observation values against the seed's 348 (61 now
# and 5 previous of joint angles, velocities and the output: the body angles' history is left out, as the
# sim2sim runner, deploy/observations.py, keeps no history of them; the seed does not break its 348 down); the
# wall's start gap and speed are ours (the thesis gives none).
name: hexapod_seed003
episode_length_s: 150.0
commands:
  lin_vel_x: [-0.2, 0.2]   # the velocity ranges only bound the direction speed's checks; the bits set it
  lin_vel_y: [-0.2, 0.2]
  ang_vel_z: [0.0, 0.0]
  heading_command: false
  resampling_time_s: 1.0e9   # only the 1 % per-step chance changes the direction
  standing_fraction: 0.0
  directions: [forward, backward, left, right]
  direction_speed_m_s: 0.2
  direction_change_prob: 0.01
actions:
  kind: joint_position
observations:
  policy:
    enable_noise: false
    terms:
      joint_pos: {}
      joint_vel: {scale: 0.05}
      roll_pitch: {}
      yaw_in_episode_frame: {}
      direction_bits: {}
      last_action: {}
      joint_pos_rel_history: {func: joint_pos_rel, history_length: 5}
      joint_vel_history: {func: joint_vel, history_length: 5, scale: 0.05}
      action_history: {func: last_action, history_length: 5}
  critic:
    enable_noise: false
    terms:
      joint_pos: {}
      joint_vel: {scale: 0.05}
      roll_pitch: {}
      yaw_in_episode_frame: {}
      direction_bits: {}
      last_action: {}
      joint_pos_rel_history: {func: joint_pos_rel, history_length: 5}
      joint_vel_history: {func: joint_vel, history_length: 5, scale: 0.05}
      action_history: {func: last_action, history_length: 5}
      base_lin_vel: {scale: 2.0}
      base_ang_vel: {scale: 0.25}
rewards:   # weight x dt x rate = the thesis's w x (per-step quantity): R0, R1 in m, R2 in rad, R3 in J
  direction_progress: {weight: 10833.473}   # R0
  direction_sideways: {weight: -0.81}       # R1
  r2_rotation: {func: roll_pitch_step, weight: -65.764}   # |roll| + |pitch| each step
  r3_energy: {func: joint_power, weight: -18.75}          # sum_i omega_i tau_i, signed
terminations:
  time_out: {time_out: true}
  bad_orientation: {params: {max_roll_rad: 1.5708, max_pitch_rad: 1.5708}}
  death_wall: {params: {start_gap_m: 0.3, speed_m_s: 0.1}}
clip_reward_at_zero: false
