# RMA's dynamics widened (issue #62 item 5): the ranges the issue names, so that knowing them (phase 1's z) can
# pay: a payload of 0-8 kg on the base (seed 004 section 6.2's payload term: a mass with its inertia at a point of
# the base), friction 0.2-1.5, motor strength 0.6-1.2, action latency 0-20 ms (0-4 substeps of 5 ms at sim=200hz)
# and joint friction loss 0-0.5 N m (the Go1's MJCF: 0.1). What phase 1's encoder reads: randomized_params,
# payload_params and model_params (conf/experiment/rma_wide.yaml).
name: rma_wide
friction: [0.2, 1.5]
motor_strength: [0.6, 1.2]
payload_mass_kg: [0.0, 8.0]   # Go1 (12 kg base): scale it for another robot
com_offset_m: [-0.02, 0.02]
kp_scale: [0.9, 1.1]
kd_scale: [0.9, 1.1]
action_latency_steps: [0, 4]  # physics substeps: at sim=200hz, 0-20 ms
joint_friction_loss_Nm: [0.0, 0.5]
push_interval_s: 15.0
push_velocity_m_s: 1.0
