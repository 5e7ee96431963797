# @package _global_
# Seed 004's student (section 5) of its teacher (+experiment=teacher_seed004): Table 4.1's proprioception and
# Table 4.2's heights, noisy, in; Table 4.3's privileged state and the clean heights reconstructed (eq. 5.1).
# The teacher's privileged and heights groups, which its encoders read, come from its run (noise-free).
#   distill teacher=outputs/<teacher_seed004 run>/model_<it>.pt student_obs=seed004
# Unlike student_obs=rough the student keeps the base linear velocity: Table 4.1 lists it, and the seed's
# student reads the proprioception its teacher reads.
heights_term: height_scan_feet
observations:
  policy:   # the student: Table 4.1 (136, with the CPG phases' sin and cos) + noisy star heights (4 x 52)
    enable_noise: true
    terms:
      velocity_command: {}
      projected_gravity: {noise: 0.05}
      base_lin_vel: {scale: 2.0, noise: 0.1}
      base_ang_vel: {scale: 0.25, noise: 0.2}
      joint_pos_rel: {noise: 0.01}
      joint_vel: {scale: 0.05, noise: 1.5}
      joint_pos_rel_history: {func: joint_pos_rel, history_length: 3, noise: 0.01}
      joint_vel_history: {func: joint_vel, history_length: 2, scale: 0.05, noise: 1.5}
      action_history: {func: last_action, history_length: 2}
      cpg_phase: {}
      height_scan_feet_noisy:
        clip: 1.0
        params: {gaussian_std_m: 0.02, foot_offset_std_m: 0.03, outlier_prob: 0.02, outlier_m: 0.3,
                 missing_prob: 0.05, fill_m: 0.0}
  teacher:   # the teacher's policy group column for column (checked at start), noise-free
    enable_noise: false
    terms:
      velocity_command: {}
      projected_gravity: {}
      base_lin_vel: {scale: 2.0}
      base_ang_vel: {scale: 0.25}
      joint_pos_rel: {}
      joint_vel: {scale: 0.05}
      joint_pos_rel_history: {func: joint_pos_rel, history_length: 3}
      joint_vel_history: {func: joint_vel, history_length: 2, scale: 0.05}
      action_history: {func: last_action, history_length: 2}
      cpg_phase: {}
  reconstruction:   # the decoder's targets: Table 4.3 (41) and the clean heights (208)
    enable_noise: false
    terms:
      foot_contact: {}
      foot_contact_forces: {scale: 0.01, clip: 500.0}
      foot_normals: {}
      ground_friction: {}
      leg_contact: {}
      foot_air_time: {}
      height_scan_feet: {clip: 1.0}
