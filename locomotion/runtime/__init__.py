"""The robot-side runtime, apart from the simulator: a fixed-rate control loop (loop.py) that reads a robot's
low-level state, builds the policy's observation and runs the exported ONNX policy (deploy/observations.py,
deploy/policy.py), and writes low-level commands through a safety layer (safety.py), behind one interface
(robot.py: Robot) with two implementations: MuJoCo in this process (robot.py) and a robot process over UDP
on 127.0.0.1 (robot_process.py, udp.py). Messages are fixed-size binary (messages.py). docs/runtime.md.

It imports numpy, mujoco, onnxruntime and the standard library only: no torch, Hydra, OmegaConf or training
code (tests/test_runtime.py runs it with those unimportable).
"""
