# Mixed curriculum grid, legged_gym-like proportions (slopes / rough / stairs up+down / blocks).
kind: grid
num_rows: 10
num_cols: 20
tile_size_m: 8.0
border_m: 4.0
horizontal_scale_m: 0.1
box_resolution_m: 0.05
spawn_patch_m: 1.0
proportions:
  pyramid_slope: 0.1
  pyramid_slope_inverted: 0.05
  fractal: 0.1
  random_uniform: 0.1
  pyramid_stairs: 0.25
  pyramid_stairs_inverted: 0.2
  discrete_blocks: 0.2
params:
  fractal: {preset: seed001, amplitude_m: 0.05}
  random_uniform: {height_min_m: 0.02, height_max_m: 0.08, height_step_m: 0.005, cell_m: 0.2}
  pyramid_slope: {slope_min: 0.0, slope_max: 0.4, platform_size_m: 2.0}
  pyramid_slope_inverted: {slope_min: 0.0, slope_max: 0.4, platform_size_m: 2.0}
  pyramid_stairs: {step_height_min_m: 0.05, step_height_max_m: 0.23, step_width_m: 0.3, platform_size_m: 1.5}
  pyramid_stairs_inverted: {step_height_min_m: 0.05, step_height_max_m: 0.23, step_width_m: 0.3, platform_size_m: 1.5}
  discrete_blocks: {num_blocks: 20, block_size_min_m: 0.4, block_size_max_m: 1.5, block_height_min_m: 0.05, block_height_max_m: 0.2}
seed: 0
curriculum: true
difficulty_range: [0.0, 1.0]
hfield_base_m: 1.0
max_memory_gb: 2.0
