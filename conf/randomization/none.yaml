# No domain randomization (the default flat-ground recipe).
name: none
friction: null
motor_strength: null
added_base_mass_kg: null
com_offset_m: null
kp_scale: null
kd_scale: null
action_latency_steps: null
push_interval_s: null
