"""`sim2sim` on a policy that is not asked for velocities: its own task, as `evaluate` runs it in the training env.

goal        a goal policy (its export's command.goal): fixed goals goal_distance_m away in goal_directions
            bearings around each robot's heading (eval/goal.py); success = within reach_radius_m of the goal in
            goal_time_limit_s, before any fall
directions  a direction-bits policy (command.directions): each bit held for episode_length_s
            (eval/directions.py); success = direction_min_progress_m along the bit's direction in the
            episode's frame, heading within direction_max_heading_drift_deg, no fall

The velocity scenarios (velocity_grid, robustness, stairs) are refused for these policies in one line: their
tracking errors would score a command the policy never reads.
"""

from __future__ import annotations

import math

import numpy as np

from locomotion.deploy.observations import yaw_of
from locomotion.errors import ConfigError
from locomotion.progress import Progress

DIRECTIONS = ("forward", "backward", "left", "right")  # the direction bits' order (terms/commands.py)
_DIRECTION_B = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])
VELOCITY_SCENARIOS = ("velocity_grid", "robustness", "stairs_up", "stairs_down")


def policy_task(meta: dict) -> str:
    """The scenario a policy's own task is judged by: goal, directions or velocity_grid."""
    c = meta.get("command") or {}
    if c.get("goal"):
        return "goal"
    if c.get("directions"):
        return "directions"
    return "velocity_grid"


def scenario_for(meta: dict, scenario: str | None) -> str:
    """scenario, or the policy's own when None; a velocity scenario for a goal or direction policy refused."""
    own = policy_task(meta)
    if scenario is None:
        return own
    if own != "velocity_grid" and scenario in VELOCITY_SCENARIOS:
        raise ConfigError(
            "scenario",
            f"{scenario} scores velocity commands, and this is a {own} policy (it reads no velocity command): "
            f"give scenario={own} (or leave scenario out)",
        )
    if scenario != own and scenario in ("goal", "directions"):
        raise ConfigError("scenario", f"{scenario} needs a {scenario} policy; this one's task is {own}")
    return scenario


def goal(policy, cfg, sim_of) -> dict:
    """sim_of(n) -> a Sim2Sim of n robots (the scenario's physics)."""
    sim = sim_of(cfg.envs_per_command)
    n, k = sim.n, int(cfg.goal_directions)
    radius = float(policy.meta["command"]["goal"]["reach_radius_m"])
    rng = np.random.default_rng(cfg.seed)
    yaw = (2 * rng.random(n) - 1) * math.pi
    sim.episode_length_s = cfg.goal_time_limit_s  # the time-left observation counts down the limit
    for i in range(n):
        sim.place(i, (0.0, 0.0), float(yaw[i]))
    bearing = yaw + 2 * math.pi * (np.arange(n) % k) / k
    sim.goal_w[:] = cfg.goal_distance_m * np.stack([np.cos(bearing), np.sin(bearing)], 1)
    t_goal, fell = np.full(n, math.nan), np.zeros(n, bool)
    path, prev = np.zeros(n), sim.state["base_pos_w"][:, :2].copy()
    steps = round(cfg.goal_time_limit_s / sim.control_dt)
    progress = Progress("sim2sim goal", steps, unit=f"steps of {n} robots")
    for t in range(steps):
        progress.update(t)
        walking = np.isnan(t_goal) & ~sim.fallen
        fell |= sim.step(np.zeros((n, 3))) & walking
        xy = sim.state["base_pos_w"][:, :2]
        path += np.linalg.norm(xy - prev, axis=1) * walking
        prev = xy.copy()
        reached = walking & ~sim.fallen & (np.linalg.norm(sim.goal_w - xy, axis=1) < radius)
        t_goal[reached] = (t + 1) * sim.control_dt
    ok = ~np.isnan(t_goal)
    row = {
        "row": "flat",
        "success_rate": float(ok.mean()),
        "success_rate_per_direction": [float(ok[np.arange(n) % k == i].mean()) for i in range(min(k, n))],
        "fall_rate": float(fell.mean()),
        "time_to_goal_s": float(t_goal[ok].mean()) if ok.any() else math.nan,
        "path_over_straight": float((path[ok] / cfg.goal_distance_m).mean()) if ok.any() else math.nan,
        "robots": n,
        "goal_distance_m": cfg.goal_distance_m,
        "time_limit_s": cfg.goal_time_limit_s,
    }
    return {"rows": [row], "physics": sim.physics}


def directions(policy, cfg, sim_of) -> dict:
    names = list(policy.meta["command"]["directions"])
    m = cfg.envs_per_command
    sim = sim_of(m * len(names))
    n = sim.n
    yaw0 = (2 * np.random.default_rng(cfg.seed).random(n) - 1) * math.pi
    for i in range(n):
        sim.place(i, (0.0, 0.0), float(yaw0[i]))
    index = np.repeat([DIRECTIONS.index(d) for d in names], m)
    sim.direction[:] = index
    c, s = np.cos(yaw0), np.sin(yaw0)
    b = _DIRECTION_B[index]
    direction_w = np.stack([c * b[:, 0] - s * b[:, 1], s * b[:, 0] + c * b[:, 1]], 1)
    fell, prog = np.zeros(n, bool), np.zeros(n)
    prev, yaw_last = sim.state["base_pos_w"][:, :2].copy(), yaw0.copy()
    steps = round(cfg.episode_length_s / sim.control_dt)
    progress = Progress("sim2sim directions", steps, unit=f"steps of {n} robots")
    for t in range(steps):
        progress.update(t)
        alive = ~sim.fallen
        fell |= sim.step(np.zeros((n, 3)))
        alive &= ~sim.fallen
        xy = sim.state["base_pos_w"][:, :2]
        prog += ((xy - prev) * direction_w).sum(1) * alive
        prev = xy.copy()
        yaw_last = np.where(alive, yaw_of(sim.state["base_quat_w"]), yaw_last)
    drift_deg = np.abs(np.degrees((yaw_last - yaw0 + math.pi) % (2 * math.pi) - math.pi))
    ok = ~fell & (prog >= cfg.direction_min_progress_m) & (drift_deg <= cfg.direction_max_heading_drift_deg)
    rows = []
    for i, name in enumerate(names):
        sl = slice(i * m, (i + 1) * m)
        rows.append(
            {
                "direction": name,
                "success_rate": float(ok[sl].mean()),
                "fall_rate": float(fell[sl].mean()),
                "progress_m": float(prog[sl].mean()),
                "heading_drift_deg": float(drift_deg[sl].mean()),
                "robots": m,
            }
        )
    summary = {k: float(np.mean([r[k] for r in rows])) for k in ("success_rate", "fall_rate", "progress_m")}
    return {"rows": rows, "summary": summary, "physics": sim.physics}
