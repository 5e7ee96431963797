"""MuJoCo geoms and poses as rerun archetypes (shared by `replay` files and `play rerun=true` streams), and
RobotStream: one robot's MjData logged per control period (`play rerun=true`, `sim2sim rrd=`)."""

from __future__ import annotations

import mujoco
import numpy as np


def wxyz_to_xyzw(q):
    return [float(q[1]), float(q[2]), float(q[3]), float(q[0])]


def geom_archetype(rr, model, g):
    t, size = model.geom_type[g], model.geom_size[g]
    color = (np.clip(model.geom_rgba[g], 0, 1) * 255).astype(np.uint8)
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
    """One robot's bodies (their geoms logged once, static) and its commanded and measured velocities."""

    def __init__(self, model, *, app_id: str, path: str | None = None):
        import rerun as rr

        self.rr, self.model = rr, model
        self.rec = rr.RecordingStream(app_id)
        if path is not None:
            self.rec.save(path)
        self.rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        self.bodies = [b for b in range(1, model.nbody) if model.body_geomnum[b]]
        for b in self.bodies:
            for g in range(model.body_geomadr[b], model.body_geomadr[b] + model.body_geomnum[b]):
                arch = geom_archetype(rr, model, g)
                if arch is None:
                    continue
                path_g = f"world/robot/body{b}/geom{g}"
                pose = rr.Transform3D(
                    translation=model.geom_pos[g], quaternion=rr.Quaternion(xyzw=wxyz_to_xyzw(model.geom_quat[g]))
                )
                self.rec.log(path_g, pose, static=True)
                self.rec.log(path_g, arch, static=True)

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
