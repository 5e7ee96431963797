"""Curriculum terrain grid: assembles tiles, answers height/normal queries,
writes itself into a MuJoCo ``MjSpec`` and exports meshes.

World layout (``kind="grid"``): tile (row r, col c) covers
``x in [r*L, (r+1)*L]``, ``y in [c*L, (c+1)*L]`` (rows = difficulty levels along
world x, columns = terrain types along world y); a flat border of ``border_m``
surrounds the grid, so the heightfield spans ``[-border, R*L+border] x
[-border, C*L+border]``. ``heightmap[iy, ix]`` is the vertex at
``(x0 + ix*hs, y0 + iy*hs)`` -- the same (row = y, col = x) order as a MuJoCo
hfield's data.

Long: TerrainGrid keeps its build, its exact height query and its MuJoCo/mesh writers together: they
share one layout (tile origins, heightmap indexing, box raster), and splitting them would split that.
"""

from __future__ import annotations

import numpy as np

from terrains.config import TerrainConfig
from terrains.types import TileGeometry, resolve_params, terrain_type


def allocate_columns(proportions: dict[str, float], num_cols: int) -> list[str]:
    """Type name per column, proportional (largest-remainder), in dict order; a 0 proportion gets none."""
    names = [n for n, p in proportions.items() if float(p) > 0]
    p = np.array([float(proportions[n]) for n in names])
    p = p / p.sum()
    exact = p * num_cols
    counts = np.floor(exact).astype(int)
    rem = num_cols - counts.sum()
    order = np.argsort(-(exact - counts), kind="stable")
    counts[order[:rem]] += 1
    return [n for n, k in zip(names, counts, strict=True) for _ in range(k)]


class TerrainGrid:
    """A built terrain. Construct with ``TerrainGrid(cfg)`` (validates first)."""

    def __init__(self, cfg: TerrainConfig):
        cfg.validate()
        self.cfg = cfg
        self.kind = cfg.kind
        R, C, L = cfg.num_rows, cfg.num_cols, float(cfg.tile_size_m)
        self.num_rows, self.num_cols, self.tile_size_m = R, C, L
        self.border_m = float(cfg.border_m)
        self.horizontal_scale_m = float(cfg.horizontal_scale_m)
        self.box_resolution_m = float(cfg.box_resolution_m)
        self.x0 = self.y0 = -self.border_m
        self.size_m = np.array([R * L + 2 * self.border_m, C * L + 2 * self.border_m])

        lo, hi = (float(v) for v in cfg.difficulty_range)
        if cfg.curriculum:
            self.levels = np.linspace(lo, hi, R) if R > 1 else np.array([hi])
            self.difficulties = np.repeat(self.levels[:, None], C, axis=1)
        else:
            rng = np.random.default_rng([cfg.seed, 0xD1FF])
            self.difficulties = rng.uniform(lo, hi, size=(R, C))
            self.levels = self.difficulties.mean(axis=1)

        centres = np.stack(
            np.meshgrid((np.arange(R) + 0.5) * L, (np.arange(C) + 0.5) * L, indexing="ij"), axis=-1
        )  # (R, C, 2)

        if self.kind == "plane":
            self.tile_types = ["flat"] * C
            self.heightmap = None
            self.boxes = np.zeros((0, 6))
            self.box_top = None
            self.origins_w = np.concatenate([centres, np.zeros((R, C, 1))], axis=-1)
            return

        self.tile_types = allocate_columns(cfg.proportions, C)
        n = cfg.cells_per_tile
        b = cfg.border_cells
        nx, ny = R * n + 2 * b, C * n + 2 * b  # cells
        self.nx, self.ny = nx, ny
        hm = np.zeros((ny + 1, nx + 1))
        all_boxes = []
        params_by_type = {t: resolve_params(t, cfg.params.get(t), cfg) for t in set(self.tile_types)}
        for r in range(R):
            for c in range(C):
                t = self.tile_types[c]
                rng = np.random.default_rng([cfg.seed, r, c])
                geo: TileGeometry = terrain_type(t).fn(float(self.difficulties[r, c]), rng, params_by_type[t])
                if geo.heightmap.shape != (n + 1, n + 1):
                    raise ValueError(
                        f"terrain type {t!r} returned heightmap {geo.heightmap.shape}, expected {(n + 1, n + 1)}"
                    )
                ix0, iy0 = b + r * n, b + c * n
                hm[iy0 : iy0 + n + 1, ix0 : ix0 + n + 1] = geo.heightmap
                if len(geo.boxes):
                    bx = np.array(geo.boxes, dtype=float).copy()
                    bx[:, 0] += r * L
                    bx[:, 1] += c * L
                    all_boxes.append(bx)
        self.heightmap = hm
        self._hm_flat = hm.ravel()
        self.boxes = np.concatenate(all_boxes) if all_boxes else np.zeros((0, 6))
        self._build_box_raster()
        z = self.height_at(centres[..., 0], centres[..., 1])
        self.origins_w = np.concatenate([centres, z[..., None]], axis=-1)

    # ------------------------------------------------------------ internals
    def _build_box_raster(self):
        """Box tops rasterised on the box_resolution grid (box edges lie on it)."""
        res = self.box_resolution_m
        nbx = int(round(self.size_m[0] / res))
        nby = int(round(self.size_m[1] / res))
        top = np.full((nby, nbx), -np.inf, dtype=np.float32)
        if len(self.boxes):
            bx = self.boxes
            i0 = np.round((bx[:, 0] - bx[:, 3] - self.x0) / res).astype(int)
            i1 = np.round((bx[:, 0] + bx[:, 3] - self.x0) / res).astype(int)
            j0 = np.round((bx[:, 1] - bx[:, 4] - self.y0) / res).astype(int)
            j1 = np.round((bx[:, 1] + bx[:, 4] - self.y0) / res).astype(int)
            zt = (bx[:, 2] + bx[:, 5]).astype(np.float32)
            for a0, a1, c0, c1, z in zip(i0, i1, j0, j1, zt, strict=True):
                view = top[c0:c1, a0:a1]
                np.maximum(view, z, out=view)
        self.box_top = top
        self._box_flat = top.ravel()
        self._nbx, self._nby = nbx, nby

    def _hf_locate(self, x, y):
        """Cell of each point; returns (s, t, z00, zm, z11, lower) where the surface
        is z00 + s*(zm - z00) + t*(z11 - zm) (s = max(u,v), t = min(u,v))."""
        inv = 1.0 / self.horizontal_scale_m
        fx = np.clip((x - self.x0) * inv, 0.0, self.nx * (1 - 1e-12))
        fy = np.clip((y - self.y0) * inv, 0.0, self.ny * (1 - 1e-12))
        ix = fx.astype(np.intp)
        iy = fy.astype(np.intp)
        u = fx - ix
        v = fy - iy
        w = self.nx + 1
        k = iy * w
        k += ix
        lower = u >= v  # triangle (00, 10, 11), else (00, 01, 11)
        flat = self._hm_flat
        z00 = flat[k]
        z11 = flat[k + (w + 1)]
        zm = flat[k + np.where(lower, 1, w)]
        s = np.maximum(u, v)
        t = np.minimum(u, v)
        return s, t, z00, zm, z11, lower

    def _box_lookup(self, x, y):
        inv = 1.0 / self.box_resolution_m
        bx = np.clip((x - self.x0) * inv, 0.0, self._nbx - 1).astype(np.intp)
        by = np.clip((y - self.y0) * inv, 0.0, self._nby - 1).astype(np.intp)
        by *= self._nbx
        by += bx
        return self._box_flat[by]

    # -------------------------------------------------------------- queries
    def hfield_height_at(self, x_w, y_w) -> np.ndarray:
        """Heightfield surface only, triangulated like MuJoCo: each cell is split
        along the diagonal from vertex (ix, iy) to (ix+1, iy+1)."""
        x, y = np.broadcast_arrays(np.asarray(x_w, float), np.asarray(y_w, float))
        if self.heightmap is None:
            return np.zeros(x.shape)
        s, t, z00, zm, z11, _ = self._hf_locate(x, y)
        z = zm - z00
        z *= s
        z += z00
        z11 -= zm
        z11 *= t
        z += z11
        return z

    def height_at(self, x_w, y_w) -> np.ndarray:
        """True surface height: max(heightfield triangle surface, covering box tops).

        Vectorised over any broadcastable shapes; points outside are clamped to the edge.
        """
        x, y = np.broadcast_arrays(np.asarray(x_w, float), np.asarray(y_w, float))
        if self.heightmap is None:
            return np.zeros(x.shape)
        z = self.hfield_height_at(x, y)
        if len(self.boxes):
            z = np.maximum(z, self._box_lookup(x, y))
        return z

    def normal_at(self, x_w, y_w) -> np.ndarray:
        """Unit surface normals, shape (..., 3). Box tops give +z."""
        x, y = np.broadcast_arrays(np.asarray(x_w, float), np.asarray(y_w, float))
        out = np.zeros(x.shape + (3,))
        if self.heightmap is None:
            out[..., 2] = 1.0
            return out
        hs = self.horizontal_scale_m
        s, t, z00, zm, z11, lower = self._hf_locate(x, y)
        # gradient along the triangle's legs: (00 -> m) is x for lower, y for upper
        g_leg1 = (zm - z00) / hs
        g_leg2 = (z11 - zm) / hs
        gx = np.where(lower, g_leg1, g_leg2)
        gy = np.where(lower, g_leg2, g_leg1)
        if len(self.boxes):
            zh = z00 + s * (zm - z00) + t * (z11 - zm)
            on_box = self._box_lookup(x, y) >= zh
            gx = np.where(on_box, 0.0, gx)
            gy = np.where(on_box, 0.0, gy)
        out[..., 0] = -gx
        out[..., 1] = -gy
        out[..., 2] = 1.0
        out /= np.linalg.norm(out, axis=-1, keepdims=True)
        return out

    @property
    def height_range(self) -> tuple[float, float]:
        if self.heightmap is None:
            return 0.0, 0.0
        lo, hi = float(self.heightmap.min()), float(self.heightmap.max())
        if len(self.boxes):
            hi = max(hi, float((self.boxes[:, 2] + self.boxes[:, 5]).max()))
            lo = min(lo, float((self.boxes[:, 2] - self.boxes[:, 5]).min()))
        return lo, hi

    def sample_grid(self, resolution_m: float | None = None):
        """(x, y, z) of the true surface sampled on a regular grid (for previews)."""
        res = resolution_m or self.horizontal_scale_m
        xs = self.x0 + (np.arange(int(round(self.size_m[0] / res))) + 0.5) * res
        ys = self.y0 + (np.arange(int(round(self.size_m[1] / res))) + 0.5) * res
        X, Y = np.meshgrid(xs, ys)
        return X, Y, self.height_at(X, Y)

    # ---------------------------------------------------------------- mujoco
    def add_to_spec(
        self,
        spec,
        *,
        contype: int = 1,
        conaffinity: int = 1,
        friction=None,
        name_prefix: str = "terrain",
        rgba=(0.45, 0.47, 0.5, 1.0),
        box_rgba=(0.55, 0.5, 0.45, 1.0),
        group: int = 0,
    ) -> dict:
        """Add the terrain to ``spec.worldbody``. Returns ``{"hfield": name|None,
        "geoms": [names]}``. ``friction`` None keeps MuJoCo's default."""
        import mujoco

        wb = spec.worldbody
        names = []

        def common(g):
            g.contype = contype
            g.conaffinity = conaffinity
            g.group = group
            if friction is not None:
                g.friction = np.asarray(friction, float)

        if self.heightmap is None:
            g = wb.add_geom(
                name=f"{name_prefix}_plane", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0.0, 0.0, 0.05], rgba=list(rgba)
            )
            common(g)
            return {"hfield": None, "geoms": [g.name]}

        hm = self.heightmap
        zmin, zmax = float(hm.min()), float(hm.max())
        zr = zmax - zmin
        data = (hm - zmin) / zr if zr > 1e-9 else np.zeros_like(hm)
        hname = f"{name_prefix}_hfield"
        spec.add_hfield(
            name=hname,
            nrow=hm.shape[0],
            ncol=hm.shape[1],
            size=[self.size_m[0] / 2, self.size_m[1] / 2, max(zr, 1e-6), float(self.cfg.hfield_base_m)],
            userdata=data.ravel().tolist(),
        )
        g = wb.add_geom(
            name=f"{name_prefix}_hfield_geom",
            type=mujoco.mjtGeom.mjGEOM_HFIELD,
            hfieldname=hname,
            pos=[self.x0 + self.size_m[0] / 2, self.y0 + self.size_m[1] / 2, zmin],
            rgba=list(rgba),
        )
        common(g)
        names.append(g.name)
        for i, bx in enumerate(self.boxes):
            g = wb.add_geom(
                name=f"{name_prefix}_box{i}",
                type=mujoco.mjtGeom.mjGEOM_BOX,
                pos=bx[:3].tolist(),
                size=bx[3:].tolist(),
                rgba=list(box_rgba),
            )
            common(g)
            names.append(g.name)
        return {"hfield": hname, "geoms": names}

    @property
    def num_geoms(self) -> int:
        return 1 + len(self.boxes)

    # ----------------------------------------------------------------- mesh
    def to_trimesh(self):
        """trimesh.Trimesh of the exact surface: heightfield triangles (MuJoCo's
        diagonal) + closed box meshes."""
        import trimesh

        if self.heightmap is None:
            sx, sy = self.size_m
            v = np.array(
                [
                    [self.x0, self.y0, 0],
                    [self.x0 + sx, self.y0, 0],
                    [self.x0 + sx, self.y0 + sy, 0],
                    [self.x0, self.y0 + sy, 0],
                ],
                float,
            )
            return trimesh.Trimesh(v, np.array([[0, 1, 2], [0, 2, 3]]), process=False)
        hs = self.horizontal_scale_m
        H, W = self.heightmap.shape
        X, Y = np.meshgrid(self.x0 + np.arange(W) * hs, self.y0 + np.arange(H) * hs)
        verts = [np.stack([X.ravel(), Y.ravel(), self.heightmap.ravel()], axis=1)]
        iy, ix = np.meshgrid(np.arange(H - 1), np.arange(W - 1), indexing="ij")
        v00 = (iy * W + ix).ravel()
        v10, v01, v11 = v00 + 1, v00 + W, v00 + W + 1
        faces = [np.concatenate([np.stack([v00, v10, v11], 1), np.stack([v00, v11, v01], 1)])]
        if len(self.boxes):
            corners = np.array([[x, y, z] for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)], float)
            # faces of a unit cube over the corner order above (outward, CCW)
            cube = np.array(
                [
                    [0, 2, 1],
                    [1, 2, 3],
                    [4, 5, 6],
                    [5, 7, 6],
                    [0, 1, 4],
                    [1, 5, 4],
                    [2, 6, 3],
                    [3, 6, 7],
                    [0, 4, 2],
                    [2, 4, 6],
                    [1, 3, 5],
                    [3, 7, 5],
                ]
            )
            bv = self.boxes[:, None, :3] + corners[None] * self.boxes[:, None, 3:]
            off = len(verts[0]) + 8 * np.arange(len(self.boxes))
            verts.append(bv.reshape(-1, 3))
            faces.append((cube[None] + off[:, None, None]).reshape(-1, 3))
        return trimesh.Trimesh(np.concatenate(verts), np.concatenate(faces), process=False)

    def export(self, path: str) -> str:
        """Write the terrain mesh; format from the extension (.obj, .stl, .glb, ...)."""
        self.to_trimesh().export(path)
        return path


def build_terrain(cfg: TerrainConfig) -> TerrainGrid:
    return TerrainGrid(cfg)


def ray_heights(model, data=None, *, x_w=None, y_w=None, z_start: float = 10.0, geomgroup=None):
    """Surface height seen by MuJoCo: cast rays straight down.

    Uses ``mujoco.batch.Batch(model, 1).ray`` when available (one C call for all
    rays; it runs mj_kinematics itself), else loops over ``mj_ray`` (then ``data``
    must have had ``mj_forward``/``mj_kinematics`` run). Returns (z, geomid); z is
    NaN where nothing was hit.
    """
    import mujoco

    shape = np.broadcast(np.asarray(x_w), np.asarray(y_w)).shape
    x, y = (np.broadcast_to(np.asarray(a, float), shape).ravel() for a in (x_w, y_w))
    try:
        import mujoco.batch as mjb
    except ImportError:  # pragma: no cover - older MuJoCo
        mjb = None
    if mjb is not None and geomgroup is None:
        pnt = np.stack([x, y, np.full_like(x, z_start)], axis=-1)[None]
        dist, gid = mjb.Batch(model, 1).ray(pnt, np.array([0.0, 0.0, -1.0]))
        dist = np.asarray(dist, float).reshape(-1)
        gid = np.asarray(gid).reshape(-1).astype(np.int32)
        z = np.where(dist >= 0, z_start - dist, np.nan)
        return z.reshape(shape), gid.reshape(shape)
    if data is None:
        data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, data)
    z = np.full(x.shape, np.nan)
    gid = np.full(x.shape, -1, dtype=np.int32)
    g = np.zeros(1, np.int32)
    vec = np.array([0.0, 0.0, -1.0])
    pnt = np.zeros(3)
    pnt[2] = z_start
    for i in range(x.size):
        pnt[0] = x[i]
        pnt[1] = y[i]
        d = mujoco.mj_ray(model, data, pnt, vec, geomgroup, 1, -1, g)
        if d >= 0:
            z[i] = z_start - d
            gid[i] = g[0]
    return z.reshape(shape), gid.reshape(shape)
