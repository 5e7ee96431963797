# The teacher's randomization: legged_gym's rough-terrain friction range and pushes, plus
# seed 000 section 5.1's motor strength, payload, CoM and gains.
name: teacher
friction: [0.5, 1.25]
motor_strength: [0.9, 1.1]
added_base_mass_kg: [-1.0, 2.0]
com_offset_m: [-0.02, 0.02]
kp_scale: [0.9, 1.1]
kd_scale: [0.9, 1.1]
action_latency_steps: null   # seed001 has [0, 2]; here it would split each physics call in three (~25 % slower)
push_interval_s: 15.0
push_velocity_m_s: 1.0
