# Physics at 100 Hz (10 ms x 2 substeps under the 50 Hz policy): the default on flat ground. Collection runs
# 1.3-1.8x faster than at 200 Hz, and flat-ground policies move between the two rates unchanged (docs/benchmarks.md
# section 26: every shipped flat policy within 0.003 m/s in sim2sim). Stairs are not the same at 10 ms: the shipped
# teacher climbs 12 cm stairs in 66 % of sim2sim episodes at 100 Hz against 100 % at 200 Hz, so rough-terrain
# experiments name sim=200hz.
timestep_s: 0.01
decimation: 2
backend: mujoco_batch   # or warp: MuJoCo Warp on sim.warp_device (pip install -e .[warp]; docs/architecture.md)
