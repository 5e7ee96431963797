"""The batched locomotion env: rsl-rl's VecEnv over mujoco.batch.

One step, as data flows (legged_gym's loop):
  actions -> action term -> ctrl -> Batch.step(decimation) -> state view
  -> commands update -> terminations -> rewards -> resets -> observations
Every term reads the same EnvState; nothing steps MuJoCo outside BatchSim.
"""
from __future__ import annotations

from typing import Callable, Optional

import mujoco
import numpy as np
import torch
from omegaconf import OmegaConf
from rsl_rl.env import VecEnv
from tensordict import TensorDict

from locomotion import math as lm
from locomotion.config import validate_env
from locomotion.robot import build_scene
from locomotion.sensors.contact import FootAirTime
from locomotion.sim import BatchSim
from locomotion.state import EnvState
from locomotion.terms import actions, events, terminations
from locomotion.terms.commands import VelocityCommand
from locomotion.terms.curriculum import TerrainCurriculum
from locomotion.terms.randomization import DomainRandomization
from locomotion.sensors.history import History
from locomotion.terms.observations import ObservationManager
from locomotion.terms.rewards import RewardManager


class LocomotionEnv(VecEnv):
    def __init__(self, cfg, device: str = "cpu"):
        """cfg: an EnvCfg-shaped config (OmegaConf or dataclass). Validated before anything is built."""
        validate_env(cfg)
        self.cfg = cfg
        self.device = torch.device(device)
        self.num_envs = int(cfg.num_envs)
        self.gen = torch.Generator().manual_seed(int(cfg.seed))
        self.terrain, self.curriculum, ground = None, None, None  # None: a plane at z = 0
        if cfg.terrain.kind == "grid":
            from terrains import TerrainConfig, TerrainGrid
            self.terrain = TerrainGrid(TerrainConfig.from_dict(OmegaConf.to_container(cfg.terrain, resolve=True)))
            self.curriculum = TerrainCurriculum(self.terrain, cfg.curriculum, self.num_envs, self.gen)
            ground = lambda spec: self.terrain.add_to_spec(spec, friction=[1.0, 0.005, 0.0001])

        self.model, self.info = build_scene(cfg.robot, cfg.sim, add_ground=ground)
        self.decimation = int(cfg.sim.decimation)
        self.step_dt = self.decimation * float(cfg.sim.timestep_s)  # policy period (s)
        t = cfg.task
        self.action_term = actions.ACTIONS[t.actions.kind](t.actions, self.info, self.num_envs, cfg.robot.action_scale,
                                                           model=self.model, robot_cfg=cfg.robot, step_dt=self.step_dt)
        self.num_actions = self.action_term.dim
        if self.action_term.torque_mode:  # the actuators become motors: force = ctrl
            ids = self.info.actuator_ids
            self.model.actuator_gainprm[ids, 0] = 1.0
            self.model.actuator_biasprm[ids, :3] = 0.0
        self.sim = BatchSim(self.model, self.num_envs, int(cfg.sim.num_threads), cfg.sim.skip_static_geoms)
        self.randomization = DomainRandomization(cfg.randomization, self)
        if not self.randomization.active:
            self.randomization = None
        self.max_episode_length = int(np.ceil(cfg.task.episode_length_s / self.step_dt))
        self.episode_length_buf = torch.zeros(self.num_envs, dtype=torch.long)
        self.joint_limits = torch.as_tensor(self.info.joint_limits, dtype=torch.float32)

        self.command = VelocityCommand(t.commands, self.num_envs, self.gen)
        self.air_time = FootAirTime(self.num_envs, self.info.num_legs)
        self.obs_manager = ObservationManager(t.observations, self.gen)
        self.reward_manager = RewardManager(t.rewards, self.num_envs, self.step_dt, t.clip_reward_at_zero)
        self.termination_terms = [(name, terminations.TERMS[c.func or name], bool(c.time_out), dict(c.params))
                                  for name, c in t.terminations.items()]
        self.spawn_origins_w = events.spawn_grid(self.num_envs, float(t.reset.spawn_spacing_m))
        self.terminated = torch.zeros(self.num_envs, dtype=torch.bool)
        self.fault_counts = {}  # cause -> total count since start
        self.return_final_obs = False
        self._max_speed = float(t.max_joint_vel_rad_s)
        self._episode_length_s = float(t.episode_length_s)
        self.sensors = {}  # lazily built scanners, keyed by their parameters
        self.recorder, self.recorder_steps_left = None, 0

        self._started = False
        self.reset_all()
        self._started = True

    def reset_all(self) -> None:
        """Restart every env: fresh state, history and observations (construction, gymnasium's reset)."""
        self._reset_envs(torch.arange(self.num_envs))
        self.state = EnvState.read(self.sim, self.info, None, self.step_dt)
        self.history = History(self)
        self._obs = self.obs_manager.compute(self)

    def place(self, ids: torch.Tensor, pos_xy_w: torch.Tensor, yaw_rad: torch.Tensor) -> None:
        """Restart envs ids standing on the ground at pos_xy_w (n, 2), facing yaw_rad (evaluation scenarios)."""
        self._reset_envs(ids)
        b, v = self.info.base_qpos_adr, self.info.base_qvel_adr
        ground = torch.zeros(len(ids)) if self.terrain is None else torch.from_numpy(
            self.terrain.height_at(pos_xy_w[:, 0].numpy(), pos_xy_w[:, 1].numpy())).float()
        self.spawn_origins_w[ids] = torch.cat([pos_xy_w, ground[:, None]], 1)
        qpos, qvel = self.sim.qpos[ids].clone(), torch.zeros_like(self.sim.qvel[ids])
        qpos[:, b:b + 2] = pos_xy_w.double()
        qpos[:, b + 2] = (ground + self.info.init_base_height_m).double()
        qpos[:, b + 3:b + 7] = lm.quat_from_yaw(yaw_rad).double()
        qpos[:, self.info.qpos_adr] = torch.as_tensor(self.info.default_joint_pos).double()
        self.sim.reset(ids.numpy(), qpos, qvel)
        self.state = EnvState.read(self.sim, self.info, None, self.step_dt)
        self.history.push(self, ids)
        self._obs = self.obs_manager.compute(self)

    # ------------------------------------------------------------------ helpers for terms
    def base_height_m(self) -> torch.Tensor:
        """Base height above the ground directly under it (m)."""
        z = self.state.base_pos_w[:, 2]
        if self.terrain is None:
            return z
        xy = self.state.base_pos_w[:, :2].numpy()
        return z - torch.from_numpy(self.terrain.height_at(xy[:, 0], xy[:, 1])).float()

    # ------------------------------------------------------------------ VecEnv
    def get_observations(self) -> TensorDict:
        return TensorDict(self._obs, batch_size=[self.num_envs], device=self.device)

    def step(self, action: torch.Tensor):
        self.action_term.process(action.to("cpu"))
        rz = self.randomization
        if self.action_term.physics_rate:  # torques recomputed from the state before every substep
            faults = None
            qa, va, ids = self.info.qpos_adr, self.info.qvel_adr, self.info.actuator_ids
            for _ in range(self.decimation):
                tau = self.action_term.substep(self.sim.qpos[:, qa], self.sim.qvel[:, va], self.sim.qfrc_bias[:, va])
                self.sim.ctrl[:, ids] = tau.to(self.sim.ctrl.dtype)
                f = self.sim.step(1)
                faults = f if faults is None else {k: faults[k] | f[k] for k in f}
        elif rz is not None and rz.cfg.action_latency_steps is not None:
            old = self.sim.ctrl.clone()
            self.action_term.apply(self.sim.ctrl)
            faults = self.sim.step_with_latency(self.decimation, rz.latency_steps, old, self.sim.ctrl.clone())
        else:
            self.action_term.apply(self.sim.ctrl)
            faults = self.sim.step(self.decimation)
        if rz is not None:
            rz.push(self.step_dt)

        self.episode_length_buf += 1
        self.state = EnvState.read(self.sim, self.info, self.state.joint_vel, self.step_dt)
        fault = self._detect_faults(faults)
        self.air_time.update(self.state.foot_contact, self.step_dt)
        self.command.update(self.step_dt, self.state.base_quat_w)

        terminated = torch.zeros(self.num_envs, dtype=torch.bool)
        time_outs = torch.zeros(self.num_envs, dtype=torch.bool)
        hits = []
        for name, func, is_time_out, params in self.termination_terms:
            hit = func(self, **params)
            hits.append(hit)
            if is_time_out:
                time_outs |= hit
            else:
                terminated |= hit
        # a faulted env is restarted as a truncation: nothing the policy did, nothing to learn from
        terminated &= ~fault
        time_outs |= fault
        self.terminated = terminated
        reward = self.reward_manager.compute(self)
        reward[fault] = 0.0

        dones = terminated | time_outs
        ids = torch.nonzero(dones).flatten()
        final_obs = None
        if self.return_final_obs and len(ids):  # the gymnasium face reports the last obs of ended episodes
            final_obs = self.obs_manager.compute(self)
        log = self._reset_envs(ids)
        if len(ids):  # fraction of the ending episodes that each term ended
            ended = torch.stack(hits)[:, ids].float().mean(1).tolist()
            for (name, *_), frac in zip(self.termination_terms, ended):
                log[f"Episode_Termination/{name}"] = frac
        err = self.command.vel - torch.cat([self.state.base_lin_vel_b[:, :2], self.state.base_ang_vel_b[:, 2:]], 1)
        log["Metrics/lin_vel_error_m_s"] = torch.linalg.norm(err[:, :2], dim=1).mean().item()
        log["Metrics/ang_vel_error_rad_s"] = err[:, 2].abs().mean().item()
        for cause, n in self.fault_counts.items():
            log[f"Faults/{cause}"] = float(n)
        if len(ids):
            self.state = EnvState.read(self.sim, self.info, None, self.step_dt)  # joint_acc 0: no previous step
        self.history.push(self, ids)
        self._obs = self.obs_manager.compute(self)
        if self.recorder is not None:  # a training-time video (Runner.video_every)
            self.recorder.log_step()
            self.recorder_steps_left -= 1
            if self.recorder_steps_left <= 0:
                self.recorder.close()
                self.recorder = None
        extras = {"time_outs": time_outs.to(self.device), "log": log, "terminated": terminated}
        if final_obs is not None:
            extras["final_obs"] = final_obs
        return self.get_observations(), reward.to(self.device), dones.to(self.device), extras

    # ------------------------------------------------------------------ internals
    def _detect_faults(self, faults: dict) -> torch.Tensor:
        qpos, qvel = self.sim.qpos, self.sim.qvel
        speed = qvel.abs().amax(1)  # NaN propagates through amax
        faults["non_finite"] = ~(torch.isfinite(qpos.sum(1)) & torch.isfinite(speed))
        faults["runaway_velocity"] = speed > self._max_speed
        masks = torch.stack(list(faults.values()))
        any_fault = masks.any(0)
        if any_fault.any():
            for cause, n in zip(faults, masks.sum(1).tolist()):
                if n:
                    self.fault_counts[cause] = self.fault_counts.get(cause, 0) + n
            # sanitize what terms will read this step; the env is reset right after
            for name in ("base_pos_w", "base_quat_w", "base_lin_vel_w", "base_lin_vel_b", "base_ang_vel_b",
                         "projected_gravity_b", "joint_pos", "joint_vel", "joint_acc", "joint_torque",
                         "foot_pos_w", "foot_force_w"):
                t = getattr(self.state, name)
                t[any_fault] = 0.0
            self.state.base_quat_w[any_fault, 0] = 1.0
        return any_fault

    def _reset_envs(self, ids: torch.Tensor) -> dict:
        log = {}
        if len(ids) == 0:
            return log
        log.update(self.reward_manager.reset(ids, self._episode_length_s))
        if self.curriculum is not None:
            if self._started:
                walked = torch.linalg.norm(self.state.base_pos_w[ids, :2] - self.spawn_origins_w[ids, :2], dim=1)
                asked = torch.linalg.norm(self.command.vel[ids, :2], dim=1) * self._episode_length_s
                self.curriculum.update(ids, walked, asked)
            self.spawn_origins_w[ids] = self.curriculum.origin(ids)
            for t, lvl in self.curriculum.mean_level_by_type().items():
                log[f"Curriculum/level_{t}"] = lvl
        if self.randomization is not None:
            self.randomization.reset(ids)
        qpos, qvel = events.reset_robot(self, ids)
        self.sim.reset(ids.numpy(), qpos, qvel)
        self.sim.ctrl[ids] = 0.0
        if not self.action_term.torque_mode:  # position actuators hold the homing pose until the first action
            self.sim.ctrl[ids[:, None], torch.as_tensor(self.info.actuator_ids)] = torch.as_tensor(
                self.info.default_joint_pos).to(self.sim.ctrl.dtype)
        self.action_term.reset(ids)
        self.air_time.reset(ids)
        for sensor in self.sensors.values():  # per-episode sensor state (height-map offsets)
            if hasattr(sensor, "reset"):
                sensor.reset(ids)
        self.command.resample(ids)
        self.episode_length_buf[ids] = 0
        return log

    def state_dict(self) -> dict:
        """What a checkpoint must carry to resume this env's schedule (curricula join here)."""
        s = {"episode_length_buf": self.episode_length_buf.clone()}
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

    def close(self) -> None:
        pass
