# Seed 001 Table 2 (A1): friction [0.8, 1.0]; maximum motor torque [28.5, 33.5] N m, a scale of the A1's
# 33.5 N m limit (robots/a1/a1.xml): [0.8507, 1.0]; added base mass +-0.94 kg (20 % of the 4.713 kg base); centre
# of mass [-0.15, 0.15] m each axis. Beyond the table, our additions (no seed gives their numbers: seed 000
# section 5.1 names latency and forces without ranges and does not name gains): kp/kd +-10 %, 0-2 physics
# substeps of action latency, pushes of up to 1 m/s every 15 s. Table 2 alone: randomization=seed001_table2.
# Observation noise is per observation term (conf/task/*.yaml).
name: seed001
friction: [0.8, 1.0]
motor_strength: [0.8507, 1.0]
added_base_mass_kg: [-0.94, 0.94]
com_offset_m: [-0.15, 0.15]
kp_scale: [0.9, 1.1]
kd_scale: [0.9, 1.1]
action_latency_steps: [0, 2]
push_interval_s: 15.0
push_velocity_m_s: 1.0
