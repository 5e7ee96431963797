# Fractal-noise grid (seed001 sec. 4.4 preset: 2 octaves, 0.02 m, frequency 10, gain 0.25, lacunarity 2).
kind: grid
num_rows: 10
num_cols: 4
tile_size_m: 8.0
border_m: 4.0
horizontal_scale_m: 0.1
box_resolution_m: 0.05
spawn_patch_m: 1.0
proportions: {fractal: 1.0}
params:
  fractal: {preset: seed001}
seed: 0
curriculum: true
difficulty_range: [0.0, 1.0]
hfield_base_m: 1.0
max_memory_gb: 2.0
