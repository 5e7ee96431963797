# Logging of every app (`override hydra/job_logging: locomotion` in its config): plain lines on stdout, the
# same lines with time and level in <run dir>/<app>.log. `verbose=0` keeps warnings only, `verbose=2` adds debug.
version: 1
formatters:
  console:
    format: '%(message)s'
  file:
    format: '[%(asctime)s][%(levelname)s][%(name)s] %(message)s'
handlers:
  console:
    class: logging.StreamHandler
    formatter: console
    stream: ext://sys.stdout
  file:
    class: logging.FileHandler
    formatter: file
    filename: ${hydra.runtime.output_dir}/${hydra.job.name}.log
root:
  level: INFO
  handlers: [console, file]
disable_existing_loggers: false
