"""Learning: PPO on rsl-rl (ppo/), SAC on stable-baselines3 (sac/), DAgger students and RMA (distill/), and a
run's files: checkpoints, exported policies, trackers, plots, recordings (io/)."""
