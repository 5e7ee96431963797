# Seed 004's teacher as written (its section 4.1): the actor reads Table 4.1's proprioception (136 values) in
# `policy`, Table 4.2's heights (4 x 52) in `heights` and Table 4.3's privileged state (41 values) in
# `privileged`, the last two through encoders (algo.actor_encoders, conf/experiment/teacher_seed004.yaml);
# its action is 16-dim: 4 leg-frequency offsets of a central pattern generator and 12 joint targets
# (task.actions.kind=cpg_joint), the phases observed as sin and cos (Table 4.1's 8 values of CPG information).
# Commands, rewards, terminations: rough_teacher.yaml's (velocity.yaml's with its changes), written out because
# a Hydra default cannot drop observation terms; tests/test_seed004.py checks that they are the same.
name: rough_teacher_seed004
episode_length_s: 20.0
commands:
  lin_vel_x: [-1.0, 1.0]
  lin_vel_y: [-0.5, 0.5]
  ang_vel_z: [-1.0, 1.0]
  heading: [-3.14159, 3.14159]
  heading_command: true
  resampling_time_s: 10.0
  standing_fraction: 0.02
  turn_in_place_fraction: 0.1
  turn_in_place_min_rad_s: 0.5
  sidestep_fraction: 0.0
  sidestep_min_m_s: 0.3
actions:
  kind: cpg_joint   # a = [4 frequency offsets, 12 joint residuals]; the seed gives no frequencies or scales:
                    # the kind's defaults (2 Hz +- 1 Hz, 6 cm swing, 0.25 rad per unit)
observations:
  policy:   # Table 4.1: 3 + 3 + 3 + 3 + 12 + 12 + 3 x 12 + 2 x 12 + 2 x 16 + 8 = 136
    enable_noise: true
    terms:
      velocity_command: {}
      projected_gravity: {noise: 0.05}
      base_lin_vel: {scale: 2.0, noise: 0.1}
      base_ang_vel: {scale: 0.25, noise: 0.2}
      joint_pos_rel: {noise: 0.01}                  # joint angle residuals: angle minus the homing pose
      joint_vel: {scale: 0.05, noise: 1.5}
      joint_pos_rel_history: {func: joint_pos_rel, history_length: 3, noise: 0.01}
      joint_vel_history: {func: joint_vel, history_length: 2, scale: 0.05, noise: 1.5}
      action_history: {func: last_action, history_length: 2}
      cpg_phase: {}                                 # sin, cos of each leg's phase
  heights:   # Table 4.2: 4 x 52 star samples around the feet
    enable_noise: true
    terms:
      height_scan_feet: {noise: 0.02, clip: 1.0}
  privileged:   # Table 4.3: 4 + 4 x 3 + 4 x 3 + 1 + 4 + 4 + 4 = 41
    enable_noise: false
    terms:
      foot_contact: {}
      foot_contact_forces: {scale: 0.01, clip: 500.0}   # reaction forces, world frame
      foot_normals: {}
      ground_friction: {}
      leg_contact: {}                                   # upper legs (thighs), then lower legs (shanks)
      foot_air_time: {}
  critic:   # the same, noise-free, and the randomized physics (as rough_teacher.yaml's critic)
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
      height_scan_feet: {clip: 1.0}
      foot_contact: {}
      foot_contact_forces: {scale: 0.01, clip: 500.0}
      foot_normals: {}
      ground_friction: {}
      leg_contact: {}
      foot_air_time: {}
      randomized_params: {}
rewards:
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
  feet_clearance: {weight: 0.3, params: {target_m: 0.12}}
terminations:
  time_out: {time_out: true}
  illegal_contact: {}
  bad_orientation: {params: {max_roll_rad: 1.0, max_pitch_rad: 1.0}}
  out_of_terrain: {}
clip_reward_at_zero: true
