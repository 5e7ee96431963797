"""What a task shows that is not part of the robot's model, as boxes for the replay's rerun scene and for a
rendered MuJoCo scene (videos): seed 002's red goal box, seed 003's death wall (a translucent slab across the
commanded direction, where the wall is behind the robot)."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

GOAL_BOX_M = 0.1  # half size of the goal's red box (seed 002's marker)
GOAL_RGB = (220, 30, 30)
WALL_HALF_SIZE_M = (0.02, 1.5, 0.3)  # thickness, width, height (half sizes, in the wall's frame)
WALL_RGBA = (0.9, 0.2, 0.1, 0.45)


@dataclass
class Box:
    name: str  # the rerun entity under world/env{i}/
    center_w: np.ndarray  # (3,) m
    half_size_m: np.ndarray  # (3,) in the box's frame
    yaw_rad: float
    rgba: tuple[float, float, float, float]


def _ground(env, x: float, y: float) -> float:
    return float(env.terrain.height_at(np.array([x]), np.array([y]))[0]) if env.terrain is not None else 0.0


def death_wall_term(env):
    """The env's death_wall termination (its gap per env), or None."""
    for _, call, *_ in env.termination_manager.terms:
        if type(call).__name__ == "death_wall":
            return call
    return None


def task_boxes(env, i: int) -> list[Box]:
    """Env i's goal box and death wall, where its task has them."""
    boxes = []
    if env.goal is not None:
        g = env.goal.goal_w[i].numpy()
        z = _ground(env, g[0], g[1])
        boxes.append(
            Box(
                "goal",
                np.array([g[0], g[1], z + GOAL_BOX_M]),
                np.full(3, GOAL_BOX_M),
                0.0,
                (*np.divide(GOAL_RGB, 255), 1.0),
            )
        )
    wall = death_wall_term(env)
    if wall is not None:
        d = env.command.direction_w[i].numpy()
        xy = env.state.base_pos_w[i, :2].numpy() - float(wall.gap_m[i]) * d
        h = WALL_HALF_SIZE_M[2]
        center = np.array([xy[0], xy[1], _ground(env, xy[0], xy[1]) + h])
        boxes.append(Box("death_wall", center, np.array(WALL_HALF_SIZE_M), float(np.arctan2(d[1], d[0])), WALL_RGBA))
    return boxes


def log_rerun(rr, rec, i: int, *, boxes: list[Box]) -> None:
    for b in boxes:
        c, s = np.cos(b.yaw_rad / 2), np.sin(b.yaw_rad / 2)
        rgba = [int(round(255 * v)) for v in b.rgba]
        rec.log(
            f"world/env{i}/{b.name}",
            rr.Boxes3D(
                centers=[b.center_w],
                half_sizes=[b.half_size_m],
                quaternions=[rr.Quaternion(xyzw=[0.0, 0.0, s, c])],
                colors=[rgba],
            ),
        )


def add_to_scene(scene, boxes: list[Box]) -> None:
    """The boxes as extra geoms of a rendered scene (dropped when the scene is full)."""
    for b in boxes:
        if scene.ngeom >= scene.maxgeom:
            return
        c, s = np.cos(b.yaw_rad), np.sin(b.yaw_rad)
        mujoco.mjv_initGeom(
            scene.geoms[scene.ngeom],
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=b.half_size_m,
            pos=b.center_w,
            mat=np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]).flatten(),
            rgba=np.array(b.rgba, dtype=np.float32),
        )
        scene.ngeom += 1
