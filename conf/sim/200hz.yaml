# Physics at 200 Hz (5 ms x 4 substeps under the 50 Hz policy): legged_gym's rate, and what every experiment
# measured before docs/benchmarks.md section 26 ran at (`train sim=200hz` reproduces those).
timestep_s: 0.005
decimation: 4
backend: mujoco_batch   # or warp: MuJoCo Warp on sim.warp_device (pip install -e .[warp]; docs/architecture.md)
