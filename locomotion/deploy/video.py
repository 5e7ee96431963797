"""An .mp4 of one robot's MjData, the camera following its base (MUJOCO_GL=egl without a display)."""

from __future__ import annotations

import os
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402


class Video:
    def __init__(self, model, data, path: str | Path, *, fps: int, width: int = 480, height: int = 320):
        import imageio

        self.model, self.data, self.path = model, data, Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.renderer = mujoco.Renderer(model, height, width)
        self.cam = mujoco.MjvCamera()
        self.cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.cam.distance, self.cam.elevation, self.cam.azimuth = 1.6, -20.0, 135.0
        self.writer = imageio.get_writer(str(self.path), fps=fps, codec="libx264", quality=7, macro_block_size=16)
        self.frames = 0

    def frame(self) -> None:
        self.cam.lookat[:] = self.data.qpos[:3]
        self.renderer.update_scene(self.data, self.cam)
        self.writer.append_data(self.renderer.render())
        self.frames += 1

    def close(self) -> None:
        self.writer.close()
        self.renderer.close()
