"""Batched MuJoCo locomotion env, its terms and sensors, rsl-rl learning, and the Hydra apps."""
