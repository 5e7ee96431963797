num_envs: 1024
randomization:
  name: none
  friction: null
  motor_strength: null
  added_base_mass_kg: null
  com_offset_m: null
  kp_scale: null
  kd_scale: null
  action_latency_steps: null
  push_interval_s: null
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
curriculum:
  max_init_level: 4
  move_up_fraction: 0.5
  move_down_fraction: 0.5
  random_tile_at_reset: false
  spawn_jitter_m: 0.3
  out_of_terrain_margin_m: 1.0
robot:
  name: hexapod
  mjcf: hexapod/hexapod.xml
  base_body: body
  foot_bodies:
  - L1_foot
  - L2_foot
  - L3_foot
  - R1_foot
  - R2_foot
  - R3_foot
  thigh_bodies:
  - L1_femur
  - L2_femur
  - L3_femur
  - R1_femur
  - R2_femur
  - R3_femur
  calf_bodies:
  - L1_tibia
  - L2_tibia
  - L3_tibia
  - R1_tibia
  - R2_tibia
  - R3_tibia
  joint_names:
  - L1_coxa_joint
  - L1_femur_joint
  - L1_tibia_joint
  - L2_coxa_joint
  - L2_femur_joint
  - L2_tibia_joint
  - L3_coxa_joint
  - L3_femur_joint
  - L3_tibia_joint
  - R1_coxa_joint
  - R1_femur_joint
  - R1_tibia_joint
  - R2_coxa_joint
  - R2_femur_joint
  - R2_tibia_joint
  - R3_coxa_joint
  - R3_femur_joint
  - R3_tibia_joint
  default_joint_pos:
    .._coxa_joint: 0.0
    .._femur_joint: -0.35
    .._tibia_joint: 1.7
  kp:
    .*: 6.0
  kd:
    .*: 0.08
  action_scale: 0.3
  nominal_base_height_m: 0.086
  init_base_height_m: 0.11
  termination_contact_bodies:
  - body
  penalized_contact_bodies:
  - L1_femur
  - L2_femur
  - L3_femur
  - R1_femur
  - R2_femur
  - R3_femur
  - L1_tibia
  - L2_tibia
  - L3_tibia
  - R1_tibia
  - R2_tibia
  - R3_tibia
  foot_radius_m: 0.01
  foot_box_m: null
  mapping: null
  effort_limit_nm: null
task:
  name: hexapod_directions
  episode_length_s: 20.0
  commands:
    lin_vel_x:
    - -0.2
    - 0.2
    lin_vel_y:
    - -0.2
    - 0.2
    ang_vel_z:
    - 0.0
    - 0.0
    heading:
    - -3.141592653589793
    - 3.141592653589793
    heading_command: false
    heading_stiffness: 0.5
    resampling_time_s: 1000000000.0
    standing_fraction: 0.0
    turn_in_place_fraction: 0.0
    turn_in_place_min_rad_s: 0.0
    small_command_threshold: 0.2
    base_height: null
    directions:
    - forward
    - backward
    - left
    - right
    direction_speed_m_s: 0.2
    direction_change_prob: 0.005
  goal: null
  actions:
    kind: cpg
    scale: null
    clip: 100.0
    cartesian_kp: 500.0
    cartesian_kd: 10.0
    cartesian_gravity_compensation: false
    ik_iterations: 6
    base_frequency_hz: 2.5
    max_frequency_offset_hz: 0.0
    swing_height_m: 0.03
    residual_scale_m: 0.025
  observations:
    policy:
      enable_noise: true
      terms:
        base_ang_vel:
          func: ''
          scale: 0.25
          noise: 0.2
          clip: null
          params: {}
        projected_gravity:
          func: ''
          scale: 1.0
          noise: 0.05
          clip: null
          params: {}
        direction_bits:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
        yaw_in_episode_frame:
          func: ''
          scale: 1.0
          noise: 0.02
          clip: null
          params: {}
        cpg_phase:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
        joint_pos_rel:
          func: ''
          scale: 1.0
          noise: 0.01
          clip: null
          params: {}
        joint_vel:
          func: ''
          scale: 0.05
          noise: 1.5
          clip: null
          params: {}
        last_action:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
    critic:
      enable_noise: false
      terms:
        base_lin_vel:
          func: ''
          scale: 2.0
          noise: 0.0
          clip: null
          params: {}
        base_ang_vel:
          func: ''
          scale: 0.25
          noise: 0.0
          clip: null
          params: {}
        projected_gravity:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
        direction_bits:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
        yaw_in_episode_frame:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
        cpg_phase:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
        joint_pos_rel:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
        joint_vel:
          func: ''
          scale: 0.05
          noise: 0.0
          clip: null
          params: {}
        last_action:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
        base_height:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
        foot_contact:
          func: ''
          scale: 1.0
          noise: 0.0
          clip: null
          params: {}
  rewards:
    tracking_lin_vel:
      func: ''
      weight: 1.5
      params:
        sigma: 0.02
    tracking_ang_vel:
      func: ''
      weight: 0.5
      params:
        sigma: 0.25
    heading_in_episode_frame:
      func: ''
      weight: -0.5
      params: {}
    lin_vel_z:
      func: ''
      weight: -0.5
      params: {}
    ang_vel_xy:
      func: ''
      weight: -0.01
      params: {}
    torques:
      func: ''
      weight: -1.0e-05
      params: {}
    dof_acc:
      func: ''
      weight: -2.5e-08
      params: {}
    action_rate:
      func: ''
      weight: -0.005
      params: {}
    collision:
      func: ''
      weight: -1.0
      params: {}
    dof_pos_limits:
      func: ''
      weight: -10.0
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
  timestep_s: 0.005
  decimation: 4
  num_threads: 0
  solver_iterations: 10
  ls_iterations: 20
  skip_static_geoms: null
seed: 0
algo:
  name: ppo
  num_steps_per_env: 24
  actor_hidden_dims:
  - 256
  - 128
  - 64
  critic_hidden_dims:
  - 256
  - 128
  - 64
  activation: elu
  obs_normalization: true
  init_noise_std: 0.5
  ppo:
    num_learning_epochs: 5
    num_mini_batches: 4
    clip_param: 0.2
    gamma: 0.99
    lam: 0.95
    value_loss_coef: 1.0
    entropy_coef: 0.005
    learning_rate: 0.001
    max_grad_norm: 1.0
    schedule: adaptive
    desired_kl: 0.01
    use_mixed_precision: auto
  symmetry:
    enabled: false
    use_data_augmentation: true
    use_mirror_loss: false
    mirror_loss_coeff: 0.0
  sac: {}
  action_bound: 3.0
  env_encoder: null
max_iterations: 100000
max_time_min: 30.0
save_interval: 50
resume: null
init_from: null
torch_threads: 2
device: cpu
run_name: ''
export: true
evaluate_at_end: false
sweep_metric: lin_vel_error_m_s
video_every: 0
video_length_s: 4.0
verbose: 1
save_rank_weights: false
logger: tensorboard
wandb_project: legged-locomotion
neptune_project: legged-locomotion
