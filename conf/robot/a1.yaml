# Unitree-A1-class quadruped (robots/a1/a1.xml), seed 001's robot. Leg order FR, FL, RR, RL.
name: a1
mjcf: a1/a1.xml
base_body: trunk
foot_bodies: [FR_foot, FL_foot, RR_foot, RL_foot]
thigh_bodies: [FR_thigh, FL_thigh, RR_thigh, RL_thigh]
calf_bodies: [FR_calf, FL_calf, RR_calf, RL_calf]
joint_names: [FR_hip_joint, FR_thigh_joint, FR_calf_joint,
              FL_hip_joint, FL_thigh_joint, FL_calf_joint,
              RR_hip_joint, RR_thigh_joint, RR_calf_joint,
              RL_hip_joint, RL_thigh_joint, RL_calf_joint]
# homing pose (rad): legged_gym's A1 stance
default_joint_pos:
  "F._thigh_joint": 0.8
  "R._thigh_joint": 1.0
  ".._calf_joint": -1.5
  ".R_hip_joint": -0.1
  ".L_hip_joint": 0.1
kp: {".*": 20.0}   # legged_gym's A1 gains
kd: {".*": 0.5}
action_scale: 0.25
nominal_base_height_m: 0.25   # measured standing height under zero action (tests/test_robots.py)
init_base_height_m: 0.33
termination_contact_bodies: [trunk, FR_hip, FL_hip, RR_hip, RL_hip]
penalized_contact_bodies: [FR_thigh, FL_thigh, RR_thigh, RL_thigh, FR_calf, FL_calf, RR_calf, RL_calf]
foot_radius_m: 0.02
foot_box_m:   # task-space actions: seed 001 section 3.1's A1 box, leg frame (origin at the thigh joint)
  x: [-0.2, 0.2]
  y: [-0.05, 0.05]
  z: [-0.33, -0.15]
