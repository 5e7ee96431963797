"""`evaluate scenario=goal`: a goal policy (task.goal) walks to fixed goals at goal_distance_m in goal_directions
directions around its heading, on flat ground or on 3 x 3 tiles of a terrain type.

Per row (a terrain, a physics pass): success = the goal reached within goal_time_limit_s before any end of the
episode; falls; time to goal; path length over the straight-line distance; the mean horizontal speed while
walking to the goal (m/s: seed 002 asks for a walk, and a gallop reaches goals too); and what exposes seal
walking (seed 002's SAC result): the mean |trunk pitch| and each foot's air-time fraction while walking there.
"""

from __future__ import annotations

import math

import torch

from locomotion import math as lm
from locomotion.eval.tiles import tile_cfg
from locomotion.learn.io.policy import reset_policy
from locomotion.learn.io.replay import reset_done_envs

GOAL_TILE_DIFFICULTY = 0.5


def _rollout(su, terrain_name: str, layout_seed: int = 7) -> dict:
    c = su.cfg
    k = int(c.goal_directions)
    terrain = (
        None
        if terrain_name == "flat"
        else tile_cfg(su.train_cfg, terrain_name, GOAL_TILE_DIFFICULTY, tiles=3, seed=layout_seed)
    )
    env = su.make_env(terrain, c.goal_time_limit_s)
    if env.goal is None:
        raise ValueError("scenario=goal needs a policy trained with task.goal")
    n = env.num_envs  # envs_per_command robots in all, the goal directions cycling over them
    g = torch.Generator().manual_seed(c.seed)
    yaw = (2 * torch.rand(n, generator=g) - 1) * math.pi
    centre = (
        torch.zeros(n, 2)
        if env.terrain is None
        else torch.as_tensor(env.terrain.origins_w[1, 1, :2]).float().repeat(n, 1)
    )
    env.place(torch.arange(n), centre, yaw)
    bearing = yaw + 2 * math.pi * (torch.arange(n) % k) / k
    start = env.state.base_pos_w[:, :2].clone()
    env.goal.place(start + c.goal_distance_m * torch.stack([torch.cos(bearing), torch.sin(bearing)], 1))
    t_goal = torch.full((n,), math.nan)
    ended = torch.zeros(n, dtype=torch.bool)
    fell = torch.zeros(n, dtype=torch.bool)
    path, pitch_sum, steps, speed_sum = torch.zeros(n), torch.zeros(n), torch.zeros(n), torch.zeros(n)
    air = torch.zeros(n, env.info.num_legs)
    prev_xy = start.clone()
    obs = env.get_observations()
    reset_policy(policy := su.policy)
    with torch.inference_mode():
        for t in range(int(round(c.goal_time_limit_s / env.step_dt))):
            obs, _, done, extras = env.step(policy(obs))
            reset_done_envs(policy, done)
            walking = ~ended & ~done & torch.isnan(t_goal)
            reached = env.goal.reached & ~ended & torch.isnan(t_goal)
            t_goal[reached] = (t + 1) * env.step_dt
            fell |= done & extras["terminated"] & torch.isnan(t_goal) & ~ended
            ended |= done
            xy = env.state.base_pos_w[:, :2]
            path += torch.linalg.norm(xy - prev_xy, dim=1) * (walking | reached)
            prev_xy = xy.clone()
            pitch_sum += lm.roll_pitch_from_quat(env.state.base_quat_w)[:, 1].abs() * walking
            air += (~env.state.foot_contact).float() * walking[:, None]
            speed_sum += torch.linalg.norm(env.state.base_lin_vel_b[:, :2], dim=1) * walking
            steps += walking.float()
    ok = ~torch.isnan(t_goal)
    per_dir = [ok[torch.arange(n) % k == i].float().mean().item() for i in range(k)]
    moving = steps.sum().clamp(min=1)
    return {
        "row": terrain_name if terrain_name == "flat" else f"{terrain_name} difficulty {GOAL_TILE_DIFFICULTY:g}",
        "success_rate": ok.float().mean().item(),
        "success_rate_per_direction": per_dir,
        "fall_rate": fell.float().mean().item(),
        "time_to_goal_s": t_goal[ok].mean().item() if ok.any() else math.nan,
        "path_over_straight": (path[ok] / c.goal_distance_m).mean().item() if ok.any() else math.nan,
        "mean_abs_pitch_deg": math.degrees((pitch_sum.sum() / moving).item()),
        "speed_m_s": (speed_sum.sum() / moving).item(),
        "air_time_fraction": (air.sum(0) / moving).tolist(),
        "envs": n,
    }


def goal_rows(su) -> list[dict]:
    """One row per terrain; a terrain's row runs once per layout seed (flat ground: once)."""
    return [_over_layouts([_rollout(su, name, s) for s in _seeds(su, name)]) for name in su.cfg.goal_terrains]


def _seeds(su, terrain_name: str) -> list[int]:
    return [7] if terrain_name == "flat" else [int(s) for s in su.cfg.layout_seeds]


def _over_layouts(rows: list[dict]) -> dict:
    """Rows of one terrain on several layouts as one: rates averaged over robots, the success spread across
    layouts, times and paths averaged over the robots that reached the goal."""
    envs = [r["envs"] for r in rows]
    total = sum(envs)

    def mean(key):  # over robots (each layout weighted by its robots; NaN layouts left out)
        pairs = [(r[key], e) for r, e in zip(rows, envs, strict=True) if not math.isnan(r[key])]
        return sum(v * e for v, e in pairs) / sum(e for _, e in pairs) if pairs else math.nan

    per_layout = [r["success_rate"] for r in rows]
    mu = sum(per_layout) / len(per_layout)
    sd = math.sqrt(sum((x - mu) ** 2 for x in per_layout) / (len(rows) - 1)) if len(rows) > 1 else 0.0
    out = {**rows[0], "envs": total, "layouts": len(rows)}
    for key in ("success_rate", "fall_rate", "time_to_goal_s", "path_over_straight", "mean_abs_pitch_deg", "speed_m_s"):
        out[key] = mean(key)
    out["success_rate_per_direction"] = [
        sum(r["success_rate_per_direction"][i] * e for r, e in zip(rows, envs, strict=True)) / total
        for i in range(len(rows[0]["success_rate_per_direction"]))
    ]
    out["air_time_fraction"] = [
        sum(r["air_time_fraction"][i] * e for r, e in zip(rows, envs, strict=True)) / total
        for i in range(len(rows[0]["air_time_fraction"]))
    ]
    out["success_rate_per_layout"], out["success_rate_std_across_layouts"] = per_layout, sd
    return out


def format_table(result) -> str:
    c = result["settings"]
    lines = [
        f"scenario: goal ({c['goal_directions']} directions at {c['goal_distance_m']:g} m, within "
        f"{c['goal_time_limit_s']:g} s)",
        "| terrain | physics | success | speed (m/s) | falls | time to goal (s) | path / straight "
        "| mean abs pitch (deg) | air-time fraction per foot | envs x layouts |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in result["rows"]:
        t = "-" if math.isnan(r["time_to_goal_s"]) else f"{r['time_to_goal_s']:.1f}"
        p = "-" if math.isnan(r["path_over_straight"]) else f"{r['path_over_straight']:.2f}"
        air = " ".join(f"{a:.2f}" for a in r["air_time_fraction"])
        lines.append(
            f"| {r['row']} | {r['randomization']} | {100 * r['success_rate']:.1f} % | {r['speed_m_s']:.2f} "
            f"| {100 * r['fall_rate']:.1f} % "
            f"| {t} | {p} | {r['mean_abs_pitch_deg']:.1f} | {air} | {r['envs'] // r['layouts']} x {r['layouts']} |"
        )
    return "\n".join(lines)
