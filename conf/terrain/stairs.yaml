# Stairs up and down (box geoms, vertical risers).
kind: grid
num_rows: 10
num_cols: 6
tile_size_m: 8.0
border_m: 4.0
horizontal_scale_m: 0.1
box_resolution_m: 0.05
spawn_patch_m: 1.0
proportions: {pyramid_stairs: 0.5, pyramid_stairs_inverted: 0.5}
params:
  pyramid_stairs: {step_height_min_m: 0.05, step_height_max_m: 0.23, step_width_m: 0.3, platform_size_m: 1.5}
  pyramid_stairs_inverted: {step_height_min_m: 0.05, step_height_max_m: 0.23, step_width_m: 0.3, platform_size_m: 1.5}
seed: 0
curriculum: true
difficulty_range: [0.0, 1.0]
hfield_base_m: 1.0
max_memory_gb: 2.0
