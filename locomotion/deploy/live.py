"""The live front ends of `play` (deploy/play.py): MuJoCo's passive viewer, a rerun stream, a gamepad."""

from __future__ import annotations

import logging
import time
from locomotion.deploy.commands import Teleop

log = logging.getLogger("play")


def run_viewer(player, duration_s: float | None) -> None:
    import mujoco
    import mujoco.viewer

    sim = player.sim
    view = mujoco.MjData(sim.model)
    gamepad = Gamepad.find()
    with mujoco.viewer.launch_passive(sim.model, view, key_callback=player.press) as viewer:
        while viewer.is_running() and (duration_s is None or player.time_s < duration_s):
            t0 = time.time()
            if gamepad is not None:
                player.teleop.command = gamepad.command(player.teleop)
            player.tick()
            with viewer.lock():
                view.qpos[:], view.qvel[:] = sim.datas[player.view].qpos, sim.datas[player.view].qvel
                mujoco.mj_forward(sim.model, view)
                viewer.cam.lookat[:] = view.qpos[:3]
                viewer.set_texts((None, None, *player.status()))
                _draw_goal(viewer.user_scn, player.goal_box())
            viewer.sync()
            time.sleep(max(0.0, sim.control_dt - (time.time() - t0)))


def _draw_goal(scene, box) -> None:
    """The goal's red box as the viewer's one extra geom (none without a goal)."""
    import mujoco
    import numpy as np

    scene.ngeom = 0
    if box is None:
        return
    centre, half = box
    mujoco.mjv_initGeom(
        scene.geoms[0],
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=np.full(3, half),
        pos=centre,
        mat=np.eye(3).flatten(),
        rgba=np.array([0.86, 0.12, 0.12, 1.0], dtype=np.float32),
    )
    scene.ngeom = 1


def run_rerun(player, duration_s: float) -> None:
    """Stream the robot in view live to a rerun viewer: a gRPC server and the web viewer on :9090."""
    from locomotion.deploy.rerun_geoms import RobotStream

    stream = RobotStream(player.sim.model, app_id="legged-locomotion-play")
    uri = stream.serve()
    log.info(f"rerun: open http://localhost:9090 (data at {uri})")
    while player.time_s < duration_s:
        t0 = time.time()
        player.tick()
        s = player.sim.state
        stream.log(
            player.sim.datas[player.view],
            player.time_s,
            command=player.teleop.command,
            lin_vel_b=s["base_lin_vel_b"][player.view],
            ang_vel_b=s["base_ang_vel_b"][player.view],
            goal_box=player.goal_box(),
        )
        time.sleep(max(0.0, player.sim.control_dt - (time.time() - t0)))


class Gamepad:
    """A gamepad through pygame, when pygame is installed and finds one: left stick vx/vy, right stick x yaw."""

    def __init__(self, joystick):
        self.js = joystick

    @staticmethod
    def find():
        try:
            import pygame  # pyright: ignore[reportMissingImports]  # optional
        except ImportError:
            return None
        pygame.init()
        pygame.joystick.init()
        if pygame.joystick.get_count() == 0:
            return None
        js = pygame.joystick.Joystick(0)
        js.init()
        log.info(f"gamepad: {js.get_name()}")
        return Gamepad(js)

    def command(self, teleop: Teleop) -> list:
        import pygame  # pyright: ignore[reportMissingImports]

        pygame.event.pump()
        ax = [self.js.get_axis(i) if i < self.js.get_numaxes() else 0.0 for i in range(4)]
        scale = lambda v, rng: float(-v * (max(rng) if -v >= 0 else -min(rng)))
        return [
            scale(ax[1], teleop.lin_vel_x_m_s),
            scale(ax[0], teleop.lin_vel_y_m_s),
            scale(ax[3], teleop.ang_vel_z_rad_s),
        ]
