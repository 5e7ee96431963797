# @package _global_
# Seed 001 section 4.2's second observation variant: the orientation quaternion replaced by body roll and pitch
# (s in R^57), and r_orientation replaced by eq. (4), -alpha |v_y^2| - alpha |omega_z^2| with alpha = 0.2 (the
# seed's best); all else as conf/experiment/seed001.yaml. The seed: two steps, then a quick forward pitch.
#   train +experiment=seed001_roll_pitch seed=0
defaults:
  - seed001
  - override /task: velocity_seed001_roll_pitch
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_seed001_roll_pitch_${robot.name}
