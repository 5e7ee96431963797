# evaluate checkpoint=outputs/<run>/model_199.pt
defaults:
  - evaluate_schema
  - _self_
hydra:
  run:
    dir: outputs/eval/${now:%Y-%m-%d_%H-%M-%S}
  output_subdir: null
  job:
    chdir: false
