# The default flat recipe's randomization (issue #62): legged_gym's practice (friction, base mass, pushes about
# every 10 s) plus seed 000 section 5.1's model terms: motor strength per joint, gains, CoM, link masses and
# inertias, joint friction loss, damping and armature, action latency and an IMU bias. Friction loss and damping
# are values for a Go1-class robot (its MJCF: damping 0, friction loss 0.1 N m); armature is a scale of the
# MJCF's (Go1: 0.01 kg m^2, so 0.005-0.02).
name: robust
friction: [0.5, 1.25]
motor_strength: [0.9, 1.1]
motor_strength_per_joint: true
added_base_mass_kg: [-1.0, 2.0]
com_offset_m: [-0.02, 0.02]
kp_scale: [0.9, 1.1]
kd_scale: [0.9, 1.1]
link_mass_scale: [0.85, 1.15]
link_inertia_scale: [0.85, 1.15]
joint_friction_loss_Nm: [0.0, 0.3]
joint_damping_Nms_rad: [0.0, 1.0]
joint_armature_scale: [0.5, 2.0]
action_latency_steps: [0, 1]   # physics substeps: 0-10 ms at sim=100hz
imu_gyro_bias_rad_s: [-0.05, 0.05]
imu_gravity_bias: [-0.02, 0.02]
push_interval_s: 10.0
push_velocity_m_s: 1.0          # each horizontal axis uniform in [-1, 1] m/s
only_where_applicable: true     # gains and latency off for action kinds that compute torques (torque, task_space, ...)
