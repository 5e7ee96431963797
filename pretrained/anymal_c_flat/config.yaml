num_envs: 1024
randomization:
  name: robust
  friction:
  - 0.5
  - 1.25
  motor_strength:
  - 0.9
  - 1.1
  added_base_mass_kg:
  - -1.0
  - 2.0
  com_offset_m:
  - -0.02
  - 0.02
  kp_scale:
  - 0.9
  - 1.1
  kd_scale:
  - 0.9
  - 1.1
  action_latency_steps:
  - 0
  - 1
  push_interval_s: 10.0
  push_velocity_m_s: 1.0
  payload_mass_kg: null
  payload_inertia_kg_m2:
  - 0.001
  - 0.01
  payload_x_m:
  - -0.1
  - 0.1
  payload_y_m:
  - -0.05
  - 0.05
  payload_z_m:
  - 0.06
  - 0.06
  link_mass_scale:
  - 0.85
  - 1.15
  link_inertia_scale:
  - 0.85
  - 1.15
  joint_friction_loss_Nm:
  - 0.0
  - 0.3
  joint_damping_Nms_rad:
  - 0.0
  - 1.0
  joint_armature_scale:
  - 0.5
  - 2.0
  joint_armature_kg_m2: null
  motor_strength_per_joint: true
  imu_gyro_bias_rad_s:
  - -0.05
  - 0.05
  imu_gravity_bias:
  - -0.02
  - 0.02
  only_where_applicable: true
curriculum:
  max_init_level: 4
  move_up_fraction: 0.5
  move_down_fraction: 0.5
  random_tile_at_reset: false
  spawn_jitter_m: 0.3
  out_of_terrain_margin_m: 1.0
  demote_on_fall_only: []
  terms: {}
robot:
  name: anymal_c
  mjcf: anymal_c/anymal_c.xml
  base_body: base
  foot_bodies:
  - LF_FOOT
  - RF_FOOT
  - LH_FOOT
  - RH_FOOT
  thigh_bodies:
  - LF_THIGH
  - RF_THIGH
  - LH_THIGH
  - RH_THIGH
  calf_bodies:
  - LF_SHANK
  - RF_SHANK
  - LH_SHANK
  - RH_SHANK
  joint_names:
  - LF_HAA
  - LF_HFE
  - LF_KFE
  - RF_HAA
  - RF_HFE
  - RF_KFE
  - LH_HAA
  - LH_HFE
  - LH_KFE
  - RH_HAA
  - RH_HFE
  - RH_KFE
  default_joint_pos:
    .._HAA: 0.0
    .F_HFE: 0.4
    .H_HFE: -0.4
    .F_KFE: -0.8
    .H_KFE: 0.8
  kp:
    .*: 80.0
  kd:
    .*: 2.0
  action_scale: 0.5
  nominal_base_height_m: 0.547
  init_base_height_m: 0.62
  termination_contact_bodies:
  - base
  - LF_HIP
  - RF_HIP
  - LH_HIP
  - RH_HIP
  penalized_contact_bodies:
  - LF_THIGH
  - RF_THIGH
  - LH_THIGH
  - RH_THIGH
  - LF_SHANK
  - RF_SHANK
  - LH_SHANK
  - RH_SHANK
  foot_radius_m: 0.03
  foot_box_m: null
  mapping: null
  effort_limit_nm: null
task:
  name: velocity
  episode_length_s: 20.0
  commands:
    lin_vel_x:
    - -1.0
    - 1.0
    lin_vel_y:
    - -0.5
    - 0.5
    ang_vel_z:
    - -1.0
    - 1.0
    heading:
    - -3.14159
    - 3.14159
    heading_command: false
    heading_stiffness: 0.5
    resampling_time_s: 10.0
    standing_fraction: 0.02
    turn_in_place_fraction: 0.1
    turn_in_place_min_rad_s: 0.5
    sidestep_fraction: 0.1
    sidestep_min_m_s: 0.3
    small_command_threshold: 0.2
    base_height: null
    directions: null
    direction_speed_m_s: 0.3
    direction_change_prob: 0.0
  goal: null
  actions:
    kind: joint_position
  observations:
    policy:
      enable_noise: true
      terms:
        base_lin_vel:
          func: ''
          scale: 2.0
          noise: 0.1
          clip: null
          params: {}
          history_length: 0
        base_ang_vel:
          func: ''
          scale: 0.25
          noise: 0.2
          clip: null
          params: {}
          history_length: 0
        projected_gravity:
          func: ''
          scale: 1.0
          noise: 0.05
          clip: null
          params: {}
          history_length: 0
        velocity_command:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
          history_length: 0
        joint_pos_rel:
          func: ''
          scale: 1.0
          noise: 0.01
          clip: null
          params: {}
          history_length: 0
        joint_vel:
          func: ''
          scale: 0.05
          noise: 1.5
          clip: null
          params: {}
          history_length: 0
        last_action:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
          history_length: 0
    critic:
      enable_noise: false
      terms:
        base_lin_vel:
          func: ''
          scale: 2.0
          noise: 0.0
          clip: null
          params: {}
          history_length: 0
        base_ang_vel:
          func: ''
          scale: 0.25
          noise: 0.0
          clip: null
          params: {}
          history_length: 0
        projected_gravity:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
          history_length: 0
        velocity_command:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
          history_length: 0
        joint_pos_rel:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
          history_length: 0
        joint_vel:
          func: ''
          scale: 0.05
          noise: 0.0
          clip: null
          params: {}
          history_length: 0
        last_action:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
          history_length: 0
        base_height:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
          history_length: 0
        foot_contact:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
          history_length: 0
  rewards:
    tracking_lin_vel:
      func: ''
      weight: 1.0
      params:
        sigma: 0.25
    tracking_ang_vel:
      func: ''
      weight: 0.5
      params:
        sigma: 0.25
    lin_vel_z:
      func: ''
      weight: -2.0
      params: {}
    ang_vel_xy:
      func: ''
      weight: -0.05
      params: {}
    orientation:
      func: ''
      weight: -0.0
      params: {}
    torques:
      func: ''
      weight: -1.0e-05
      params: {}
    dof_acc:
      func: ''
      weight: -2.5e-07
      params: {}
    action_rate:
      func: ''
      weight: -0.01
      params: {}
    feet_air_time:
      func: ''
      weight: 1.0
      params:
        target_s: 0.5
    collision:
      func: ''
      weight: -1.0
      params: {}
    dof_pos_limits:
      func: ''
      weight: -10.0
      params: {}
    base_height:
      func: ''
      weight: -0.0
      params: {}
  terminations:
    time_out:
      func: ''
      time_out: true
      params: {}
    illegal_contact:
      func: ''
      time_out: false
      params: {}
    bad_orientation:
      func: ''
      time_out: false
      params:
        max_roll_rad: 1.0
        max_pitch_rad: 1.0
    out_of_terrain:
      func: ''
      time_out: false
      params: {}
  events: {}
  reset:
    joint_pos_noise_rad:
    - -0.1
    - 0.1
    joint_vel_noise_rad_s:
    - -0.5
    - 0.5
    base_lin_vel_noise_m_s:
    - -0.5
    - 0.5
    base_ang_vel_noise_rad_s:
    - -0.5
    - 0.5
    yaw_rad:
    - -3.141592653589793
    - 3.141592653589793
    spawn_spacing_m: 2.0
  clip_reward_at_zero: true
  max_joint_vel_rad_s: 100.0
terrain:
  kind: plane
  num_rows: 10
  num_cols: 20
  tile_size_m: 8.0
  border_m: 4.0
  horizontal_scale_m: 0.1
  box_resolution_m: 0.05
  spawn_patch_m: 1.0
  proportions:
    flat: 1.0
  params: {}
  seed: 0
  curriculum: true
  difficulty_range:
  - 0.0
  - 1.0
  hfield_base_m: 1.0
  max_memory_gb: 2.0
sim:
  timestep_s: 0.01
  decimation: 2
  num_threads: 0
  solver_iterations: 10
  ls_iterations: 20
  skip_static_geoms: null
  gravity_m_s2: null
  backend: mujoco_batch
  warp_device: cpu
seed: 0
algo:
  name: ppo
  num_steps_per_env: 12
  actor_hidden_dims:
  - 128
  - 64
  critic_hidden_dims:
  - 128
  - 64
  activation: elu
  obs_normalization: true
  init_noise_std: 1.0
  ppo:
    num_learning_epochs: 3
    num_mini_batches: 4
    clip_param: 0.2
    gamma: 0.99
    lam: 0.95
    value_loss_coef: 1.0
    entropy_coef: 0.01
    learning_rate: 0.001
    max_grad_norm: 1.0
    schedule: adaptive
    desired_kl: 0.01
    use_mixed_precision: auto
  symmetry:
    enabled: auto
    use_data_augmentation: true
    use_mirror_loss: false
    mirror_loss_coeff: 0.0
  sac: {}
  action_bound: 3.0
  sac_options:
    lr_restart_period_steps: null
    side_branch_width: null
    train_branch: main
  env_encoder: null
  actor_encoders: {}
max_iterations: 400
max_time_min: null
save_interval: 50
resume: null
init_from: null
torch_threads: 2
device: cpu
run_name: ''
export: true
evaluate_at_end: false
quick_check: true
sweep_metric: lin_vel_error_m_s
video_every: 0
video_length_s: 4.0
verbose: 1
save_rank_weights: false
logger: tensorboard
wandb_project: legged-locomotion
neptune_project: legged-locomotion
