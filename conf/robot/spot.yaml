# Boston-Dynamics-Spot-class quadruped (robots/spot/spot.xml), seed 004's robot. Leg order FR, FL, RR, RL.
name: spot
mjcf: spot/spot.xml
base_body: body
foot_bodies: [FR_foot, FL_foot, RR_foot, RL_foot]
thigh_bodies: [FR_upper_leg, FL_upper_leg, RR_upper_leg, RL_upper_leg]
calf_bodies: [FR_lower_leg, FL_lower_leg, RR_lower_leg, RL_lower_leg]
joint_names: [FR_hip_joint, FR_upper_leg_joint, FR_lower_leg_joint,
              FL_hip_joint, FL_upper_leg_joint, FL_lower_leg_joint,
              RR_hip_joint, RR_upper_leg_joint, RR_lower_leg_joint,
              RL_hip_joint, RL_upper_leg_joint, RL_lower_leg_joint]
default_joint_pos:   # a crouched Spot stance: feet under the hips
  ".._hip_joint": 0.0
  ".._upper_leg_joint": 0.8
  ".._lower_leg_joint": -1.6
kp: {".*": 200.0}   # lower gains let the hind legs fold under 33 kg (measured: 120 -> 12 deg nose-up, shank on the ground)
kd: {".*": 4.0}
action_scale: 0.25
nominal_base_height_m: 0.443   # measured standing height under zero action (tests/test_robots.py)
init_base_height_m: 0.50
termination_contact_bodies: [body, FR_hip, FL_hip, RR_hip, RL_hip]
penalized_contact_bodies: [FR_upper_leg, FL_upper_leg, RR_upper_leg, RL_upper_leg, FR_lower_leg, FL_lower_leg, RR_lower_leg, RL_lower_leg]
foot_radius_m: 0.03
