"""The velocity grid: a checkpoint on a fixed grid of commands, training noise off, 20 s episodes; a table
of tracking errors, fall rate, |torque|, cost of transport and per-foot air-time fraction."""

from __future__ import annotations

import math

import numpy as np
import torch

from locomotion.deploy.commands import VELOCITY_GRID, scaled_grid
from locomotion.eval.envs import eval_env
from locomotion.learn.io.policy import reset_policy
from locomotion.learn.ppo.ppo import TrainCfg
from locomotion.learn.io.replay import reset_done_envs
from locomotion.progress import Progress


TRIPODS = ((0, 2, 4), (1, 3, 5))  # a hexapod's legs L1 L2 L3 R1 R2 R3: {L1, L3, R2} and {L2, R1, R3}


def tripod_steps(contact: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """contact (N, 6) -> (one tripod in stance and the other in the air, some foot in the air), each (N,)."""
    a, b = (contact[:, list(t)] for t in TRIPODS)
    alternating = (a.all(1) & ~b.any(1)) | (b.all(1) & ~a.any(1))
    return alternating, ~contact.all(1)


def velocity_grid(train_cfg: TrainCfg, lin_scale: float | None = None) -> list:
    """The grid (deploy/commands.py, shared with sim2sim) scaled into the trained command range."""
    c = train_cfg.task.commands
    return scaled_grid(c.lin_vel_x, c.ang_vel_z, lin_scale)


def grid_from_cfg(policy, train_cfg: TrainCfg, cfg, **kw) -> dict:
    """evaluate_velocity_grid with an EvaluateCfg's grid settings (robots per command, episode, settle time,
    threads, seed, command scale, height noise); kw: randomization, push_m_s."""
    return evaluate_velocity_grid(
        policy,
        train_cfg,
        envs_per_command=cfg.envs_per_command,
        episode_length_s=cfg.episode_length_s,
        settle_s=cfg.settle_s,
        num_threads=cfg.num_threads,
        seed=cfg.seed,
        commands=velocity_grid(train_cfg, cfg.command_scale),
        height_noise_scale=cfg.height_noise_scale,
        **kw,
    )


def evaluate_velocity_grid(
    policy,
    train_cfg: TrainCfg,
    *,
    envs_per_command: int = 32,
    episode_length_s: float = 20.0,
    settle_s: float = 1.0,
    num_threads: int = 0,
    seed: int = 1,
    commands=VELOCITY_GRID,
    height_noise_scale: float = 1.0,
    randomization=None,
    push_m_s: float | None = None,
) -> dict:
    """Tracking errors, falls, torque, cost of transport and air time per command; training noise off, a
    student's height noise at height_noise_scale; randomization (a RandomizationCfg) replaces the training one
    when given. A robot is read until its first end: a fall (a termination) or another end (a simulation
    fault, out_of_terrain), never its restart. The metrics average over the robots that never ended
    (`lin_vel_error_m_s`, ...), and over every robot until its end (`..._all`). push_m_s: each robot is
    pushed once while walking, at a random time in [settle_s + 1, episode_length_s - PUSH_WINDOW_S] s, in a
    random horizontal direction; `push_fall_rate` counts the falls within PUSH_WINDOW_S of the push."""
    m = envs_per_command
    env = eval_env(
        train_cfg,
        num_envs=m * len(commands),
        duration_s=episode_length_s,
        seed=seed,
        threads=num_threads,
        height_noise_scale=height_noise_scale,
        randomization=randomization,
    )
    cmd = torch.tensor([c[1:] for c in commands], dtype=torch.float32).repeat_interleave(m, 0)
    env.command.set(cmd)
    obs = env.get_observations()
    reset_policy(policy)
    steps, settle = int(round(episode_length_s / env.step_dt)), int(round(settle_s / env.step_dt))
    n = env.num_envs
    fell, ended = torch.zeros(n, dtype=torch.bool), torch.zeros(n, dtype=torch.bool)
    fell_at = torch.full((n,), -1)  # the step of the fall
    push_at, push_dir = (
        _push_schedule(n, steps, env.step_dt, settle_s=settle_s, seed=seed) if push_m_s else (None, None)
    )
    lin_err, yaw_err, speed, power, torque, read = (torch.zeros(n) for _ in range(6))
    air = torch.zeros(n, env.info.num_legs)
    tripod, swinging = torch.zeros(n), torch.zeros(n)  # a hexapod's alternating-tripod steps, and steps with a swing
    progress = Progress(f"velocity grid, {n} robots", steps, unit="steps")
    with torch.inference_mode():
        for t in range(steps):
            progress.update(t)
            if push_at is not None and push_dir is not None:
                due = torch.nonzero((push_at == t) & ~ended).flatten()
                v = env.info.base_qvel_adr
                env.sim.qvel[due, v : v + 2] += (float(push_m_s or 0.0) * push_dir[due]).double()
            obs, _, done, extras = env.step(policy(obs))
            reset_done_envs(policy, done)
            fell_now = done & extras["terminated"] & ~ended
            fell |= fell_now
            fell_at[fell_now] = t
            ended |= done  # the eval env has no time-out inside the rollout: any end is early
            env.command.set(cmd)  # resets resample commands; keep the grid fixed
            if t < settle:
                continue
            s = env.state
            ok = ~ended  # this episode's state, not a restart's
            lin_err += torch.linalg.norm(s.base_lin_vel_b[:, :2] - cmd[:, :2], dim=1) * ok
            yaw_err += (s.base_ang_vel_b[:, 2] - cmd[:, 2]).abs() * ok
            speed += torch.linalg.norm(s.base_lin_vel_b[:, :2], dim=1) * ok
            power += (s.joint_torque * s.joint_vel).abs().sum(1) * ok
            torque += s.joint_torque.abs().mean(1) * ok
            air += (~s.foot_contact).float() * ok[:, None]
            read += ok.float()
            if env.info.num_legs == 6:
                alternating, swing = tripod_steps(s.foot_contact)
                tripod += alternating.float() * ok
                swinging += swing.float() * ok
    rows = []
    weight = env.info.total_mass_kg * 9.81
    nan = float("nan")
    for i, (name, vx, vy, wz) in enumerate(commands):
        sl = slice(i * m, (i + 1) * m)
        kept = ~ended[sl]  # the robots that never ended: numerator and denominator alike
        k = float(read[sl][kept].sum())
        mean_kept = lambda x, sl=sl, kept=kept, k=k: float(x[sl][kept].sum()) / k if k else nan
        mean_all = lambda x, sl=sl: float(x[sl].sum()) / float(read[sl].sum()) if float(read[sl].sum()) else nan

        v = mean_kept(speed)
        rows.append(
            {
                "command": name,
                "vx": vx,
                "vy": vy,
                "yaw_rate": wz,
                "lin_vel_error_m_s": mean_kept(lin_err),
                "yaw_rate_error_rad_s": mean_kept(yaw_err),
                "lin_vel_error_all_m_s": mean_all(lin_err),
                "yaw_rate_error_all_rad_s": mean_all(yaw_err),
                "fall_rate": fell[sl].float().mean().item(),
                "other_end_rate": (ended[sl] & ~fell[sl]).float().mean().item(),
                "completed_rate": kept.float().mean().item(),
                "mean_abs_torque_Nm": mean_kept(torque),
                "cost_of_transport": mean_kept(power) / (weight * v) if k and v > 0.05 else nan,
                "air_time_fraction": (air[sl][kept].sum(0) / k).tolist() if k else [nan] * env.info.num_legs,
            }
        )
        if push_at is not None:
            rows[-1]["push_fall_rate"] = _push_falls(fell, fell_at, push_at, dt=env.step_dt)[sl].float().mean().item()
        if env.info.num_legs == 6:  # fraction of the steps with a foot in the air where one tripod stands alone
            sw = float(swinging[sl][kept].sum())
            rows[-1]["tripod_index"] = float(tripod[sl][kept].sum()) / sw if sw else nan
    moving = [r for r in rows if abs(r["vx"]) <= 1.0 and (r["vx"], r["vy"]) != (0.0, 0.0)] or rows
    summary = {  # NaN if every env of some command ended: then the fall rate is the story
        "lin_vel_error_m_s": float(np.mean([r["lin_vel_error_m_s"] for r in moving])),
        "yaw_rate_error_rad_s": float(np.mean([r["yaw_rate_error_rad_s"] for r in rows])),
        "lin_vel_error_all_m_s": float(np.mean([r["lin_vel_error_all_m_s"] for r in moving])),
        "yaw_rate_error_all_rad_s": float(np.mean([r["yaw_rate_error_all_rad_s"] for r in rows])),
        "fall_rate": float(fell.float().mean().item()),
        "other_end_rate": float((ended & ~fell).float().mean().item()),
        "completed_rate": float((~ended).float().mean().item()),
        "envs": n,
        "episode_length_s": episode_length_s,
        "errors_over": "robots that never ended (_all: every robot until its end)",
    }
    if push_at is not None:
        summary["push_m_s"] = push_m_s
        summary["push_fall_rate"] = _push_falls(fell, fell_at, push_at, dt=env.step_dt).float().mean().item()
    return {"rows": rows, "summary": summary}


PUSH_WINDOW_S = 3.0  # a fall this soon after a push is the push's


def _push_schedule(n: int, steps: int, dt: float, *, settle_s: float, seed: int):
    """Each robot's push step and unit direction (world frame), from their own generator (the env's draws
    stay as without pushes)."""
    g = torch.Generator().manual_seed(10_000 + seed)
    lo, hi = settle_s + 1.0, steps * dt - PUSH_WINDOW_S
    if hi <= lo:
        raise ValueError(f"an episode of {steps * dt:g} s has no room for a push and {PUSH_WINDOW_S:g} s after it")
    at = ((lo + (hi - lo) * torch.rand(n, generator=g)) / dt).long()
    angle = 2 * math.pi * torch.rand(n, generator=g)
    return at, torch.stack([torch.cos(angle), torch.sin(angle)], 1)


def _push_falls(fell, fell_at, push_at, *, dt: float) -> torch.Tensor:
    return fell & (fell_at >= push_at) & (fell_at <= push_at + int(round(PUSH_WINDOW_S / dt)))


def format_table(result) -> str:
    head = (
        "| command | lin err (m/s) | yaw err (rad/s) | lin / yaw err, every robot until its end | falls "
        "| other ends | walking at the end | mean abs torque (N m) | CoT | air-time fraction per foot |"
    )
    lines = [head, "|---|---|---|---|---|---|---|---|---|---|"]
    for r in result["rows"]:
        air = " ".join(f"{a:.2f}" for a in r["air_time_fraction"])
        if "tripod_index" in r:  # a hexapod
            air += f" (tripod {r['tripod_index']:.2f})"
        cot = "-" if math.isnan(r["cost_of_transport"]) else f"{r['cost_of_transport']:.2f}"
        lines.append(
            f"| {r['command']} | {r['lin_vel_error_m_s']:.3f} | {r['yaw_rate_error_rad_s']:.3f} | "
            f"{r['lin_vel_error_all_m_s']:.3f} / {r['yaw_rate_error_all_rad_s']:.3f} | {100 * r['fall_rate']:.1f} % | "
            f"{100 * r['other_end_rate']:.1f} % | {100 * r['completed_rate']:.1f} % | "
            f"{r['mean_abs_torque_Nm']:.2f} | {cot} | {air} |"
        )
    s = result["summary"]
    lines.append(
        f"| **summary** | {s['lin_vel_error_m_s']:.3f} | {s['yaw_rate_error_rad_s']:.3f} | "
        f"{s['lin_vel_error_all_m_s']:.3f} / {s['yaw_rate_error_all_rad_s']:.3f} | {100 * s['fall_rate']:.1f} % | "
        f"{100 * s['other_end_rate']:.1f} % | {100 * s['completed_rate']:.1f} % | | | |"
    )
    lines.append("lin / yaw err: the robots that walked the whole episode; falls and other ends: of every robot")
    return "\n".join(lines)
