"""A run's files: checkpoints, finding runs, policies loaded and exported, trackers, plots, rollout recordings."""
