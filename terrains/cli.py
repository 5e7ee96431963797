"""Terrain export / preview tools.

    python -m terrains.cli export --config conf/terrain/rough.yaml --out out/terrain
    python -m terrains.cli gallery --out docs/img/terrains

The core is :func:`export_terrain` (takes a ``TerrainConfig``) so a Hydra command
can call it directly.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from terrains.config import TerrainConfig
from terrains.grid import TerrainGrid
from terrains.types import TERRAIN_TYPES


def _surface(grid: TerrainGrid, max_px: int):
    res = max(grid.horizontal_scale_m / 2, float(max(grid.size_m)) / max_px)
    return grid.sample_grid(res)


def render_top(grid: TerrainGrid, path: str, *, max_px: int = 1200, title: str | None = None) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    X, Y, Z = _surface(grid, max_px)
    aspect = grid.size_m[1] / grid.size_m[0]
    fig, ax = plt.subplots(figsize=(6, max(3, min(12, 6 * aspect))), dpi=150)
    im = ax.imshow(
        Z.T,
        origin="lower",
        cmap="terrain",
        extent=(grid.y0, grid.y0 + grid.size_m[1], grid.x0, grid.x0 + grid.size_m[0]),
    )
    ax.set_xlabel("y [m]")
    ax.set_ylabel("x [m] (rows = difficulty)")
    fig.colorbar(im, ax=ax, label="height [m]", shrink=0.8)
    return _save(fig, ax, path, title=title)


def _save(fig, ax, path: str, *, title: str | None) -> str:
    import matplotlib.pyplot as plt

    if title:
        ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def render_3d(grid: TerrainGrid, path: str, *, max_px: int = 240, title: str | None = None) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LightSource

    X, Y, Z = _surface(grid, max_px)
    ls = LightSource(azdeg=315, altdeg=45)
    rgb = ls.shade(Z, cmap=plt.get_cmap("gist_earth"), vert_exag=1.0, blend_mode="soft")
    fig = plt.figure(figsize=(7, 5), dpi=150)
    ax = fig.add_subplot(projection="3d")
    ax.plot_surface(X, Y, Z, facecolors=rgb, rstride=1, cstride=1, linewidth=0, antialiased=False, shade=False)
    zr = max(float(np.ptp(Z)), 0.05)
    ax.set_box_aspect((grid.size_m[0], grid.size_m[1], max(zr, 0.1 * max(grid.size_m))))
    ax.view_init(elev=40, azim=-60)
    ax.set_axis_off()
    return _save(fig, ax, path, title=title)


def export_terrain(
    cfg: TerrainConfig, out_dir: str, *, name: str = "terrain", formats=("obj", "stl", "glb"), previews: bool = True
) -> dict[str, str]:
    """Build ``cfg`` and write ``<name>.{obj,stl,glb}`` plus ``<name>_top.png`` and
    ``<name>_3d.png`` into ``out_dir``. Returns {kind: path}."""
    grid = TerrainGrid(cfg)
    os.makedirs(out_dir, exist_ok=True)
    out = {}
    mesh = grid.to_trimesh()
    for ext in formats:
        p = os.path.join(out_dir, f"{name}.{ext}")
        mesh.export(p)
        out[ext] = p
    if previews:
        out["top_png"] = render_top(grid, os.path.join(out_dir, f"{name}_top.png"), title=name)
        out["3d_png"] = render_3d(grid, os.path.join(out_dir, f"{name}_3d.png"), title=name)
    return out


def gallery_config(type_name: str, difficulty: float = 0.7, seed: int = 0) -> TerrainConfig:
    return TerrainConfig(
        kind="grid",
        num_rows=1,
        num_cols=1,
        tile_size_m=8.0,
        border_m=0.5,
        proportions={type_name: 1.0},
        seed=seed,
        difficulty_range=[difficulty, difficulty],
    )


def make_gallery(out_dir: str, difficulty: float = 0.7) -> list[str]:
    """One shaded-3D PNG per registered type (one 8 m tile at ``difficulty``) plus
    a top-down overview of conf/terrain/rough.yaml-like mixed grid."""
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for t in sorted(TERRAIN_TYPES):
        grid = TerrainGrid(gallery_config(t, difficulty))
        paths.append(render_3d(grid, os.path.join(out_dir, f"{t}.png"), title=f"{t} (d={difficulty})"))
    types = {k: 1.0 for k in sorted(TERRAIN_TYPES) if k != "flat"}
    mixed = TerrainConfig(num_rows=5, num_cols=len(types), border_m=1.0, proportions=types)
    title = f"5 levels x {len(types)} types"
    paths.append(render_top(TerrainGrid(mixed), os.path.join(out_dir, "grid_top.png"), title=title))
    return paths


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m terrains.cli", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = ap.add_subparsers(dest="cmd", required=True)
    e = sub.add_parser("export", help="write mesh (.obj/.stl/.glb) + PNG previews")
    e.add_argument("--config", required=True, help="YAML with TerrainConfig fields")
    e.add_argument("--out", default="terrain_out")
    e.add_argument("--name", default=None)
    e.add_argument("--no-previews", action="store_true")
    g = sub.add_parser("gallery", help="one PNG per terrain type")
    g.add_argument("--out", default="docs/img/terrains")
    g.add_argument("--difficulty", type=float, default=0.7)
    a = ap.parse_args(argv)
    t0 = time.perf_counter()
    if a.cmd == "export":
        cfg = TerrainConfig.from_yaml(a.config)
        name = a.name or os.path.splitext(os.path.basename(a.config))[0]
        paths = export_terrain(cfg, a.out, name=name, previews=not a.no_previews)
    else:
        paths = make_gallery(a.out, a.difficulty)
    for p in paths.values() if isinstance(paths, dict) else paths:
        print(p)
    print(f"done in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
