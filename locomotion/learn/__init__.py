"""Learning: rsl-rl runners and their configs (runner.py), policy export (export.py)."""
