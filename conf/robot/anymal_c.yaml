# ANYmal-C-class quadruped (robots/anymal_c/anymal_c.xml), seed 004's robot. Leg order LF, RF, LH, RH.
name: anymal_c
mjcf: anymal_c/anymal_c.xml
base_body: base
foot_bodies: [LF_FOOT, RF_FOOT, LH_FOOT, RH_FOOT]
thigh_bodies: [LF_THIGH, RF_THIGH, LH_THIGH, RH_THIGH]
calf_bodies: [LF_SHANK, RF_SHANK, LH_SHANK, RH_SHANK]
joint_names: [LF_HAA, LF_HFE, LF_KFE, RF_HAA, RF_HFE, RF_KFE, LH_HAA, LH_HFE, LH_KFE, RH_HAA, RH_HFE, RH_KFE]
default_joint_pos:   # legged_gym's anymal_c stance (X configuration)
  ".._HAA": 0.0
  ".F_HFE": 0.4
  ".H_HFE": -0.4
  ".F_KFE": -0.8
  ".H_KFE": 0.8
kp: {".*": 80.0}   # legged_gym's anymal_c PD gains
kd: {".*": 2.0}
action_scale: 0.5
nominal_base_height_m: 0.547   # measured standing height under zero action (tests/test_robots.py)
init_base_height_m: 0.62
termination_contact_bodies: [base, LF_HIP, RF_HIP, LH_HIP, RH_HIP]
penalized_contact_bodies: [LF_THIGH, RF_THIGH, LH_THIGH, RH_THIGH, LF_SHANK, RF_SHANK, LH_SHANK, RH_SHANK]
foot_radius_m: 0.03
