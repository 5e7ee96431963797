"""`evaluate scenario=directions`: a direction-bits policy (seed 003: task.commands.directions) with each bit held
for a whole episode, flat ground, no death wall (it ends slow episodes; here the walk itself is measured).

Per direction: success = before any end of the episode, the robot covered direction_min_progress_m along the
commanded direction (the episode's frame: its heading at the start) with its heading within
direction_max_heading_drift_deg of the start; falls; progress; heading drift; and the gait: each leg's
ground-contact fraction and the tripod index (fraction of swing steps where one tripod stands alone).
"""

from __future__ import annotations

import copy
import math

import torch
from tensordict import TensorDict

from locomotion import math as lm
from locomotion.eval.envs import eval_env
from locomotion.eval.velocity_grid import tripod_steps
from locomotion.learn.io.policy import reset_policy
from locomotion.learn.io.replay import reset_done_envs
from locomotion.terms.commands import DIRECTIONS


def _env(train_cfg, cfg, n: int):
    tc = copy.deepcopy(train_cfg)
    tc.task.commands.direction_change_prob = 0.0
    tc.task.terminations = {k: v for k, v in tc.task.terminations.items() if (v.func or k) != "death_wall"}
    return eval_env(tc, num_envs=n, duration_s=cfg.episode_length_s, seed=cfg.seed, threads=cfg.num_threads)


def evaluate_directions(policy, train_cfg, cfg) -> dict:
    names = train_cfg.task.commands.directions
    if names is None:
        raise ValueError("scenario=directions needs a policy trained with task.commands.directions")
    m = cfg.envs_per_command
    env = _env(train_cfg, cfg, m * len(names))
    n = env.num_envs
    yaw0 = (2 * torch.rand(n, generator=torch.Generator().manual_seed(cfg.seed)) - 1) * math.pi
    env.place(torch.arange(n), env.spawn_origins_w[:, :2].clone(), yaw0)
    index = torch.tensor([DIRECTIONS.index(d) for d in names]).repeat_interleave(m)
    env.command.set_directions(index, yaw0)
    obs = TensorDict(env.obs_manager.compute(env), batch_size=[n])  # the fixed bits, seen from the first step
    reset_policy(policy)
    ended, fell = torch.zeros(n, dtype=torch.bool), torch.zeros(n, dtype=torch.bool)
    progress, steps, tripod, swinging = torch.zeros(n), torch.zeros(n), torch.zeros(n), torch.zeros(n)
    contact = torch.zeros(n, env.info.num_legs)
    yaw_last = yaw0.clone()
    prev_xy = env.state.base_pos_w[:, :2].clone()
    with torch.inference_mode():
        for _ in range(int(round(cfg.episode_length_s / env.step_dt))):
            obs, _, done, extras = env.step(policy(obs))
            reset_done_envs(policy, done)
            fell |= done & extras["terminated"] & ~ended
            alive = ~ended & ~done  # this step's state is the episode's (a done env has restarted)
            ended |= done
            s = env.state
            xy = s.base_pos_w[:, :2]
            progress += ((xy - prev_xy) * env.command.direction_w).sum(1) * alive
            prev_xy = xy.clone()
            yaw_last = torch.where(alive, lm.yaw_from_quat(s.base_quat_w), yaw_last)
            contact += s.foot_contact.float() * alive[:, None]
            if env.info.num_legs == 6:
                alternating, swing = tripod_steps(s.foot_contact)
                tripod += alternating.float() * alive
                swinging += swing.float() * alive
            steps += alive.float()
    drift_deg = torch.rad2deg(lm.wrap_to_pi(yaw_last - yaw0)).abs()
    ok = ~ended & (progress >= cfg.direction_min_progress_m) & (drift_deg <= cfg.direction_max_heading_drift_deg)
    rows = []
    for i, name in enumerate(names):
        sl = slice(i * m, (i + 1) * m)
        k = steps[sl].sum().clamp(min=1)
        sw = swinging[sl].sum()
        rows.append(
            {
                "direction": name,
                "success_rate": ok[sl].float().mean().item(),
                "fall_rate": fell[sl].float().mean().item(),
                "progress_m": progress[sl].mean().item(),
                "heading_drift_deg": drift_deg[sl].mean().item(),
                "contact_fraction": (contact[sl].sum(0) / k).tolist(),
                "tripod_index": (tripod[sl].sum() / sw).item() if sw > 0 else math.nan,
                "envs": m,
            }
        )
    summary = {k: sum(r[k] for r in rows) / len(rows) for k in ("success_rate", "fall_rate", "progress_m")}
    settings = {
        "min_progress_m": cfg.direction_min_progress_m,
        "max_heading_drift_deg": cfg.direction_max_heading_drift_deg,
    }
    return {"scenario": "directions", "rows": rows, "summary": summary, "settings": settings}


def format_table(result) -> str:
    c = result["settings"]
    lines = [
        f"scenario: directions (success: {c['min_progress_m']:g} m along the bit's direction, heading within "
        f"{c['max_heading_drift_deg']:g} deg, no fall)",
        "| direction | success | falls | progress (m) | heading drift (deg) | contact fraction per leg | tripod index | envs |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in result["rows"]:
        legs = " ".join(f"{a:.2f}" for a in r["contact_fraction"])
        tri = "-" if math.isnan(r["tripod_index"]) else f"{r['tripod_index']:.2f}"
        lines.append(
            f"| {r['direction']} | {100 * r['success_rate']:.1f} % | {100 * r['fall_rate']:.1f} % | {r['progress_m']:.2f} "
            f"| {r['heading_drift_deg']:.1f} | {legs} | {tri} | {r['envs']} |"
        )
    return "\n".join(lines)
