# Random discrete blocks / obstacles (box geoms).
kind: grid
num_rows: 10
num_cols: 4
tile_size_m: 8.0
border_m: 4.0
horizontal_scale_m: 0.1
box_resolution_m: 0.05
spawn_patch_m: 1.0
proportions: {discrete_blocks: 1.0}
params:
  discrete_blocks: {num_blocks: 20, block_size_min_m: 0.4, block_size_max_m: 1.5, block_height_min_m: 0.05, block_height_max_m: 0.2}
seed: 0
curriculum: true
difficulty_range: [0.0, 1.0]
hfield_base_m: 1.0
max_memory_gb: 2.0
