# evaluate checkpoint=outputs/<run>/model_199.pt
defaults:
  - evaluate_schema
  - override hydra/job_logging: locomotion
  - _self_
hydra:
  run:
    dir: outputs/eval/${now:%Y-%m-%d_%H-%M-%S}
  output_subdir: null
  job:
    name: evaluate  # the log file: <run dir>/evaluate.log, moved to eval_<scenario>.log beside the results
    chdir: false
