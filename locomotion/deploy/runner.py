"""N robots, one MjData each, driven by an exported policy at its control period: the loop a robot-side
runtime runs (observe -> infer -> PD targets -> physics), with falls judged as in training (a termination
body touching the ground, or roll/pitch past the training limits)."""

from __future__ import annotations

import mujoco
import numpy as np

from locomotion.deploy.actions import action_targets
from locomotion.deploy.observations import ObservationBuilder, RayHeights, Robots
from locomotion.deploy.policy import OnnxPolicy
from locomotion.deploy.scene import PhysicsOptions, build_world, resolve_physics, terrain_only_model
from locomotion.errors import ConfigError


GOAL_AHEAD_M = 3.0  # a goal policy's first goal: this far ahead of where the robot is placed


def quat_from_yaw(yaw: float) -> np.ndarray:
    return np.array([np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])


class Sim2Sim:
    def __init__(
        self,
        policy: OnnxPolicy,
        num_robots: int,
        *,
        physics: PhysicsOptions | None = None,
        mjcf: str | None = None,
        joint_map: dict | None = None,
        body_map: dict | None = None,
        terrain=None,
    ):
        meta = policy.meta
        self.policy, self.meta, self.terrain = policy, meta, terrain
        self.physics = resolve_physics(meta, physics or PhysicsOptions())
        self.model, self.index = build_world(
            meta, self.physics, mjcf=mjcf, joint_map=joint_map, body_map=body_map, terrain=terrain
        )
        self.decimation = int(self.physics["decimation"])
        self.control_dt = self.decimation * float(self.physics["timestep_s"])
        self.n = num_robots
        self.datas = [mujoco.MjData(self.model) for _ in range(num_robots)]
        self.robots = Robots(self.model, self.index, self.datas)
        heights = RayHeights(terrain_only_model(terrain) if terrain is not None and meta.get("height_scan") else None)
        self.obs = ObservationBuilder(meta, num_robots, heights)
        self.actuation = action_targets(meta, self.model, self.index, num_robots=num_robots, control_dt=self.control_dt)
        self.action_clip = float(meta["action"]["clip"])
        self.action = np.zeros((num_robots, policy.action_dim))
        self.fallen = np.zeros(num_robots, bool)
        # what a direction-bits or goal policy is asked (deploy/observations.py): set by the caller
        self.direction = np.zeros(num_robots, int)  # 0 forward, 1 backward, 2 left, 3 right
        self.frame_yaw = np.zeros(num_robots)
        self.goal_w = np.zeros((num_robots, 2))
        self.time_s = np.zeros(num_robots)
        self.episode_length_s = float(meta.get("episode_length_s", 20.0))
        self._limits = self._orientation_limits()
        policy.start(num_robots)
        self._restarted = np.ones(num_robots, bool)
        for i in range(num_robots):
            self.place(i, (0.0, 0.0), 0.0)
        self.state = self.robots.read()

    def _orientation_limits(self) -> tuple[float, float]:
        t = (self.meta.get("terminations") or {}).get("bad_orientation")
        p = (t or {}).get("params") or {}
        return float(p.get("max_roll_rad", np.inf)), float(p.get("max_pitch_rad", np.inf))

    def ground_m(self, xy) -> float:
        if self.terrain is None:
            return 0.0
        return float(self.terrain.height_at(np.array([xy[0]]), np.array([xy[1]]))[0])

    def place(self, i: int, xy, yaw: float) -> None:
        """Robot i standing in its homing pose at xy (m), facing yaw (rad), still; its episode starts."""
        m, d, ix = self.model, self.datas[i], self.index
        mujoco.mj_resetData(m, d)
        b = ix.base_qpos_adr
        d.qpos[b : b + 2] = xy
        d.qpos[b + 2] = self.ground_m(xy) + float(self.meta["robot"]["init_base_height_m"])
        d.qpos[b + 3 : b + 7] = quat_from_yaw(yaw)
        d.qpos[ix.qpos_adr] = ix.homing_rad
        d.ctrl[ix.actuator_ids] = ix.homing_rad
        mujoco.mj_forward(m, d)
        self.action[i] = 0.0
        self.actuation.reset(i)
        self.fallen[i] = False
        self.frame_yaw[i], self.time_s[i] = yaw, 0.0
        self.goal_w[i] = np.asarray(xy, float) + GOAL_AHEAD_M * np.array([np.cos(yaw), np.sin(yaw)])
        self._restarted[i] = True
        self.policy.reset([i])

    def observe(self, command: np.ndarray) -> np.ndarray:
        self.state = self.robots.read()
        self.obs.update_histories(self.state, self.action, self._restarted)
        self._restarted[:] = False
        task = {
            "direction": self.direction,
            "frame_yaw": self.frame_yaw,
            "goal_w": self.goal_w,
            "time_left_s": np.clip(self.episode_length_s - self.time_s, 0.0, None),
            "cpg_phase": self.actuation.phase,
        }
        x = self.obs.compute(self.state, command, self.action, task=task)
        if x.shape[1] != self.policy.obs_dim:
            raise ConfigError(
                "policy", f"built {x.shape[1]} observation columns, the policy takes {self.policy.obs_dim}"
            )
        return x

    def step(self, command: np.ndarray) -> np.ndarray:
        """One control period for every robot not fallen; command (N, 3). Returns the robots that fell now."""
        obs = self.observe(np.asarray(command, float))
        a = np.clip(self.policy(obs).astype(float), -self.action_clip, self.action_clip)
        ix = self.index
        target = np.clip(self.actuation.targets(a), ix.target_lo, ix.target_hi)
        fell = np.zeros(self.n, bool)
        for i, d in enumerate(self.datas):
            if self.fallen[i]:
                continue
            d.ctrl[ix.actuator_ids] = target[i]
            mujoco.mj_step(self.model, d, nstep=self.decimation)
            fell[i] = self._fell(d)
        self.action = np.where(self.fallen[:, None], self.action, a)
        self.time_s += self.control_dt
        self.fallen |= fell
        self.state = self.robots.read()
        return fell

    def _fell(self, d: mujoco.MjData) -> bool:
        """A termination body touching the ground (a world geom), or roll/pitch past the training limits."""
        if not np.all(np.isfinite(d.qpos)):
            return True
        ix = self.index
        if d.ncon and len(ix.termination_bodies):
            geoms = d.contact.geom[: d.ncon]
            bodies = self.model.geom_bodyid[geoms]
            hit = (np.isin(bodies[:, 0], ix.termination_bodies) & (bodies[:, 1] == 0)) | (
                np.isin(bodies[:, 1], ix.termination_bodies) & (bodies[:, 0] == 0)
            )
            if hit.any():
                return True
        q = d.qpos[ix.base_qpos_adr + 3 : ix.base_qpos_adr + 7]
        w, x, y, z = q
        roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
        pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
        return bool(abs(roll) > self._limits[0] or abs(pitch) > self._limits[1])


def apply_model_variant(sim: Sim2Sim, variant) -> dict:
    """A model variant written into the sim's model (shared by its robots); what was applied. variant: any
    object with joint_damping_Nms_rad, joint_friction_loss_Nm (values replacing the MJCF's), joint_armature_scale
    (of the MJCF's), link_mass_scale, link_inertia_scale ([lo, hi], a draw per robot body) and seed; None: off."""
    m, ix = sim.model, sim.index
    dofs = ix.qvel_adr
    applied: dict = {}
    for key, field_name in (
        ("joint_damping_Nms_rad", "dof_damping"),
        ("joint_friction_loss_Nm", "dof_frictionloss"),
        ("joint_armature_scale", "dof_armature"),
    ):
        v = getattr(variant, key)
        if v is not None:
            f = getattr(m, field_name)
            f[dofs] = f[dofs] * v if key.endswith("_scale") else v
            applied[key] = v
    base = int(m.jnt_bodyid[np.flatnonzero(m.jnt_type == mujoco.mjtJoint.mjJNT_FREE)[0]])
    bodies = np.flatnonzero(m.body_rootid == m.body_rootid[base])
    rng = np.random.default_rng(variant.seed)
    for key, field_name in (("link_mass_scale", "body_mass"), ("link_inertia_scale", "body_inertia")):
        r = getattr(variant, key)
        if r is not None:
            scale = rng.uniform(r[0], r[1], len(bodies))
            f = getattr(m, field_name)
            f[bodies] = f[bodies] * (scale[:, None] if f.ndim == 2 else scale)
            applied[key] = list(r)
    if applied:
        mujoco.mj_setConst(m, sim.datas[0])
        for i in range(sim.n):
            sim.place(i, (0.0, 0.0), 0.0)
    return applied
