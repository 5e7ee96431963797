# terrain                      # writes the default (rough) grid as .obj/.stl/.glb + PNG previews
# terrain terrain=stairs out_dir=docs/img/stairs
defaults:
  - terrain_export_schema
  - terrain: rough
  - _self_
hydra:
  run:
    dir: outputs/terrain/${now:%Y-%m-%d_%H-%M-%S}
  output_subdir: null
  job:
    chdir: false
