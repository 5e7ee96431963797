# @package _global_
# The perceptive student's groups (conf/distill.yaml): proprioception + noisy star heights in, the teacher's
# noise-free inputs for its labels, and the decoder's targets with the clean heights.
heights_term: height_scan_feet
observations:
  policy:   # the student: what a real robot has (no base linear velocity, no privileged state, noisy heights)
    enable_noise: true
    terms:
      base_ang_vel: {scale: 0.25, noise: 0.2}
      projected_gravity: {noise: 0.05}
      velocity_command: {}
      joint_pos_rel: {noise: 0.01}
      joint_vel: {scale: 0.05, noise: 1.5}
      last_action: {}
      joint_pos_rel_history: {func: joint_pos_rel, history_length: 3, noise: 0.01}
      joint_vel_history: {func: joint_vel, history_length: 2, scale: 0.05, noise: 1.5}
      action_history: {func: last_action, history_length: 2}
      height_scan_feet_noisy:
        clip: 1.0
        params: {gaussian_std_m: 0.02, foot_offset_std_m: 0.03, outlier_prob: 0.02, outlier_m: 0.3,
                 missing_prob: 0.05, fill_m: 0.0}
  teacher:   # must match the teacher's policy group column for column (checked at start); noise-free labels
    enable_noise: false
    terms:
      base_lin_vel: {scale: 2.0}
      base_ang_vel: {scale: 0.25}
      projected_gravity: {}
      velocity_command: {}
      joint_pos_rel: {}
      joint_vel: {scale: 0.05}
      last_action: {}
      joint_pos_rel_history: {func: joint_pos_rel, history_length: 3}
      joint_vel_history: {func: joint_vel, history_length: 2, scale: 0.05}
      action_history: {func: last_action, history_length: 2}
      height_scan_feet: {clip: 1.0}
  reconstruction:   # the decoder's targets: seed 004 Table 4.3 + the randomized physics, and the clean heights
    enable_noise: false
    terms:
      foot_contact: {}
      foot_contact_forces: {scale: 0.01, clip: 500.0}
      foot_normals: {}
      leg_contact: {}
      foot_air_time: {}
      randomized_params: {}
      height_scan_feet: {clip: 1.0}
