# 18-servo hexapod (robots/hexapod/hexapod.xml), sized like seed 003's robot. Legs L1-L3 (left, front to
# rear), R1-R3; each coxa (yaw), femur, tibia.
name: hexapod
mjcf: hexapod/hexapod.xml
base_body: body
foot_bodies: [L1_foot, L2_foot, L3_foot, R1_foot, R2_foot, R3_foot]
thigh_bodies: [L1_femur, L2_femur, L3_femur, R1_femur, R2_femur, R3_femur]
calf_bodies: [L1_tibia, L2_tibia, L3_tibia, R1_tibia, R2_tibia, R3_tibia]
joint_names: [L1_coxa_joint, L1_femur_joint, L1_tibia_joint, L2_coxa_joint, L2_femur_joint, L2_tibia_joint,
              L3_coxa_joint, L3_femur_joint, L3_tibia_joint, R1_coxa_joint, R1_femur_joint, R1_tibia_joint,
              R2_coxa_joint, R2_femur_joint, R2_tibia_joint, R3_coxa_joint, R3_femur_joint, R3_tibia_joint]
default_joint_pos:   # femur 20 deg up, tibia down: feet 0.14 m out from the coxa axes
  ".._coxa_joint": 0.0
  ".._femur_joint": -0.35
  ".._tibia_joint": 1.7
kp: {".*": 6.0}     # hobby-servo stiffness: 1.2 N m stall torque
kd: {".*": 0.08}
action_scale: 0.3
nominal_base_height_m: 0.086   # measured standing height under zero action (tests/test_robots.py)
init_base_height_m: 0.11
termination_contact_bodies: [body]
penalized_contact_bodies: [L1_femur, L2_femur, L3_femur, R1_femur, R2_femur, R3_femur, L1_tibia, L2_tibia, L3_tibia, R1_tibia, R2_tibia, R3_tibia]
foot_radius_m: 0.01
