"""MuJoCo geoms and poses as rerun archetypes (shared by `replay` files and `play rerun=true` streams), and
RobotStream: one robot's MjData logged per control period (`play rerun=true`, `sim2sim rrd=`)."""

from __future__ import annotations

import mujoco
import numpy as np


def wxyz_to_xyzw(q):
    return [float(q[1]), float(q[2]), float(q[3]), float(q[0])]


PLANE_HALF_M = 20.0  # an infinite MuJoCo plane (size 0) is drawn as a square this wide each side (as replays)


def _plane_mesh(rr, size, color):
    hx, hy = (float(v) if v > 0 else PLANE_HALF_M for v in size[:2])
    return rr.Mesh3D(
        vertex_positions=[[-hx, -hy, 0], [hx, -hy, 0], [hx, hy, 0], [-hx, hy, 0]],
        triangle_indices=[[0, 1, 2], [0, 2, 3]],
        albedo_factor=color,
    )


def _hfield_mesh(rr, model, g: int):
    """The height field's surface in its geom's frame: rows along y, columns along x, z = data x size[2]."""
    h, color = int(model.geom_dataid[g]), (np.clip(model.geom_rgba[g], 0, 1) * 255).astype(np.uint8)
    nrow, ncol = int(model.hfield_nrow[h]), int(model.hfield_ncol[h])
    sx, sy, sz = model.hfield_size[h][:3]
    adr = model.hfield_adr[h]
    z = model.hfield_data[adr : adr + nrow * ncol].reshape(nrow, ncol) * sz
    x, y = np.meshgrid(np.linspace(-sx, sx, ncol), np.linspace(-sy, sy, nrow))
    r, c = np.meshgrid(np.arange(nrow - 1), np.arange(ncol - 1), indexing="ij")
    v00 = (r * ncol + c).ravel()
    v01, v10, v11 = v00 + 1, v00 + ncol, v00 + ncol + 1
    tris = np.concatenate([np.stack([v00, v01, v11], 1), np.stack([v00, v11, v10], 1)])
    return rr.Mesh3D(
        vertex_positions=np.stack([x.ravel(), y.ravel(), z.ravel()], 1), triangle_indices=tris, albedo_factor=color
    )


def geom_archetype(rr, model, g):
    t, size = model.geom_type[g], model.geom_size[g]
    color = (np.clip(model.geom_rgba[g], 0, 1) * 255).astype(np.uint8)
    if t == mujoco.mjtGeom.mjGEOM_PLANE:
        return _plane_mesh(rr, size, color)
    if t == mujoco.mjtGeom.mjGEOM_HFIELD:
        return _hfield_mesh(rr, model, g)
    if t == mujoco.mjtGeom.mjGEOM_BOX:
        return rr.Boxes3D(half_sizes=[size.tolist()], colors=[color], fill_mode="solid")
    if t == mujoco.mjtGeom.mjGEOM_SPHERE:
        return rr.Ellipsoids3D(half_sizes=[[size[0]] * 3], colors=[color], fill_mode="solid")
    if t in (mujoco.mjtGeom.mjGEOM_CAPSULE, mujoco.mjtGeom.mjGEOM_CYLINDER):
        # rerun capsules run along +z from the origin; MuJoCo's are centred on the geom frame
        return rr.Capsules3D(lengths=[2 * size[1]], radii=[size[0]], translations=[[0, 0, -size[1]]], colors=[color])
    if t == mujoco.mjtGeom.mjGEOM_ELLIPSOID:
        return rr.Ellipsoids3D(half_sizes=[size.tolist()], colors=[color], fill_mode="solid")
    if t == mujoco.mjtGeom.mjGEOM_MESH:
        m = model.geom_dataid[g]
        v0, nv = model.mesh_vertadr[m], model.mesh_vertnum[m]
        f0, nf = model.mesh_faceadr[m], model.mesh_facenum[m]
        return rr.Mesh3D(
            vertex_positions=model.mesh_vert[v0 : v0 + nv],
            triangle_indices=model.mesh_face[f0 : f0 + nf],
            albedo_factor=color,
        )
    return None


class RobotStream:
    """One robot's bodies (their geoms logged once, static), the ground (the world body's plane, height field
    and boxes: the world frame is their body frame) and its commanded and measured velocities."""

    def __init__(self, model, *, app_id: str, path: str | None = None):
        import rerun as rr

        self.rr, self.model = rr, model
        self.rec = rr.RecordingStream(app_id)
        if path is not None:
            self.rec.save(path)
        self.rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        self._log_geoms(0, "world/ground")
        self.bodies = [b for b in range(1, model.nbody) if model.body_geomnum[b]]
        for b in self.bodies:
            self._log_geoms(b, f"world/robot/body{b}")

    def _log_geoms(self, body: int, path: str) -> None:
        """The body's geoms under path/geom<g>, each at its pose in the body frame, static."""
        rr, m = self.rr, self.model
        for g in range(m.body_geomadr[body], m.body_geomadr[body] + m.body_geomnum[body]):
            arch = geom_archetype(rr, m, g)
            if arch is None:
                continue
            pose = rr.Transform3D(
                translation=m.geom_pos[g], quaternion=rr.Quaternion(xyzw=wxyz_to_xyzw(m.geom_quat[g]))
            )
            self.rec.log(f"{path}/geom{g}", pose, static=True)
            self.rec.log(f"{path}/geom{g}", arch, static=True)

    def serve(self) -> str:
        """A gRPC server and the web viewer (port 9090) for a live stream; returns the data URI."""
        uri = self.rec.serve_grpc()
        self.rr.serve_web_viewer(connect_to=uri, open_browser=False)
        return uri

    def log(self, data, time_s: float, *, command, lin_vel_b, ang_vel_b, goal_box=None) -> None:
        """goal_box: (centre, half size) of a goal policy's red box, or None."""
        rr, rec = self.rr, self.rec
        rec.set_time("sim_time", duration=time_s)
        if goal_box is not None:
            centre, half = goal_box
            rec.log("world/goal", rr.Boxes3D(centers=[centre], half_sizes=[[half] * 3], colors=[[220, 30, 30]]))
        for b in self.bodies:
            pose = rr.Transform3D(translation=data.xpos[b], quaternion=rr.Quaternion(xyzw=wxyz_to_xyzw(data.xquat[b])))
            rec.log(f"world/robot/body{b}", pose)
        for name, v in (
            ("vx_cmd", command[0]),
            ("vx", lin_vel_b[0]),
            ("vy_cmd", command[1]),
            ("vy", lin_vel_b[1]),
            ("yaw_rate_cmd", command[2]),
            ("yaw_rate", ang_vel_b[2]),
        ):
            rec.log(f"velocity/{name}", rr.Scalars(float(v)))

    def close(self) -> None:
        self.rec.flush()
