# Seed 001 Table 2 as written (A1, drawn at every reset): friction [0.8, 1.0]; maximum motor torque
# [28.5, 33.5] N m (A1's limit is 33.5: a scale of [0.851, 1.0]); added base mass [-0.94, 0.94] kg (20 % of
# the base, at its centre of mass); centre of mass [-0.15, 0.15] m (each axis, as the table gives it).
# Nothing else: no latency, gains or pushes (conf/randomization/seed001.yaml adds seed 000's).
name: seed001_table2
friction: [0.8, 1.0]
motor_strength: [0.8507, 1.0]
added_base_mass_kg: [-0.94, 0.94]
com_offset_m: [-0.15, 0.15]
