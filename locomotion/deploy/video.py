"""Frames of one robot, the camera following its base, and an .mp4 of them (MUJOCO_GL=egl without a display).

One camera for every video: sim2sim's (an MjData it steps), the training env's recorder and gymnasium's render
(an env's qpos copied into an MjData of their own).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Callable

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402

CAMERA_DISTANCE_M, CAMERA_ELEVATION_DEG, CAMERA_AZIMUTH_DEG = 1.6, -20.0, 135.0


class FollowCamera:
    """MuJoCo's offscreen renderer with a free camera looking at the base (qpos[base_qpos_adr : +3], world)."""

    def __init__(self, model, data=None, *, height: int, width: int, base_qpos_adr: int = 0):
        self.model, self.base_qpos_adr = model, int(base_qpos_adr)
        self.data = mujoco.MjData(model) if data is None else data
        self.renderer = mujoco.Renderer(model, height, width)
        self.cam = mujoco.MjvCamera()
        self.cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.cam.distance, self.cam.elevation, self.cam.azimuth = (
            CAMERA_DISTANCE_M,
            CAMERA_ELEVATION_DEG,
            CAMERA_AZIMUTH_DEG,
        )

    def render(self, qpos=None, decorate: Callable | None = None) -> np.ndarray:
        """(H, W, 3) uint8 of self.data, first posed at qpos (kinematics only) where given; decorate(scene) may
        add geoms before the render. The array is the renderer's own: copy it to keep it past the next call."""
        if qpos is not None:
            self.data.qpos[:] = qpos
            mujoco.mj_forward(self.model, self.data)
        b = self.base_qpos_adr
        self.cam.lookat[:] = self.data.qpos[b : b + 3]
        self.renderer.update_scene(self.data, self.cam)
        if decorate is not None:
            decorate(self.renderer.scene)
        return self.renderer.render()

    def close(self) -> None:
        self.renderer.close()


class Video:
    """An .mp4 of FollowCamera's frames, one per frame() call."""

    def __init__(self, model, data, path: str | Path, *, fps: int, width: int = 480, height: int = 320):
        import imageio

        self.path, self.fps = Path(path), int(fps)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.camera = FollowCamera(model, data, height=height, width=width)
        self.writer = imageio.get_writer(str(self.path), fps=self.fps, codec="libx264", quality=7, macro_block_size=16)
        self.frames = 0

    def frame(self, qpos=None, decorate: Callable | None = None) -> None:
        self.writer.append_data(self.camera.render(qpos, decorate))
        self.frames += 1

    def close(self) -> None:
        self.writer.close()
        self.camera.close()
