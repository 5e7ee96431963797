# @package _global_
# Issue #30's harder ground: the rough teacher's recipe (teacher_rough.yaml: mirror augmentation, 3 epochs) with
# gaps and stepping stones in its curriculum and 110 minutes, the issue's limit. Its table: benchmarks/hard_table.sh
# (16 / 20 cm stairs, 25 cm blocks, 30 cm gaps, stepping stones at difficulty 0.5), and teacher_table.sh for the
# 12 cm rows it must keep.
#   train +experiment=teacher_rough_hard
#   bash benchmarks/hard_table.sh <run>/model_<last>.pt <out>
# The baseline it must beat (the 90-minute teacher's three runs, which never saw a gap) is in docs/benchmarks.md
# sections 32 and 33; its first run (section 34, seed 0, on stepping stones since fixed, gaps from 5 cm) met the 16
# and 20 cm stairs-up rows but not the descent, 25 cm blocks, gaps or stones; with this file as it is (section 35,
# seed 0) all three stairs rows were met, 25 cm blocks got worse, and robots halt at gaps and stones. Pits that
# deepen with the row (gaps and stones depth_start_fraction=0.05) and a solid first stones row made every row but
# the 12 cm climb, fractal and pushes worse (section 38: robots walk into 1 m pits), so they are not in this file.
# Nor are section 41's levers (400-iteration fine-tunes): curriculum.demote_on_fall_only=[gaps,stepping_stones],
# the feet_below_platform penalty, a tighter velocity kernel; none crossed a 20 cm pit.
defaults:
  - teacher_rough
terrain:
  proportions:   # teacher_rough's stairs-and-blocks weighting, a fifth of it given to the two new types
    pyramid_stairs: 0.2
    pyramid_stairs_inverted: 0.2
    discrete_blocks: 0.3
    gaps: 0.1   # 0-50 cm pits between 1 m rings (params below), 30 cm at difficulty 0.6
    stepping_stones: 0.1   # defaults: 80-25 cm stones, 5-30 cm apart, tops +-5 cm at difficulty 1
    fractal: 0.05
    pyramid_slope: 0.05
  params:
    # the curriculum's first gaps row is solid ground (legged_gym's gaps also grow from 0 m); with the default 5 cm
    # the first rows were 1 m deep slots that take a foot and that the star scan rarely sees, and the gaps columns'
    # level never passed 0.6 (section 34's run, which had the default)
    gaps: {gap_min_m: 0.0}
max_iterations: 100000   # by the clock: 110 minutes, issue #30's limit (its runs in sections 34-41)
max_time_min: 110.0
hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_teacher_rough_hard_${robot.name}
