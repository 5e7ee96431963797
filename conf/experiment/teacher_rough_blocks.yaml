# @package _global_
# A variant of teacher_rough tried against falls on high blocks (docs/benchmarks.md section 9, sixth session):
# 40 % blocks up to 25 cm (20 cm is difficulty 0.75 here), fewer stairs, walking off the grid a time-out.
# Blocks up to 20 cm: 6.4 % falls (teacher_rough: 13.7 %; five evaluation seeds), but 12 cm stairs up within 10 s: 80 % (100 %).
#   train +experiment=teacher_rough_blocks
defaults:
  - teacher_rough
  - _self_
terrain:
  proportions:
    pyramid_stairs: 0.15
    pyramid_stairs_inverted: 0.2
    discrete_blocks: 0.4
    fractal: 0.1
    pyramid_slope: 0.05
    pyramid_slope_inverted: 0.05
    random_uniform: 0.05
  params:
    # rough.yaml: 20 cm; at 20 cm robots that pass the top level go to a random one, so few train at the frontier
    discrete_blocks: {block_height_max_m: 0.25}
task:
  terminations:
    out_of_terrain: {time_out: true}   # walking off the grid's edge is not a fall: not penalized, bootstrapped
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_teacher_rough_blocks_${robot.name}
