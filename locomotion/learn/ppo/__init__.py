"""rsl-rl PPO: `train`'s schema and loop, the Runner every rsl-rl learner runs on, left-right symmetry, init_from."""
