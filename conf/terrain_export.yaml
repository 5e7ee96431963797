# terrain                      # writes the default (rough) grid as .obj/.stl/.glb + PNG previews
# terrain terrain=stairs out_dir=docs/img/stairs
defaults:
  - terrain_export_schema
  - terrain: rough
  - override hydra/job_logging: locomotion
  - _self_
hydra:
  run:
    dir: outputs/terrain/${now:%Y-%m-%d_%H-%M-%S}
  output_subdir: null
  job:
    name: terrain  # the log file: <run dir>/terrain.log
    chdir: false
