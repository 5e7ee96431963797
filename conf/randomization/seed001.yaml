# Seed 001 Table 2 (A1): friction [0.8, 1.0], max motor torque [28.5, 33.5] N m (a +-8 % scale of the
# limit), added base mass +-0.94 kg (20 % of the A1 base); plus seed 000 section 5.1's latency, gains,
# pushes. Observation noise is per observation term (conf/task/*.yaml).
name: seed001
friction: [0.8, 1.0]
motor_strength: [0.92, 1.08]
added_base_mass_kg: [-0.94, 0.94]
com_offset_m: [-0.02, 0.02]
kp_scale: [0.9, 1.1]
kd_scale: [0.9, 1.1]
action_latency_steps: [0, 2]
push_interval_s: 15.0
push_velocity_m_s: 1.0
