"""Rollout recording: a rerun .rrd (3-D scene + time series) and an MP4 from MuJoCo's offscreen renderer.

The recorder runs a policy on a LocomotionEnv and, per policy step, logs for K envs:
  world/terrain                       static mesh (the terrain package's trimesh export, or a ground quad)
  world/env{i}/{body}                 body poses (Transform3D, quaternion xyzw) on the `sim_time` timeline
  world/env{i}/{body}/geom{j}         static primitives/meshes in the body frame
  world/env{i}/contact_forces         foot ground-reaction forces as arrows
  world/env{i}/height_scan            the star-pattern samples around each foot, coloured by height
  plots/...                           env 0: commanded vs actual velocity, reward terms, joints, feet, torques
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import torch

FORCE_ARROW_M_PER_N = 0.002


def _wxyz_to_xyzw(q):
    return [float(q[1]), float(q[2]), float(q[3]), float(q[0])]


def _geom_archetype(rr, model, g):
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


class RerunRecorder:
    def __init__(self, env, path: str | Path, *, num_envs: int, app_id: str = "legged-locomotion"):
        import rerun as rr

        self.rr, self.env, self.k = rr, env, min(num_envs, env.num_envs)
        # rerun's __init__ raises below Python 3.11, so at pythonVersion 3.10 pyright sees none of its names
        self.rec = rr.RecordingStream(app_id)
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.rec.save(str(self.path))
        self.model = env.model
        self.data = mujoco.MjData(env.model)
        robot_bodies = [b for b in range(1, env.model.nbody)]
        self.bodies = [
            (b, mujoco.mj_id2name(env.model, mujoco.mjtObj.mjOBJ_BODY, b) or f"body{b}") for b in robot_bodies
        ]
        self.steps = 0
        from locomotion.sensors.height_scan import StarScanner

        self.scanner = StarScanner()
        self._log_static()

    def _log_static(self):
        rr, m = self.rr, self.model
        self.rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        if self.env.terrain is not None:
            mesh = self.env.terrain.to_trimesh()
            self.rec.log(
                "world/terrain",
                rr.Mesh3D(vertex_positions=mesh.vertices, triangle_indices=mesh.faces, albedo_factor=[150, 150, 140]),
                static=True,
            )
        else:
            s = 20.0
            self.rec.log(
                "world/terrain",
                rr.Mesh3D(
                    vertex_positions=[[-s, -s, 0], [s, -s, 0], [s, s, 0], [-s, s, 0]],
                    triangle_indices=[[0, 1, 2], [0, 2, 3]],
                    albedo_factor=[150, 150, 140],
                ),
                static=True,
            )
        for i in range(self.k):
            for b, name in self.bodies:
                for g in range(m.body_geomadr[b], m.body_geomadr[b] + m.body_geomnum[b]):
                    arch = _geom_archetype(rr, m, g)
                    if arch is None:
                        continue
                    path = f"world/env{i}/{name}/geom{g}"
                    self.rec.log(
                        path,
                        rr.Transform3D(
                            translation=m.geom_pos[g], quaternion=rr.Quaternion(xyzw=_wxyz_to_xyzw(m.geom_quat[g]))
                        ),
                        static=True,
                    )
                    self.rec.log(path, arch, static=True)

    def log_step(self):
        rr, env, rec = self.rr, self.env, self.rec
        rec.set_time("sim_time", duration=self.steps * env.step_dt)
        m, d = self.model, self.data
        s = env.state
        for i in range(self.k):
            d.qpos[:] = env.sim.qpos[i].numpy()
            mujoco.mj_kinematics(m, d)
            for b, name in self.bodies:
                rec.log(
                    f"world/env{i}/{name}",
                    rr.Transform3D(translation=d.xpos[b], quaternion=rr.Quaternion(xyzw=_wxyz_to_xyzw(d.xquat[b]))),
                )
            feet = d.xpos[env.info.foot_body_ids]
            foot_t = torch.as_tensor(feet, dtype=torch.float32)[None]
            quat_t = torch.as_tensor(
                d.qpos[env.info.base_qpos_adr + 3 : env.info.base_qpos_adr + 7], dtype=torch.float32
            )[None]
            xy = self.scanner.points_w(foot_t, quat_t)[0].reshape(-1, 2).numpy()
            z = env.terrain.height_at(xy[:, 0], xy[:, 1]) if env.terrain is not None else np.zeros(len(xy))
            rel = np.clip((z - feet[:, 2].repeat(self.scanner.points_per_foot) + 0.25) / 0.5, 0, 1)
            colors = np.stack([255 * rel, 80 + 0 * rel, 255 * (1 - rel)], 1).astype(np.uint8)
            rec.log(f"world/env{i}/height_scan", rr.Points3D(np.column_stack([xy, z]), colors=colors, radii=0.008))
            rec.log(
                f"world/env{i}/contact_forces",
                rr.Arrows3D(
                    origins=feet, vectors=s.foot_force_w[i].numpy() * FORCE_ARROW_M_PER_N, colors=[[230, 60, 60]]
                ),
            )
        cmd = env.command.vel[0]
        scalars = {
            "plots/velocity/vx_cmd": cmd[0],
            "plots/velocity/vx": s.base_lin_vel_b[0, 0],
            "plots/velocity/vy_cmd": cmd[1],
            "plots/velocity/vy": s.base_lin_vel_b[0, 1],
            "plots/velocity/yaw_rate_cmd": cmd[2],
            "plots/velocity/yaw_rate": s.base_ang_vel_b[0, 2],
        }
        total = 0.0
        for name, r in env.reward_manager.last_step.items():
            scalars[f"plots/reward/{name}"] = r[0]
            total += float(r[0])
        scalars["plots/reward/total"] = total
        for j, jn in enumerate(env.info.joint_names):
            scalars[f"plots/joint_pos/{jn}"] = s.joint_pos[0, j]
            scalars[f"plots/torque/{jn}"] = s.joint_torque[0, j]
        for leg in range(env.info.num_legs):
            scalars[f"plots/foot_height/leg{leg}"] = s.foot_pos_w[0, leg, 2]
        for path, v in scalars.items():
            rec.log(path, rr.Scalars([float(v)]))
        self.steps += 1

    def close(self):
        self.rec.flush()
        self.rec.disconnect()


class VideoRecorder:
    """MP4 of env 0 with a camera that tracks its base (MUJOCO_GL=egl for headless machines)."""

    def __init__(self, env, path: str | Path, *, width: int = 480, height: int = 320, fps: int | None = None):
        import imageio

        self.env, self.path = env, Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.model = env.sim.batch.get_model(0)
        self.data = mujoco.MjData(self.model)
        self.renderer = mujoco.Renderer(self.model, height, width)
        self.cam = mujoco.MjvCamera()
        self.cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.cam.distance, self.cam.elevation, self.cam.azimuth = 1.6, -20.0, 135.0
        self.fps = fps or int(round(1.0 / env.step_dt))
        self.writer = imageio.get_writer(str(self.path), fps=self.fps, codec="libx264", quality=7, macro_block_size=16)
        self.frames = 0

    def log_step(self):
        self.data.qpos[:] = self.env.sim.qpos[0].numpy()
        mujoco.mj_forward(self.model, self.data)
        self.cam.lookat[:] = self.data.qpos[:3]
        self.renderer.update_scene(self.data, self.cam)
        self.writer.append_data(self.renderer.render())
        self.frames += 1

    def close(self):
        self.writer.close()
        self.renderer.close()


def rollout(env, policy, duration_s: float, *, recorders, command=None) -> int:
    """Run policy for duration_s with training noise off, calling each recorder every policy step."""
    env.set_observation_noise(False)
    if command is not None:
        env.command.set(torch.as_tensor(command, dtype=torch.float32).expand(env.num_envs, 3))
    obs = env.get_observations()
    steps = int(round(duration_s / env.step_dt))
    with torch.inference_mode():
        for _ in range(steps):
            obs, _, _, _ = env.step(policy(obs))
            if command is not None:
                env.command.set(torch.as_tensor(command, dtype=torch.float32).expand(env.num_envs, 3))
            for r in recorders:
                r.log_step()
    for r in recorders:
        r.close()
    return steps
