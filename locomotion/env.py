"""The batched locomotion env: rsl-rl's VecEnv over mujoco.batch.

One step, as data flows (legged_gym's loop):
  actions -> action term (joint targets) -> actuator (steps the physics) -> state view -> commands
  -> terminations -> rewards -> resets -> observations
Every term reads the same EnvState; nothing steps MuJoCo outside sim.py (BatchSim, or sim_warp.WarpSim).
"""

from __future__ import annotations

import numpy as np
import torch
from rsl_rl.env import VecEnv
from tensordict import TensorDict

from locomotion import math as lm
from locomotion.actuator import Actuator
from locomotion.constants import GROUND_FRICTION
from locomotion.envcfg import EnvCfg, load_env_cfg, terrain_config
from locomotion.ground import ground_height_m
from locomotion.robot import build_scene
from locomotion.sensors.contact import FootAirTime
from locomotion.memory import check_fits
from locomotion.sim import make_sim, resolve_skip_static
from locomotion.state import EnvState
from locomotion.terms import actions, events
from locomotion.terms.events import EventManager
from locomotion.terms.commands import VelocityCommand
from locomotion.terms.curriculum import CurriculumManager, TerrainCurriculum
from locomotion.terms.goals import GoalCommand
from locomotion.terms.observation_manager import ObservationManager
from locomotion.terms.randomization import DomainRandomization, is_active
from locomotion.terms.rewards import RewardManager
from locomotion.terms.terminations import TerminationManager

# what terms read that a faulted env's state must not poison (it is reset right after)
_STATE_FIELDS_SANITIZED = (
    "base_pos_w",
    "base_quat_w",
    "base_lin_vel_w",
    "base_lin_vel_b",
    "base_ang_vel_b",
    "projected_gravity_b",
    "joint_pos",
    "joint_vel",
    "joint_acc",
    "joint_torque",
    "foot_pos_w",
    "foot_force_w",
)


class LocomotionEnv(VecEnv):
    def __init__(self, cfg, device: str = "cpu"):
        """cfg: an EnvCfg (already validated: the apps' load functions) or an EnvCfg-shaped DictConfig,
        which is validated here, before anything is built."""
        self.cfg: EnvCfg = load_env_cfg(cfg)
        cfg = self.cfg
        self.device = torch.device(device)
        self.num_envs = cfg.num_envs
        self.gen = torch.Generator().manual_seed(cfg.seed)
        self.terrain, self.curriculum, ground = None, None, None  # None: a plane at z = 0
        if cfg.terrain.kind == "grid":
            from terrains import TerrainGrid

            grid = self.terrain = TerrainGrid(terrain_config(cfg.terrain))
            ground = lambda spec: grid.add_to_spec(spec, friction=GROUND_FRICTION)

        self.model, self.info = build_scene(cfg.robot, cfg.sim, add_ground=ground)
        # before any per-env buffer: a num_envs that cannot fit is one line, not a bad_alloc minutes later
        if cfg.sim.backend == "mujoco_batch":  # (warp allocates its worlds on its device, and says so itself)
            check_fits(self.model, self.num_envs, persistent=resolve_skip_static(self.model, cfg.sim.skip_static_geoms))
        if self.terrain is not None:
            self.curriculum = TerrainCurriculum(self.terrain, cfg.curriculum, num_envs=self.num_envs, gen=self.gen)
        self.decimation = cfg.sim.decimation
        self.step_dt = self.decimation * cfg.sim.timestep_s  # policy period (s)
        t = cfg.task
        self.action_term = actions.action_class(t.actions.kind)(
            t.actions,
            info=self.info,
            num_envs=self.num_envs,
            robot_cfg=cfg.robot,
            model=self.model,
            step_dt=self.step_dt,
        )
        self.num_actions = self.action_term.dim
        self.actuator = Actuator(self.action_term, self.info)  # writes the term's targets, steps the physics
        self.actuator.prepare_model(self.model)
        self.sim = make_sim(self.model, self.num_envs, cfg.sim)
        self.randomization = DomainRandomization(cfg.randomization, self) if is_active(cfg.randomization) else None
        self._latency_steps = (
            self.randomization.latency_steps
            if self.randomization is not None and cfg.randomization.action_latency_steps is not None
            else None
        )
        self.max_episode_length = int(np.ceil(t.episode_length_s / self.step_dt))
        self.episode_length_buf = torch.zeros(self.num_envs, dtype=torch.long)
        self.joint_limits = torch.as_tensor(self.info.joint_limits, dtype=torch.float32)

        self.command = VelocityCommand(t.commands, self.num_envs, self.gen)
        self.goal = GoalCommand(t.goal, self.num_envs, self.gen) if t.goal is not None else None
        self.air_time = FootAirTime(self.num_envs, self.info.num_legs)  # the feet's contact sensor state
        self.height_noise_scale = 1.0  # the noisy height scans' noise, as trained (set_height_noise_scale)
        self.obs_manager = ObservationManager(t.observations, self.gen)
        dr, rz = self.randomization, cfg.randomization
        if dr is not None and rz.imu_gyro_bias_rad_s is not None:
            self.obs_manager.sensor_bias["base_ang_vel"] = lambda: dr.imu_bias[:, :3]
        if dr is not None and rz.imu_gravity_bias is not None:
            self.obs_manager.sensor_bias["projected_gravity"] = lambda: dr.imu_bias[:, 3:]
        self.reward_manager = RewardManager(t.rewards, self, t.clip_reward_at_zero)
        self.termination_manager = TerminationManager(t.terminations, self)
        self.event_manager = EventManager(t.events, self)
        self.curriculum_manager = CurriculumManager(cfg.curriculum.terms, self)
        self.spawn_origins_w = events.spawn_grid(self.num_envs, t.reset.spawn_spacing_m)
        self.terminated = torch.zeros(self.num_envs, dtype=torch.bool)
        self.faulted = torch.zeros(self.num_envs, dtype=torch.bool)
        self.fault_counts = {}  # cause -> total count since start
        self.return_final_obs = False  # the gymnasium face: report the last obs of ended episodes
        self.post_step_hooks = []  # f(env) after every step (a training-time video recorder)

        self._started = False
        self.reset_all()
        self._started = True

    def reset_all(self) -> None:
        """Restart every env: fresh state, histories and observations (construction, gymnasium's reset)."""
        ids = torch.arange(self.num_envs)
        self._reset_envs(ids)
        self.state = EnvState.read(self.sim, self.info, prev_joint_vel=None, dt_policy=self.step_dt)
        self.obs_manager.update(self)
        self._obs = self.obs_manager.compute(self)

    def place(self, ids: torch.Tensor, pos_xy_w: torch.Tensor, yaw_rad: torch.Tensor) -> None:
        """Restart envs ids standing on the ground at pos_xy_w (n, 2), facing yaw_rad (evaluation scenarios)."""
        self._reset_envs(ids)
        b = self.info.base_qpos_adr
        ground = ground_height_m(self.terrain, pos_xy_w)
        self.spawn_origins_w[ids] = torch.cat([pos_xy_w, ground[:, None]], 1)
        qpos, qvel = self.sim.qpos[ids].clone(), torch.zeros_like(self.sim.qvel[ids])
        qpos[:, b : b + 2] = pos_xy_w.double()
        qpos[:, b + 2] = (ground + self.info.init_base_height_m).double()
        qpos[:, b + 3 : b + 7] = lm.quat_from_yaw(yaw_rad).double()
        qpos[:, self.info.qpos_adr] = torch.as_tensor(self.info.default_joint_pos).to(qpos.dtype)
        self.sim.reset(ids.numpy(), qpos, qvel)
        self.state = EnvState.read(self.sim, self.info, prev_joint_vel=None, dt_policy=self.step_dt)
        self.obs_manager.update(self)
        self._obs = self.obs_manager.compute(self)

    def restart(self, ids: torch.Tensor) -> None:
        """Start envs ids' episodes over outside the step's bookkeeping: no curriculum step, nothing logged,
        the other envs' observations unchanged (the gymnasium face's next-step autoreset and reset_mask)."""
        self._reset_envs(ids, faulted=torch.ones(len(ids), dtype=torch.bool))  # "faulted": no curriculum step
        self.state = EnvState.read(self.sim, self.info, prev_joint_vel=None, dt_policy=self.step_dt)
        fresh, mask = self.obs_manager.compute(self), torch.zeros(self.num_envs, 1, dtype=torch.bool)
        mask[ids] = True  # new tensors, not writes into the old: observations already handed out stay as they were
        self._obs = {group: torch.where(mask, fresh[group], x) for group, x in self._obs.items()}

    # ------------------------------------------------------------------ helpers for terms
    def base_height_m(self) -> torch.Tensor:
        """Base height above the ground directly under it (m)."""
        return self.state.base_pos_w[:, 2] - ground_height_m(self.terrain, self.state.base_pos_w[:, :2])

    # ------------------------------------------------------------------ VecEnv
    def get_observations(self) -> TensorDict:
        return TensorDict(self._obs, batch_size=[self.num_envs], device=self.device)

    def step(self, action: torch.Tensor):
        self.action_term.process(action.to("cpu"))
        faults = self.actuator.actuate(self.sim, self.decimation, self._latency_steps)
        if self.randomization is not None:
            self.randomization.push(self.step_dt)
        self.episode_length_buf += 1
        self.state = EnvState.read(self.sim, self.info, prev_joint_vel=self.state.joint_vel, dt_policy=self.step_dt)
        fault = self._detect_faults(faults)
        self.event_manager.step(self)
        self.curriculum_manager.update(self)
        self.air_time.update(self.state.foot_contact, self.step_dt)
        self.command.update(self.step_dt, self.state.base_quat_w)
        if self.goal is not None:  # the goal steers the velocity command
            self.goal.update(
                self.step_dt, pos_w=self.state.base_pos_w, quat_w=self.state.base_quat_w, vel_command=self.command.vel
            )

        terminated, time_outs = self.termination_manager.compute(self, fault)
        self.terminated, self.faulted = terminated, fault  # faulted envs end as time-outs (not a fall)
        reward = self.reward_manager.compute(self)
        reward[fault] = 0.0

        dones = terminated | time_outs
        ids = torch.nonzero(dones).flatten()
        final_obs = self.obs_manager.compute(self) if self.return_final_obs and len(ids) else None
        log = self._reset_envs(ids, faulted=fault[ids])
        log.update(self.termination_manager.log(ids))
        log.update(self.command.metrics(self.state.base_lin_vel_b, self.state.base_ang_vel_b))
        log.update({f"Faults/{cause}": float(n) for cause, n in self.fault_counts.items()})
        if len(ids):  # the restarted envs' state; their joint_acc 0: no previous step
            self.state = EnvState.read(self.sim, self.info, prev_joint_vel=None, dt_policy=self.step_dt)
        self.obs_manager.update(self)
        self._obs = self.obs_manager.compute(self)
        for hook in list(self.post_step_hooks):
            hook(self)
        extras = {"time_outs": time_outs.to(self.device), "log": log, "terminated": terminated}
        if final_obs is not None:
            extras["final_obs"] = final_obs
        return self.get_observations(), reward.to(self.device), dones.to(self.device), extras

    # ------------------------------------------------------------------ internals
    def _detect_faults(self, faults: dict) -> torch.Tensor:
        """(N,) any fault this step; counts them by cause and makes the faulted envs' state harmless."""
        qpos, qvel = self.sim.qpos, self.sim.qvel
        speed = qvel.abs().amax(1)  # NaN propagates through amax
        faults["non_finite"] = ~(torch.isfinite(qpos.sum(1)) & torch.isfinite(speed))
        faults["runaway_velocity"] = speed > self.cfg.task.max_joint_vel_rad_s
        masks = torch.stack(list(faults.values()))
        any_fault = masks.any(0)
        if any_fault.any():
            for cause, n in zip(faults, masks.sum(1).tolist(), strict=True):
                if n:
                    self.fault_counts[cause] = self.fault_counts.get(cause, 0) + n
            for name in _STATE_FIELDS_SANITIZED:
                getattr(self.state, name)[any_fault] = 0.0
            self.state.base_quat_w[any_fault, 0] = 1.0
        return any_fault

    def _reset_envs(self, ids: torch.Tensor, faulted: torch.Tensor | None = None) -> dict:
        """Restart envs ids; faulted (len(ids),) marks episodes a simulation fault ended: their state was
        sanitized, so they take no curriculum step (their walked distance would be |tile origin|)."""
        log = {}
        if len(ids) == 0:
            return log
        log.update(self.reward_manager.reset(ids, self.cfg.task.episode_length_s))
        if self.curriculum is not None:
            if self._started:
                done = ids if faulted is None else ids[~faulted]
                walked = torch.linalg.norm(self.state.base_pos_w[done, :2] - self.spawn_origins_w[done, :2], dim=1)
                asked = torch.linalg.norm(self.command.vel[done, :2], dim=1) * self.cfg.task.episode_length_s
                self.curriculum.update(done, walked, asked, fell=self.terminated[done])
            self.spawn_origins_w[ids] = self.curriculum.origin(ids)
            for t, lvl in self.curriculum.mean_level_by_type().items():
                log[f"Curriculum/level_{t}"] = lvl
        if self._started:  # the curriculum terms read the episodes that ended
            self.curriculum_manager.reset(ids)
            log.update(self.curriculum_manager.log(self))
        if self.randomization is not None:
            self.randomization.reset(ids)
        qpos, qvel = events.reset_robot(self, ids)
        self.sim.reset(ids.numpy(), qpos, qvel)
        self.action_term.reset(ids)
        self.actuator.reset(ids, self.sim.ctrl)
        self.event_manager.reset(ids)  # after the robot is placed
        self.air_time.reset(ids)
        self.obs_manager.reset(ids)
        self.termination_manager.reset(ids)
        self.command.start(ids)
        if self.goal is not None:
            log.update(self.goal.metrics(ids))
            self.goal.start(ids)
        self.episode_length_buf[ids] = 0
        return log

    def state_dict(self) -> dict:
        """What a checkpoint must carry to resume this env's schedule (curricula join here)."""
        s: dict[str, torch.Tensor | dict] = {"episode_length_buf": self.episode_length_buf.clone()}
        if self.curriculum is not None:
            s["curriculum"] = self.curriculum.state_dict()
        return s

    def load_state_dict(self, state: dict) -> None:
        if state["episode_length_buf"].shape == self.episode_length_buf.shape:  # same num_envs
            self.episode_length_buf[:] = state["episode_length_buf"]
        if self.curriculum is not None and "curriculum" in state:
            self.curriculum.load_state_dict(state["curriculum"])

    def set_observation_noise(self, enabled: bool) -> None:
        self.obs_manager.noise_enabled = enabled

    def set_height_noise_scale(self, scale: float) -> None:
        """A student's noisy height scan at this scale (1: as trained, 0: clean); a no-op without one."""
        self.height_noise_scale = float(scale)

    def close(self) -> None:
        pass
