"""Terrain build benchmark: 10 x 20 grid of 8 m tiles (spec: < 10 s).

    .venv/bin/python benchmarks/bench_terrain_build.py [--rows 10 --cols 20 --repeat 3]
"""

import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import numpy as np  # noqa: E402

from terrains import TerrainConfig, TerrainGrid  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rows", type=int, default=10)
    ap.add_argument("--cols", type=int, default=20)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--config", default=None, help="optional YAML (overrides rows/cols)")
    a = ap.parse_args()
    cfg = (TerrainConfig.from_yaml(a.config) if a.config
           else TerrainConfig(num_rows=a.rows, num_cols=a.cols, tile_size_m=8.0))
    times = []
    for _ in range(a.repeat):
        t = time.perf_counter()
        grid = TerrainGrid(cfg)
        times.append(time.perf_counter() - t)
    print(f"grid {cfg.num_rows}x{cfg.num_cols} tiles of {cfg.tile_size_m} m, hs={cfg.horizontal_scale_m} m: "
          f"build best {min(times):.3f} s, mean {np.mean(times):.3f} s")
    print(f"heightfield {grid.heightmap.shape[0]}x{grid.heightmap.shape[1]} vertices, "
          f"{len(grid.boxes)} boxes, {grid.num_geoms} geoms")

    import mujoco

    t = time.perf_counter()
    spec = mujoco.MjSpec()
    grid.add_to_spec(spec)
    model = spec.compile()
    print(f"add_to_spec + compile: {time.perf_counter() - t:.3f} s (ngeom={model.ngeom})")

    rng = np.random.default_rng(0)
    n_env, n_pts = 4096, 200
    base = rng.uniform([0, 0], [cfg.num_rows * cfg.tile_size_m, cfg.num_cols * cfg.tile_size_m], (n_env, 2))
    gx, gy = np.meshgrid(np.linspace(-0.8, 0.8, 20), np.linspace(-0.5, 0.5, 10))
    x = base[:, :1] + gx.ravel()[None]
    y = base[:, 1:] + gy.ravel()[None]
    grid.height_at(x, y)
    t = time.perf_counter()
    for _ in range(5):
        grid.height_at(x, y)
    dt = (time.perf_counter() - t) / 5
    print(f"height_at: {n_env} envs x {n_pts} points: {dt * 1e3:.1f} ms ({dt / n_env * 1e6:.1f} us/env)")
    t = time.perf_counter()
    mesh = grid.to_trimesh()
    print(f"to_trimesh: {time.perf_counter() - t:.3f} s ({len(mesh.faces)} faces)")


if __name__ == "__main__":
    main()
