# replay checkpoint=outputs/<run>/model_199.pt [terrain=stairs] [video=true] [command=[0.5,0,0]]
defaults:
  - replay_schema
  - terrain: null
  - override hydra/job_logging: locomotion
  - _self_
hydra:
  run:
    dir: outputs/replay/${now:%Y-%m-%d_%H-%M-%S}
  output_subdir: null
  job:
    name: replay  # the log file: <run dir>/replay.log, moved to replay_<terrain>_<time>.log beside the recordings
    chdir: false
