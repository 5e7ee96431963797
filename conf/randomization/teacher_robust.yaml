# The teacher's randomization (teacher.yaml: friction, motor strength, base mass, CoM, gains, pushes every 15 s)
# plus the default flat recipe's model terms (robust.yaml, issue #62): motor strength per joint, link masses and
# inertias, joint friction loss, damping and armature, action latency and an IMU bias. Latency is in physics
# substeps: 0-2 at the teacher's sim=200hz is robust's 0-10 ms. `+experiment=teacher_rough_robust` trains with it.
name: teacher_robust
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
action_latency_steps: [0, 2]   # physics substeps: 0-10 ms at sim=200hz
imu_gyro_bias_rad_s: [-0.05, 0.05]
imu_gravity_bias: [-0.02, 0.02]
push_interval_s: 15.0
push_velocity_m_s: 1.0
only_where_applicable: true
