"""Hydra entry points: train, evaluate, smoke (console scripts in pyproject.toml)."""
