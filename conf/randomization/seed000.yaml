# Seed 000 section 5.1's list as written, redrawn at every reset: floor friction, latency, physical parameters
# (mass, inertia, battery voltage, motor friction), sensor noise and forces. The seed names them and gives no
# ranges: each range here is the one randomization=robust uses for that entry (a Go1-class robot, legged_gym's
# practice), and the seed's words it stands for are beside it. Entries the list does not name (kp/kd gains,
# CoM shift, joint damping and armature) are off. Sensor noise is also the policy group's per-term noise
# (conf/task/velocity_seed000.yaml, enable_noise: true); here it is the IMU's per-episode bias.
#   train +experiment=seed000
name: seed000
friction: [0.5, 1.25]              # "Floor Friction"
action_latency_steps: [0, 1]       # "Latency": 0-10 ms of delay on new targets at sim=100hz
added_base_mass_kg: [-1.0, 2.0]    # "mass": the base
link_mass_scale: [0.85, 1.15]      # "mass": every other body
link_inertia_scale: [0.85, 1.15]   # "inertia"
motor_strength: [0.9, 1.1]         # "battery voltage": a lower voltage, a lower torque limit (per joint)
motor_strength_per_joint: true
joint_friction_loss_Nm: [0.0, 0.3] # "motor friction": each joint's dry friction (Go1's MJCF: 0.1 N m)
imu_gyro_bias_rad_s: [-0.05, 0.05] # "Sensor Noise": a bias per episode, on top of the per-step noise
imu_gravity_bias: [-0.02, 0.02]
push_interval_s: 10.0              # "Forces": a push about every 10 s,
push_velocity_m_s: 1.0             #   each horizontal axis uniform in [-1, 1] m/s
