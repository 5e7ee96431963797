# Flat infinite plane (no heightfield). Origins still form a num_rows x num_cols grid of tile centres.
kind: plane
num_rows: 10
num_cols: 20
tile_size_m: 8.0
border_m: 4.0
horizontal_scale_m: 0.1
box_resolution_m: 0.05
spawn_patch_m: 1.0
proportions: {flat: 1.0}
params: {}
seed: 0
curriculum: true
difficulty_range: [0.0, 1.0]
hfield_base_m: 1.0
max_memory_gb: 2.0
