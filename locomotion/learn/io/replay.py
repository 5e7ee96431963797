"""Rollout recording: a rerun .rrd (3-D scene + time series) and an MP4 from MuJoCo's offscreen renderer.

The recorder runs a policy on a LocomotionEnv and, per policy step, logs for K envs:
  world/terrain                       static mesh (the terrain package's trimesh export, or a ground quad)
  world/env{i}/{body}                 body poses (Transform3D, quaternion xyzw) on the `sim_time` timeline
  world/env{i}/{body}/geom{j}         static primitives/meshes in the body frame
  world/env{i}/contact_forces         foot ground-reaction forces as arrows
  world/env{i}/height_scan            the star-pattern samples around each foot, coloured by height
  world/env{i}/goal, death_wall       a task's markers (learn/io/markers.py)
  plots/velocity/env{i}/...           commanded vs measured base velocity (vx, vy m/s, yaw rate rad/s, base frame)
  plots/...                           env 0: reward terms, joint positions and targets, torques, foot heights
                                      and contacts
The scalars are buffered and sent as columns every SCALAR_CHUNK_STEPS steps and at close; the recording
carries a blueprint (replay_blueprint) so the viewer opens on the scene beside those plots.
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import torch

from locomotion.deploy.rerun_geoms import geom_archetype as _geom_archetype
from locomotion.deploy.rerun_geoms import wxyz_to_xyzw as _wxyz_to_xyzw
from locomotion.deploy.video import Video
from locomotion.learn.io import markers
from locomotion.progress import Progress

FORCE_ARROW_M_PER_N = 0.002
SCALAR_CHUNK_STEPS = 250  # policy steps of scalars buffered per send_columns (5 s at 50 Hz)
VELOCITY_SERIES = ("vx_cmd", "vx", "vy_cmd", "vy", "yaw_rate_cmd", "yaw_rate")


def _joint_target_rad(action_term):
    """(N, J) joint-position targets of the action term, or None where it commands torques only."""
    if hasattr(action_term, "q_target"):  # task space through IK, CPG
        return action_term.q_target
    return None if action_term.torque_mode else action_term.target


def _scalar_paths(env, k: int) -> list[str]:
    """The plots' entity paths, in the order of _scalar_row's values."""
    joints, info = env.info.joint_names, env.info
    paths = [f"plots/velocity/env{i}/{name}" for i in range(k) for name in VELOCITY_SERIES]
    paths += [f"plots/reward/{name}" for name in env.reward_manager.episode_sums] + ["plots/reward/total"]
    paths += [f"plots/joint_pos/{jn}" for jn in joints]
    if _joint_target_rad(env.action_term) is not None:
        paths += [f"plots/joint_target/{jn}" for jn in joints]
    paths += [f"plots/torque/{jn}" for jn in joints]
    paths += [f"plots/foot_height/leg{leg}" for leg in range(info.num_legs)]
    return paths + [f"plots/foot_contact/leg{leg}" for leg in range(info.num_legs)]


def _scalar_row(env, k: int) -> np.ndarray:
    """(P,) float64: this step's plotted values, envs 0..k-1 for the velocities, env 0 for the rest."""
    s, cmd = env.state, env.command.vel[:k]
    lin, yaw_rate = s.base_lin_vel_b[:k], s.base_ang_vel_b[:k, 2]
    velocity = torch.stack([cmd[:, 0], lin[:, 0], cmd[:, 1], lin[:, 1], cmd[:, 2], yaw_rate], 1)  # (k, 6)
    rewards = torch.stack([r[0] for r in env.reward_manager.last_step.values()]).double()
    target = _joint_target_rad(env.action_term)
    parts = [velocity.reshape(-1), rewards, rewards.sum()[None], s.joint_pos[0]]
    parts += [] if target is None else [target[0]]
    parts += [s.joint_torque[0], s.foot_pos_w[0, :, 2], s.foot_contact[0]]
    return torch.cat([p.double() for p in parts]).numpy()


def replay_blueprint(env, k: int):
    """The viewer's layout: the 3-D scene beside tabs of time series (a velocity tab per env: vx, vy and yaw
    rate, commanded vs measured; env 0's reward terms, joints, torques and feet)."""
    import rerun.blueprint as rrb

    def velocity(i):
        env_i = f"/plots/velocity/env{i}"
        views = [
            rrb.TimeSeriesView(name=f"{q} env{i}", contents=[f"{env_i}/{q}_cmd", f"{env_i}/{q}"])
            for q in ("vx", "vy", "yaw_rate")
        ]
        return rrb.Vertical(*views, name=f"velocity env{i}")

    others = [
        rrb.TimeSeriesView(name="reward terms", origin="/plots/reward"),
        rrb.TimeSeriesView(
            name="joint positions and targets", contents=["/plots/joint_pos/**", "/plots/joint_target/**"]
        ),
        rrb.TimeSeriesView(name="torques", origin="/plots/torque"),
        rrb.Vertical(
            rrb.TimeSeriesView(name="foot heights", origin="/plots/foot_height"),
            rrb.TimeSeriesView(name="foot contacts", origin="/plots/foot_contact"),
            name="feet",
        ),
    ]
    plots = rrb.Vertical(rrb.Tabs(*[velocity(i) for i in range(k)]), rrb.Tabs(*others), row_shares=[3, 2])
    scene = rrb.Spatial3DView(name="scene", origin="/world")
    return rrb.Blueprint(rrb.Horizontal(scene, plots, column_shares=[3, 2]), rrb.TimePanel(timeline="sim_time"))


class RerunRecorder:
    def __init__(self, env, path: str | Path, *, num_envs: int, app_id: str = "legged-locomotion"):
        import rerun as rr

        self.rr, self.env, self.k = rr, env, min(num_envs, env.num_envs)
        # rerun's __init__ raises below Python 3.11, so at pythonVersion 3.10 pyright sees none of its names
        self.rec = rr.RecordingStream(app_id)
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.scalar_paths, self.scalar_rows = _scalar_paths(env, self.k), []
        self.rec.save(str(self.path))
        self.rec.send_blueprint(replay_blueprint(env, self.k), make_active=True, make_default=True)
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
            markers.log_rerun(rr, rec, i, boxes=markers.task_boxes(env, i))  # a goal box, a death wall
        self.scalar_rows.append(_scalar_row(env, self.k))
        self.steps += 1
        if len(self.scalar_rows) >= SCALAR_CHUNK_STEPS:
            self._send_scalars()

    def _send_scalars(self):
        """The buffered steps, one send_columns per scalar entity."""
        if not self.scalar_rows:
            return
        rr, rows = self.rr, np.stack(self.scalar_rows)  # (T, P)
        t0 = self.steps - len(rows)
        sim_time_s = (t0 + np.arange(len(rows))) * self.env.step_dt
        # rounded to ns as set_time rounds the poses' times (a float array would be truncated)
        times = rr.TimeColumn("sim_time", duration=np.round(1e9 * sim_time_s).astype("timedelta64[ns]"))
        for p, path in enumerate(self.scalar_paths):
            self.rec.send_columns(path, indexes=[times], columns=rr.Scalars.columns(scalars=rows[:, p]))
        self.scalar_rows = []

    def close(self):
        self._send_scalars()
        self.rec.flush()
        self.rec.disconnect()


class VideoRecorder(Video):
    """MP4 of env 0 with a camera that tracks its base, the task's markers drawn in (MUJOCO_GL=egl headless)."""

    def __init__(self, env, path: str | Path, *, width: int = 480, height: int = 320, fps: int | None = None):
        self.env = env
        fps = fps or int(round(1.0 / env.step_dt))
        super().__init__(env.sim.get_model(0), None, path, fps=fps, width=width, height=height)

    def log_step(self):
        decorate = lambda scene: markers.add_to_scene(scene, markers.task_boxes(self.env, 0))  # noqa: E731
        self.frame(self.env.sim.qpos[0].numpy(), decorate)


def reset_done_envs(policy, done: torch.Tensor) -> None:
    """A recurrent policy forgets the episode of each env that ended (its hidden state back to zero, as at
    training): the env has been reset, its next observation is the first of a new episode."""
    if hasattr(policy, "reset") and bool(done.any()):
        policy.reset(done)


def rollout(env, policy, duration_s: float, *, recorders, command=None) -> int:
    """Run policy for duration_s with training noise off, calling each recorder every policy step."""
    env.set_observation_noise(False)
    if command is not None:
        env.command.set(torch.as_tensor(command, dtype=torch.float32).expand(env.num_envs, 3))
    obs = env.get_observations()
    steps = int(round(duration_s / env.step_dt))
    progress = Progress(f"replay, {env.num_envs} robots", steps, unit="steps")  # a line every 5 s, with an ETA
    with torch.inference_mode():
        for t in range(steps):
            progress.update(t)
            obs, _, done, _ = env.step(policy(obs))
            reset_done_envs(policy, done)
            if command is not None:
                env.command.set(torch.as_tensor(command, dtype=torch.float32).expand(env.num_envs, 3))
            for r in recorders:
                r.log_step()
    for r in recorders:
        r.close()
    return steps
