# Seed 003's task (conf/task/hexapod_seed003.yaml) with R2 read as its one sentence reads, "rotation of the body
# against the Z-axis": |yaw rate| x dt, radians turned per step (the reading docs/benchmarks.md section 22 ran,
# there with |omega tau| for R3: task.rewards.r3_energy.func=mechanical_power).
#   train +experiment=hexapod_seed003 task=hexapod_seed003_yaw_rate
defaults:
  - hexapod_seed003
  - _self_
name: hexapod_seed003_yaw_rate
rewards:
  r2_rotation: {func: yaw_rotation}
