# Another model of the 18-servo hexapod (robots/hexapod/hexapod.xml) for `evaluate scenario=robustness
# model_variant=hexapod_model_variant`: go1_model_variant's change scaled to this robot's servos. Our MJCF's joints
# have damping 0, friction loss 0.005 N m, armature 0.002 kg m^2 (a Go1's: 0, 0.1, 0.01): here damping
# 0.05 N m s/rad and friction loss 0.015 N m (go1_model_variant's 1.0 and 0.3 times the friction-loss ratio
# 0.005 / 0.1), armature 2x, every link's mass and inertia within +-15 % and the 1 kg base +-0.15 kg. No pushes,
# nominal friction.
name: hexapod_model_variant
joint_damping_Nms_rad: [0.05, 0.05]
joint_friction_loss_Nm: [0.015, 0.015]
joint_armature_scale: [2.0, 2.0]
link_mass_scale: [0.85, 1.15]
link_inertia_scale: [0.85, 1.15]
added_base_mass_kg: [-0.15, 0.15]
