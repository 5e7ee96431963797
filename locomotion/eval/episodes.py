"""`evaluate scenario=episodes`: the policy in its own training env (terrain, randomization, commands drawn as
in training, the training's episode length and terminations), one episode per robot, and what seed 001's
findings are about: the return, falls, forward pitch, drift off the straight line, jerkiness, torque and
which feet touch the ground. Training observation noise off, as in every scenario.

Each robot is followed until its first end (a fall or the time-out); the env restarts it, the restart is not
read.
"""

from __future__ import annotations

import copy
import math

import torch

from locomotion import math as lm
from locomotion.env import LocomotionEnv
from locomotion.learn.io.policy import reset_policy
from locomotion.learn.io.replay import reset_done_envs


def _mean(x: torch.Tensor, n: torch.Tensor) -> float:
    return float(x.sum() / n.sum()) if n.sum() > 0 else math.nan


def evaluate_episodes(policy, train_cfg, cfg) -> dict:
    tc = copy.deepcopy(train_cfg)
    tc.num_envs, tc.seed, tc.sim.num_threads = cfg.envs_per_command, cfg.seed, cfg.num_threads
    env = LocomotionEnv(tc)
    env.set_observation_noise(False)
    n, dt = env.num_envs, env.step_dt
    steps = int(math.ceil(tc.task.episode_length_s / dt))
    running = torch.ones(n, dtype=torch.bool)
    fell = torch.zeros(n, dtype=torch.bool)
    ret, t_end = torch.zeros(n), torch.zeros(n)
    sums = {k: torch.zeros(n) for k in ("vx", "vx_err", "pitch", "abs_roll", "action_rate", "torque", "power")}
    contact = torch.zeros(n, env.info.num_legs)
    count = torch.zeros(n)  # steps read per robot
    max_pitch = torch.full((n,), -math.inf)
    start_xy = env.state.base_pos_w[:, :2].clone()
    yaw0 = lm.yaw_from_quat(env.state.base_quat_w)
    fwd = torch.stack([torch.cos(yaw0), torch.sin(yaw0)], 1)
    left = torch.stack([-torch.sin(yaw0), torch.cos(yaw0)], 1)
    along, across = torch.zeros(n), torch.zeros(n)
    prev_action = torch.zeros(n, env.action_term.dim)
    obs = env.get_observations()
    reset_policy(policy)
    with torch.inference_mode():
        for k in range(steps):
            obs, rew, done, extras = env.step(policy(obs))
            reset_done_envs(policy, done)
            alive = running & ~done  # the state read below is this episode's, not a restart's
            ret += rew * running
            t_end = torch.where(running, (k + 1) * dt, t_end)
            fell |= running & done & extras["terminated"]
            s, a = env.state, env.action_term.action
            rp = lm.roll_pitch_from_quat(s.base_quat_w)
            vx = s.base_lin_vel_b[:, 0]
            for key, v in (
                ("vx", vx),
                ("vx_err", (vx - env.command.vel[:, 0]).abs()),
                ("pitch", rp[:, 1]),
                ("abs_roll", rp[:, 0].abs()),
                ("action_rate", (a - prev_action).abs().mean(1)),
                ("torque", s.joint_torque.abs().mean(1)),
                ("power", (s.joint_torque * s.joint_vel).abs().sum(1)),
            ):
                sums[key] += v * alive
            contact += s.foot_contact.float() * alive[:, None]
            count += alive.float()
            max_pitch = torch.where(alive, torch.maximum(max_pitch, rp[:, 1]), max_pitch)
            d = s.base_pos_w[:, :2] - start_xy
            along = torch.where(alive, (d * fwd).sum(1), along)
            across = torch.where(alive, (d * left).sum(1), across)
            prev_action = a.clone()
            running &= ~done
    ok = count > 0
    moved = along > 0.5  # drift per metre needs some distance along the start heading
    deg = 180.0 / math.pi
    return {
        "scenario": "episodes",
        "envs": n,
        "episode_length_s": tc.task.episode_length_s,
        "return": float(ret.mean()),
        "episode_s": float(t_end.mean()),
        "fall_rate": float(fell.float().mean()),
        "forward_speed_m_s": _mean(sums["vx"], count),
        "speed_error_m_s": _mean(sums["vx_err"], count),  # |v_x - commanded v_x|, base frame
        "mean_pitch_deg": _mean(sums["pitch"], count) * deg,  # + nose down (forward pitch)
        "max_pitch_deg": float(max_pitch[ok].mean()) * deg if ok.any() else math.nan,
        "mean_abs_roll_deg": _mean(sums["abs_roll"], count) * deg,
        "progress_m": float(along.mean()),
        "drift_per_m": float((across[moved].abs() / along[moved]).mean()) if moved.any() else math.nan,
        "action_rate": _mean(sums["action_rate"], count),  # mean |a_t - a_(t-1)| per joint, clipped action units
        "mean_abs_torque_Nm": _mean(sums["torque"], count),
        "mech_power_W": _mean(sums["power"], count),
        "contact_fraction": (contact.sum(0) / count.sum().clamp(min=1)).tolist(),  # per foot, robot's leg order
    }


def format_table(result) -> str:
    keys = (
        "return",
        "episode_s",
        "fall_rate",
        "forward_speed_m_s",
        "speed_error_m_s",
        "mean_pitch_deg",
        "max_pitch_deg",
        "drift_per_m",
        "action_rate",
        "mean_abs_torque_Nm",
    )
    lines = [f"episodes in the training env ({result['envs']} robots, {result['episode_length_s']} s):"]
    lines += [f"  {k}: {result[k]:.4g}" for k in keys]
    lines.append("  contact_fraction: " + " ".join(f"{c:.2f}" for c in result["contact_fraction"]))
    return "\n".join(lines)
