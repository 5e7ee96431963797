"""Policies outside the training env: an exported ONNX policy and its metadata (learn/io/export.py) run with
onnxruntime in plain MuJoCo (`sim2sim`), or live in a viewer with keyboard teleop (`play`).

Nothing here imports the training env, torch or rsl-rl (tests/test_deploy.py checks): the observations
are rebuilt from the metadata alone, the heights come from MuJoCo ray casts, so what runs here is what a
robot-side runtime would do (docs/deploy.md).
"""
