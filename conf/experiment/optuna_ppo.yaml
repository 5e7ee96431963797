# @package _global_
# Optuna over PPO settings and a reward weight, minimizing evaluate's lin-vel tracking error:
#   train -m +experiment=optuna_ppo hydra.sweeper.n_trials=20 hydra/launcher=joblib
defaults:
  - override /hydra/sweeper: optuna
evaluate_at_end: true
sweep_metric: lin_vel_error_m_s
hydra:
  sweeper:
    direction: minimize
    study_name: ppo_flat
    n_trials: 20
    n_jobs: 1
    sampler:
      seed: 0
    params:
      algo.ppo.learning_rate: tag(log, interval(1e-4, 3e-3))
      algo.ppo.entropy_coef: tag(log, interval(1e-3, 3e-2))
      algo.init_noise_std: interval(0.4, 1.0)
      task.rewards.feet_air_time.weight: interval(0.0, 1.0)
