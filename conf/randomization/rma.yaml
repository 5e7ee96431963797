# RMA's dynamics (issue #25): the teacher's randomization widened, what phase 1 encodes and phi must infer.
name: rma
friction: [0.2, 1.5]
motor_strength: [0.7, 1.3]
added_base_mass_kg: [-1.0, 3.0]   # Go1 (12 kg base): scale it for another robot
com_offset_m: [-0.02, 0.02]
kp_scale: [0.9, 1.1]
kd_scale: [0.9, 1.1]
action_latency_steps: null
push_interval_s: 15.0
push_velocity_m_s: 1.0
