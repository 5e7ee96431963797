# Another model of the Go1 (issue #62), for `evaluate scenario=robustness`: the joints of another description
# (damping 1 N m s/rad, friction loss 0.3 N m, armature 2x: 0.02 kg m^2; our MJCF: 0, 0.1, 0.01) and every link's
# mass and inertia within +-15 % (the base's mass too: +-1.8 kg of its 12). Edit it for your robot, or name
# another preset with `evaluate scenario=robustness model_variant=<name>`. No pushes, nominal friction.
name: go1_model_variant
joint_damping_Nms_rad: [1.0, 1.0]
joint_friction_loss_Nm: [0.3, 0.3]
joint_armature_scale: [2.0, 2.0]
link_mass_scale: [0.85, 1.15]
link_inertia_scale: [0.85, 1.15]
added_base_mass_kg: [-1.8, 1.8]
