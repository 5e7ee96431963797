"""A policy's observation vector rebuilt from its metadata and plain MjData: what a robot-side runtime
computes from joint encoders, an IMU (with a velocity estimate), the command and an elevation map.

Each term is clip(value) * scale, in the metadata's order (the training env's ObservationManager does the
same: clip in the term's unit, then scale). Histories are newest first and start an episode filled with
its first value. Heights are MuJoCo ray casts straight down onto the terrain alone.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from locomotion.errors import ConfigError

HISTORY_MAX = 50  # terms/observations.py's HISTORY bound on history_length
# a term with history_length > 0 (the training env's field) as the history this runner keeps; exports from
# before that field name these history terms directly, with params.length
HISTORY_TERMS = {
    "joint_pos_rel": "joint_pos_rel_history",
    "joint_vel": "joint_vel_history",
    "last_action": "action_history",
    "base_ang_vel": "base_ang_vel_history",
    "projected_gravity": "projected_gravity_history",
}
RAY_START_M = 5.0  # rays start this far above the foot


def quat_rotate_inverse(q_wxyz: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(N, 4), (N, 3) -> v in the frame of q."""
    w, xyz = q_wxyz[:, :1], q_wxyz[:, 1:]
    t = 2.0 * np.cross(xyz, v)
    return v - w * t + np.cross(xyz, t)


def yaw_of(q_wxyz: np.ndarray) -> np.ndarray:
    w, x, y, z = q_wxyz.T
    return np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def roll_pitch_of(q_wxyz: np.ndarray) -> np.ndarray:
    w, x, y, z = q_wxyz.T
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    return np.stack([roll, pitch], 1)


def star_offsets(rings) -> np.ndarray:
    """(P, 2) xy offsets (m) in the yaw frame: ring k has count_k points at radius_k, odd rings staggered."""
    pts = []
    for k, (radius, count) in enumerate(rings):
        phase = (k % 2) * math.pi / count
        pts += [
            (radius * math.cos(phase + 2 * math.pi * i / count), radius * math.sin(phase + 2 * math.pi * i / count))
            for i in range(int(count))
        ]
    return np.asarray(pts, float)


class RayHeights:
    """Ground height under world xy points: rays straight down onto a terrain-only model (None: z = 0)."""

    def __init__(self, terrain_model: mujoco.MjModel | None):
        self.model = terrain_model
        if terrain_model is not None:
            self.data = mujoco.MjData(terrain_model)
            mujoco.mj_kinematics(terrain_model, self.data)
        self._vec = np.array([0.0, 0.0, -1.0])
        self._geom = np.zeros(1, np.int32)

    def __call__(self, xy: np.ndarray, z_from: np.ndarray) -> np.ndarray:
        """xy (..., 2) and a start height per point (...,) -> ground z (...); missed rays: the start - 10 m."""
        if self.model is None:
            return np.zeros(xy.shape[:-1])
        flat, start = xy.reshape(-1, 2), np.broadcast_to(z_from, xy.shape[:-1]).reshape(-1)
        out = np.empty(len(flat))
        pnt = np.zeros(3)
        for i in range(len(flat)):
            pnt[0], pnt[1], pnt[2] = flat[i, 0], flat[i, 1], start[i]
            d = mujoco.mj_ray(self.model, self.data, pnt, self._vec, None, 1, -1, self._geom)
            out[i] = start[i] - d if d >= 0 else start[i] - 10.0
        return out.reshape(xy.shape[:-1])


class Robots:
    """The per-step state of N robots (one MjData each), float64 numpy."""

    def __init__(self, model, index, datas):
        self.model, self.index, self.datas = model, index, datas

    def read(self) -> dict:
        ix = self.index
        b, v = ix.base_qpos_adr, ix.base_qvel_adr
        qpos = np.stack([d.qpos for d in self.datas])
        qvel = np.stack([d.qvel for d in self.datas])
        quat = qpos[:, b + 3 : b + 7]
        n = len(self.datas)
        return {
            "base_pos_w": qpos[:, b : b + 3],
            "base_quat_w": quat,
            "base_lin_vel_b": quat_rotate_inverse(quat, qvel[:, v : v + 3]),
            "base_ang_vel_b": qvel[:, v + 3 : v + 6],
            "projected_gravity_b": quat_rotate_inverse(quat, np.tile([0.0, 0.0, -1.0], (n, 1))),
            "joint_pos": qpos[:, ix.qpos_adr],
            "joint_vel": qvel[:, ix.qvel_adr],
            "foot_pos_w": np.stack([d.xpos[ix.foot_bodies] for d in self.datas]),
        }


class ObservationBuilder:
    """compute(state, command, action) -> (N, D) float32, for the terms the metadata lists."""

    SUPPORTED = (
        "base_lin_vel base_ang_vel projected_gravity roll_pitch velocity_command joint_pos joint_pos_rel joint_vel "
        "last_action joint_pos_rel_history joint_vel_history action_history base_ang_vel_history projected_gravity_history "
        "height_scan_feet height_scan_feet_noisy "
        "direction_bits yaw_in_episode_frame goal_position_b goal_distance episode_time_left cpg_phase"
    ).split()

    def __init__(self, meta: dict, num_robots: int, heights: RayHeights, *, key: str = "policy"):
        self.terms = [_runner_term(t) for t in meta["observation"]["terms"]]
        bad = [t["func"] for t in self.terms if t["func"] not in self.SUPPORTED]
        if bad:
            raise ConfigError(
                key,
                f"observation term(s) {', '.join(bad)} cannot be built outside the training env; "
                f"this runner builds: {', '.join(self.SUPPORTED)}",
            )
        self.homing = np.asarray(meta["robot"]["homing_pose_rad"], float)
        rings = (meta.get("height_scan") or {}).get("rings_m_count")
        self.offsets = None if rings is None else star_offsets(rings)
        self.heights = heights
        self.n = num_robots
        self.history: dict[str, np.ndarray] = {}
        lo, hi, scale = [], [], []
        for t in self.terms:
            c = math.inf if t["clip"] is None else float(t["clip"])
            lo += [-c] * t["dim"]
            hi += [c] * t["dim"]
            scale += [float(t["scale"])] * t["dim"]
        self.lo, self.hi, self.scale = (np.asarray(x) for x in (lo, hi, scale))

    def _current(self, func: str, s: dict, action: np.ndarray) -> np.ndarray:
        return {
            "joint_pos_rel_history": lambda: s["joint_pos"] - self.homing,
            "joint_vel_history": lambda: s["joint_vel"],
            "action_history": lambda: action,
            "base_ang_vel_history": lambda: s["base_ang_vel_b"],
            "projected_gravity_history": lambda: s["projected_gravity_b"],
        }[func]()

    def update_histories(self, s: dict, action: np.ndarray, restarted: np.ndarray) -> None:
        """Once per policy step, before compute; restarted (N,) bool: robots whose episode begins now."""
        for t in self.terms:
            f = t["func"]
            if not f.endswith("_history"):
                continue
            cur = self._current(f, s, action)
            if f not in self.history:
                self.history[f] = np.repeat(cur[:, None], HISTORY_MAX, 1)
            buf = self.history[f]
            buf[:, 1:] = buf[:, :-1].copy()
            buf[:, 0] = cur
            buf[restarted] = cur[restarted, None]

    def scan(self, s: dict) -> np.ndarray:
        """(N, L * P) ground minus foot height (m) at the star pattern around each foot, yaw-aligned."""
        assert self.offsets is not None
        yaw = yaw_of(s["base_quat_w"])
        c, sn = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
        ox, oy = self.offsets[:, 0][None], self.offsets[:, 1][None]
        rot = np.stack([c * ox - sn * oy, sn * ox + c * oy], -1)  # (N, P, 2)
        feet = s["foot_pos_w"]  # (N, L, 3)
        xy = feet[:, :, None, :2] + rot[:, None]
        ground = self.heights(xy, feet[:, :, None, 2] + RAY_START_M)
        return (ground - feet[:, :, None, 2]).reshape(len(feet), -1)

    def compute(self, s: dict, command: np.ndarray, action: np.ndarray, *, task: dict | None = None) -> np.ndarray:
        """task: what a direction or goal policy is asked: direction (N,) index into forward/backward/left/right,
        frame_yaw (N,) the episode's frame, goal_w (N, 2), time_left_s (N,); cpg_phase (N, L) a pattern generator's
        leg phases (rad)."""
        cols, task = [], task or {}
        goal_b = np.zeros((self.n, 2))
        if "goal_w" in task:
            d = task["goal_w"] - s["base_pos_w"][:, :2]
            yaw = yaw_of(s["base_quat_w"])
            c, sn = np.cos(yaw), np.sin(yaw)
            goal_b = np.stack([c * d[:, 0] + sn * d[:, 1], -sn * d[:, 0] + c * d[:, 1]], 1)
        for t in self.terms:
            f = t["func"]
            if f.endswith("_history"):
                x = self.history[f][:, : int(t["params"].get("length", 3 if f.startswith("joint_pos") else 2))]
                cols.append(x.reshape(self.n, -1))
            elif f in ("height_scan_feet", "height_scan_feet_noisy"):
                cols.append(self.scan(s))
            else:
                cols.append(
                    {
                        "base_lin_vel": lambda: s["base_lin_vel_b"],
                        "base_ang_vel": lambda: s["base_ang_vel_b"],
                        "projected_gravity": lambda: s["projected_gravity_b"],
                        "roll_pitch": lambda: roll_pitch_of(s["base_quat_w"]),
                        "velocity_command": lambda: command,
                        "joint_pos": lambda: s["joint_pos"],
                        "joint_pos_rel": lambda: s["joint_pos"] - self.homing,
                        "joint_vel": lambda: s["joint_vel"],
                        "last_action": lambda: action,
                        "direction_bits": lambda: np.eye(4)[task["direction"]],
                        "yaw_in_episode_frame": lambda: (
                            (yaw_of(s["base_quat_w"]) - task["frame_yaw"] + math.pi) % (2 * math.pi) - math.pi
                        )[:, None],
                        "goal_position_b": lambda: goal_b,
                        "goal_distance": lambda: np.linalg.norm(goal_b, axis=1, keepdims=True),
                        "episode_time_left": lambda: task["time_left_s"][:, None],
                        "cpg_phase": lambda: np.concatenate([np.sin(task["cpg_phase"]), np.cos(task["cpg_phase"])], 1),
                    }[f]()
                )
        x = np.concatenate(cols, axis=1)
        x = np.clip(x, self.lo, self.hi) * self.scale
        return np.nan_to_num(x, nan=0.0, posinf=0.0, neginf=0.0).astype(np.float32)


def _runner_term(t: dict) -> dict:
    """An exported term as this runner names it: a history_length is its history term with params.length."""
    n = int(t.get("history_length") or 0)
    if n == 0:
        return t
    func = HISTORY_TERMS.get(t["func"], f"{t['func']} with history_length")
    return {**t, "func": func, "params": {**(t.get("params") or {}), "length": n}}
