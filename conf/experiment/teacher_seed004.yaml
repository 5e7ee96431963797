# @package _global_
# Seed 004's teacher as written (section 4.1, Tables 4.1-4.3) on ANYmal C, its robot: the actor reads the
# privileged state and the heights through encoder MLPs, its proprioception directly, and acts through the
# CPG-modulated 16-dim action (conf/task/rough_teacher_seed004.yaml). All else is teacher_rough's (the rough
# grid, its terrain mix, randomization, PPO levers, 90 minutes), but for mirror augmentation (neither the CPG
# action nor the encoders have a mirror). It exports as an `encoders_mlp` policy (learn/io/export_encoders.py);
# its student: distill teacher=<this run's checkpoint> student_obs=seed004 (docs/teacher_student.md).
# Ours (teacher_rough) gives the privileged state to the critic only, and acts with 12 joint targets.
#   train +experiment=teacher_seed004 seed=0                               # seeds 0, 1, 2
#   train +experiment=teacher_rough robot=anymal_c seed=0                  # ours on the same robot
defaults:
  - teacher_rough
  - override /robot: anymal_c
  - override /task: rough_teacher_seed004
algo:
  symmetry: {enabled: false}
  actor_encoders:   # the seed gives no encoder sizes
    privileged: {latent_dim: 16, hidden_dims: [64, 32]}
    heights: {latent_dim: 32, hidden_dims: [128, 64]}
quick_check: false
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_teacher_seed004_${robot.name}
