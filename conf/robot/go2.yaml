# Unitree-Go2-class quadruped (robots/go2/go2.xml). Leg order FR, FL, RR, RL.
name: go2
mjcf: go2/go2.xml
base_body: trunk
foot_bodies: [FR_foot, FL_foot, RR_foot, RL_foot]
thigh_bodies: [FR_thigh, FL_thigh, RR_thigh, RL_thigh]
calf_bodies: [FR_calf, FL_calf, RR_calf, RL_calf]
joint_names: [FR_hip_joint, FR_thigh_joint, FR_calf_joint,
              FL_hip_joint, FL_thigh_joint, FL_calf_joint,
              RR_hip_joint, RR_thigh_joint, RR_calf_joint,
              RL_hip_joint, RL_thigh_joint, RL_calf_joint]
# homing pose (rad): Go1's stance (legged_gym's A1 stance) on the same 0.213 m legs
default_joint_pos:
  "F._thigh_joint": 0.8
  "R._thigh_joint": 1.0
  ".._calf_joint": -1.5
  ".R_hip_joint": -0.1
  ".L_hip_joint": 0.1
kp: {".*": 41.0}   # Go1's 35, 0.5 scaled by the mass ratio 15.0 / 12.7 kg
kd: {".*": 0.6}
action_scale: 0.25
nominal_base_height_m: 0.28   # measured standing height under zero action (tests/test_robots.py)
init_base_height_m: 0.34
termination_contact_bodies: [trunk, FR_hip, FL_hip, RR_hip, RL_hip]
penalized_contact_bodies: [FR_thigh, FL_thigh, RR_thigh, RL_thigh, FR_calf, FL_calf, RR_calf, RL_calf]
foot_radius_m: 0.022
