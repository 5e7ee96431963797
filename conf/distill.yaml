# The DAgger student (seed 004 section 5): proprioception + noisy star heights in, the teacher's actions out,
# with a GRU belief encoder that reconstructs the privileged state and the clean heights.
#   distill teacher=outputs/<teacher run>/model_<it>.pt                  # 45 minutes (max_time_min's default)
#   distill teacher=... max_time_min=20    # 20 minutes: the students of the mirror preset's 3 teachers kept 12 cm
#                                          # stairs, fractal and pushes at 100 % and 0.92-0.98 of their teachers'
#                                          # blocks success (docs/benchmarks.md s. 31-33, nominal physics)
#   distill teacher=... student.recurrent=false                          # ablation: no recurrence
#   distill teacher=... algo.privileged_loss_coef=0 algo.heights_loss_coef=0   # ablation: no reconstruction
#   distill teacher=... noise_scale_start=0 noise_curriculum_iterations=1000000  # ablation: no training noise
#   distill teacher=<flat teacher, e.g. RMA phase 1> student_obs=proprio  # a blind student: no heights
# Robot, terrain, task (commands, rewards, terminations) and randomization come from the teacher's run.
defaults:
  - distill_schema
  - student_obs: rough   # what the student and the teacher read, what the decoder reconstructs (conf/student_obs)
  - override hydra/job_logging: locomotion
  - _self_

hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}_distill
  job:
    name: distill  # the log file: <run dir>/distill.log
    chdir: false
