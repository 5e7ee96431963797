# @package _global_
# A blind student for a flat-ground teacher (conf/task/velocity.yaml's policy group, e.g. RMA's phase 1):
# the teacher's proprioception with its noise (base_lin_vel included, as the RMA policy reads it) and a short
# history in, the decoder reconstructing the contacts and the randomized physics mu (what RMA's z encodes).
#   distill teacher=outputs/rma/s0/phase1/model_<it>.pt student_obs=proprio max_time_min=15
heights_term: null   # no heights: no heights loss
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
      joint_pos_rel_history: {func: joint_pos_rel, history_length: 3, noise: 0.01}
      joint_vel_history: {func: joint_vel, history_length: 2, scale: 0.05, noise: 1.5}
      action_history: {func: last_action, history_length: 2}
  teacher:   # conf/task/velocity.yaml's policy group, noise-free
    enable_noise: false
    terms:
      base_lin_vel: {scale: 2.0}
      base_ang_vel: {scale: 0.25}
      projected_gravity: {}
      velocity_command: {}
      joint_pos_rel: {}
      joint_vel: {scale: 0.05}
      last_action: {}
  reconstruction:
    enable_noise: false
    terms:
      foot_contact: {}
      foot_contact_forces: {scale: 0.01, clip: 500.0}
      leg_contact: {}
      foot_air_time: {}
      randomized_params: {}
