teacher: pretrained/teacher_rough_mirror/model_2028.pt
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
      velocity_command:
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
      joint_pos_rel_history:
        func: ''
        scale: 1.0
        noise: 0.01
        clip: null
        params:
          length: 3
      joint_vel_history:
        func: ''
        scale: 0.05
        noise: 1.5
        clip: null
        params:
          length: 2
      action_history:
        func: ''
        scale: 1.0
        noise: 0.0
        clip: null
        params:
          length: 2
      height_scan_feet_noisy:
        func: ''
        scale: 1.0
        noise: 0.0
        clip: 1.0
        params:
          gaussian_std_m: 0.02
          foot_offset_std_m: 0.03
          outlier_prob: 0.02
          outlier_m: 0.3
          missing_prob: 0.05
          fill_m: 0.0
  teacher:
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
      velocity_command:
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
      joint_pos_rel_history:
        func: ''
        scale: 1.0
        noise: 0.0
        clip: null
        params:
          length: 3
      joint_vel_history:
        func: ''
        scale: 0.05
        noise: 0.0
        clip: null
        params:
          length: 2
      action_history:
        func: ''
        scale: 1.0
        noise: 0.0
        clip: null
        params:
          length: 2
      height_scan_feet:
        func: ''
        scale: 1.0
        noise: 0.0
        clip: 1.0
        params: {}
  reconstruction:
    enable_noise: false
    terms:
      foot_contact:
        func: ''
        scale: 1.0
        noise: 0.0
        clip: null
        params: {}
      foot_contact_forces:
        func: ''
        scale: 0.01
        noise: 0.0
        clip: 500.0
        params: {}
      foot_normals:
        func: ''
        scale: 1.0
        noise: 0.0
        clip: null
        params: {}
      leg_contact:
        func: ''
        scale: 1.0
        noise: 0.0
        clip: null
        params: {}
      foot_air_time:
        func: ''
        scale: 1.0
        noise: 0.0
        clip: null
        params: {}
      randomized_params:
        func: ''
        scale: 1.0
        noise: 0.0
        clip: null
        params: {}
      height_scan_feet:
        func: ''
        scale: 1.0
        noise: 0.0
        clip: 1.0
        params: {}
heights_term: height_scan_feet
student:
  recurrent: true
  rnn_type: gru
  rnn_hidden_dim: 256
  rnn_num_layers: 1
  hidden_dims:
  - 256
  - 128
  decoder_hidden_dims:
  - 256
  activation: elu
  obs_normalization: true
  init_noise_std: 0.1
algo:
  num_steps_per_env: 24
  num_learning_epochs: 5
  gradient_length: 8
  learning_rate: 0.001
  max_grad_norm: 1.0
  loss_type: mse
  privileged_loss_coef: 0.5
  heights_loss_coef: 0.5
  beta: 0.0
  beta_decay: 0.95
  use_mixed_precision: null
noise_scale_start: 0.0
noise_curriculum_iterations: 100
num_envs: 1024
seed: 0
max_iterations: 100000
max_time_min: 11.0
save_interval: 50
resume: outputs/student/mirror_s0/model_126.pt
torch_threads: 2
num_threads: 0
run_name: ''
export: true
verbose: 1
