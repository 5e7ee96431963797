"""Terrain scenarios for `evaluate`: stairs up and down, fractal, blocks, pushes, a friction sweep.

Each row of a scenario (a step height, a difficulty, a push, a friction) builds its own small world,
places M robots, commands them forward at speed_m_s while a heading controller holds their spawn
heading (what a joystick operator does), and reports the success rate, fall rate, lin-vel tracking
error and time to the goal. Training noise and domain randomization are off unless the row sets them.

  stairs_up    spawn 0.3 m outside a pyramid_stairs tile facing its centre; success: the base is over
               the top platform within stairs_time_limit_s (default 10 s), without falling
  stairs_down  spawn on the top platform facing out; success: the base is back on the ground level
               within stairs_time_limit_s (default episode_length_s, 20 s), without falling
  fractal      3 x 3 tiles of the fractal type at each difficulty; success: no fall in episode_length_s
  blocks       the same on discrete_blocks
  push         flat ground, walking; at push_at_s a lateral base-velocity kick of each magnitude;
               success: no fall in episode_length_s
  friction     fractal at difficulty 1 with every contact's friction set to each value; success: no fall
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

import torch
from omegaconf import OmegaConf

from locomotion import math as lm
from locomotion.env import LocomotionEnv
from locomotion.eval.envs import eval_env
from locomotion.envcfg import CONF_DIR, TerrainSchema, to_typed
from locomotion.eval.config import STAIRS_UP_TIME_LIMIT_S, EvaluateCfg
from locomotion.ground import ground_height_m
from locomotion.learn.policy import reset_policy
from locomotion.learn.ppo import TrainCfg
from locomotion.learn.replay import reset_done_envs
from locomotion.terms.randomization import RandomizationCfg

TERRAIN_SCENARIOS = ("stairs_up", "stairs_down", "fractal", "blocks", "push", "friction")
HEADING_GAIN = 1.0  # commanded yaw rate (rad/s) per rad of heading error
STAIRS_SPAWN_OUTSIDE_M = 0.3  # stairs_up spawns this far outside the tile edge
PUSH_AT_S = 3.0


def terrain_preset(name: str) -> TerrainSchema:
    """conf/terrain/<name>.yaml as the typed schema."""
    node = OmegaConf.merge(OmegaConf.structured(TerrainSchema), OmegaConf.load(CONF_DIR / "terrain" / f"{name}.yaml"))
    return to_typed(node)


def _tile_cfg(
    train_cfg: TrainCfg, kind: str, difficulty: float, *, params: dict | None = None, tiles: int = 1
) -> TerrainSchema:
    """A tiles x tiles grid of one terrain type at one difficulty, with the training terrain's tile geometry
    (conf/terrain/rough.yaml's when the run trained on a plane)."""
    t = train_cfg.terrain
    if t.kind != "grid" or kind not in t.params:
        t = terrain_preset("rough")
    p = {**(t.params.get(kind) or {}), **(params or {})}
    return dataclasses.replace(
        t,
        kind="grid",
        num_rows=tiles,
        num_cols=tiles,
        border_m=4.0,
        proportions={kind: 1.0},
        params={kind: p},
        seed=7,
        curriculum=False,
        difficulty_range=[float(difficulty), float(difficulty)],
    )


def _make_env(
    train_cfg: TrainCfg,
    n: int,
    terrain: TerrainSchema | None,
    *,
    duration_s: float,
    seed: int,
    threads: int,
    friction=None,
    height_noise_scale: float = 1.0,
) -> LocomotionEnv:
    return eval_env(
        train_cfg,
        num_envs=n,
        duration_s=duration_s,
        seed=seed,
        threads=threads,
        height_noise_scale=height_noise_scale,
        randomization=RandomizationCfg(name="eval", friction=friction),
        terrain=terrain_preset("flat") if terrain is None else terrain,
    )


def _rollout(env, policy, yaw_target, *, speed_m_s, duration_s, settle_s=1.0, goal=None, on_step=None):
    """Walk forward holding yaw_target; (fell, time_to_goal_s [nan: not reached], mean lin-vel error).
    A robot that reached the goal is done: what happens to it afterwards is not counted."""
    n = env.num_envs
    fell = torch.zeros(n, dtype=torch.bool)
    t_goal = torch.full((n,), math.nan)
    err_sum, err_count = torch.zeros(n), torch.zeros(n)
    lo, hi = env.cfg.task.commands.ang_vel_z
    cmd = torch.zeros(n, 3)
    cmd[:, 0] = speed_m_s
    obs = env.get_observations()
    reset_policy(policy)
    with torch.inference_mode():
        for k in range(int(round(duration_s / env.step_dt))):
            yaw = lm.yaw_from_quat(env.state.base_quat_w)
            cmd[:, 2] = torch.clamp(HEADING_GAIN * lm.wrap_to_pi(yaw_target - yaw), lo, hi)
            env.command.set(cmd)
            if on_step is not None:
                on_step(env, k)
            obs, _, done, extras = env.step(policy(obs))
            reset_done_envs(policy, done)
            fell |= extras["terminated"] & torch.isnan(t_goal)  # after the goal, walking off the tile is no fall
            alive = ~fell
            if goal is not None:
                hit = goal(env) & alive & torch.isnan(t_goal)
                t_goal[hit] = (k + 1) * env.step_dt
            if (k + 1) * env.step_dt > settle_s:
                moving = alive & torch.isnan(t_goal)
                err = torch.linalg.norm(env.state.base_lin_vel_b[:, :2] - cmd[:, :2], dim=1)
                err_sum += err * moving
                err_count += moving.float()
    return fell, t_goal, err_sum / err_count.clamp(min=1), err_count > 0


def _row(name, fell, t_goal, *, err, has_err, success) -> dict:
    ok = success & ~torch.isnan(t_goal) if t_goal is not None else success
    reached = t_goal[~torch.isnan(t_goal)] if t_goal is not None else torch.zeros(0)
    return {
        "row": name,
        "success_rate": ok.float().mean().item(),
        "fall_rate": fell.float().mean().item(),
        "lin_vel_error_m_s": err[has_err].mean().item() if has_err.any() else math.nan,
        "time_to_goal_s": reached.mean().item() if len(reached) else math.nan,
        "envs": len(fell),
    }


def ground_under_base_m(env) -> torch.Tensor:
    return ground_height_m(env.terrain, env.state.base_pos_w[:, :2])


def on_top_platform(env, top_m: float, step_height_m: float) -> torch.Tensor:
    """The base is over the pyramid's top platform (its ground is within half a step of the top)."""
    return ground_under_base_m(env) > top_m - 0.5 * step_height_m


def on_ground_level(env, step_height_m: float) -> torch.Tensor:
    """The base is over ground at the pyramid's foot (below the first step's half height)."""
    return ground_under_base_m(env) < 0.5 * step_height_m


@dataclass
class _Setup:
    """What every row of a scenario shares: the policy, its training config and the EvaluateCfg's settings."""

    policy: Any
    train_cfg: Any
    envs: int
    speed_m_s: float
    seed: int
    threads: int
    height_noise_scale: float

    def make_env(self, terrain, duration_s: float, friction=None):
        return _make_env(
            self.train_cfg,
            self.envs,
            terrain,
            duration_s=duration_s,
            seed=self.seed,
            threads=self.threads,
            friction=friction,
            height_noise_scale=self.height_noise_scale,
        )


def _stairs(su: _Setup, *, up: bool, step_height_m: float, limit_s: float):
    h, m, seed = float(step_height_m), su.envs, su.seed
    terrain = _tile_cfg(su.train_cfg, "pyramid_stairs", 0.0, params={"step_height_min_m": h, "step_height_max_m": h})
    env = su.make_env(terrain, limit_s)
    assert env.terrain is not None  # a stairs tile
    centre = torch.as_tensor(env.terrain.origins_w[0, 0, :2], dtype=torch.float32)
    top_m = float(env.terrain.height_range[1])
    side = torch.arange(m) % 4  # approach from all four sides
    out = torch.stack([torch.cos(side * math.pi / 2), torch.sin(side * math.pi / 2)], 1)
    across = torch.stack([-out[:, 1], out[:, 0]], 1)
    g = torch.Generator().manual_seed(seed)
    jitter = 2 * torch.rand(m, 1, generator=g) - 1
    if up:
        r = env.terrain.tile_size_m / 2 + STAIRS_SPAWN_OUTSIDE_M
        xy, yaw = centre + r * out + 0.3 * jitter * across, side * math.pi / 2 + math.pi
    else:
        xy, yaw = centre + 0.2 * jitter * across, side * math.pi / 2
    env.place(torch.arange(m), xy, yaw.float())
    goal = (lambda e: on_top_platform(e, top_m, h)) if up else (lambda e: on_ground_level(e, h))
    fell, t_goal, err, has = _rollout(
        env, su.policy, yaw.float(), speed_m_s=su.speed_m_s, duration_s=limit_s, goal=goal
    )
    return _row(f"step_{100 * h:.0f}cm", fell, t_goal, err=err, has_err=has, success=~fell)


def _survive(su: _Setup, kind, difficulty: float, *, duration_s: float, friction=None, push=None):
    m, seed = su.envs, su.seed
    terrain = None if kind is None else _tile_cfg(su.train_cfg, kind, difficulty, tiles=3)
    env = su.make_env(terrain, duration_s, friction=None if friction is None else [friction, friction])
    g = torch.Generator().manual_seed(seed)
    yaw = (2 * torch.rand(m, generator=g) - 1) * math.pi
    centre = (
        torch.zeros(m, 2)
        if env.terrain is None
        else torch.as_tensor(env.terrain.origins_w[1, 1, :2], dtype=torch.float32).repeat(m, 1)
    )
    env.place(torch.arange(m), centre, yaw)
    on_step = None
    if push is not None:
        sign = torch.where(torch.rand(m, generator=g) < 0.5, -1.0, 1.0)
        at = int(round(PUSH_AT_S / env.step_dt))

        def kick_at_push_time(e, k):
            if k == at:  # a kick along the base's lateral axis
                y = lm.yaw_from_quat(e.state.base_quat_w)
                v = e.info.base_qvel_adr
                kick = push * sign[:, None] * torch.stack([-torch.sin(y), torch.cos(y)], 1)
                e.sim.qvel[:, v : v + 2] += kick.double()

        on_step = kick_at_push_time

    fell, _, err, has = _rollout(env, su.policy, yaw, speed_m_s=su.speed_m_s, duration_s=duration_s, on_step=on_step)
    return fell, err, has


def stairs_time_limit_s(cfg, scenario: str) -> float:
    """The stairs rollout's limit: cfg.stairs_time_limit_s, or by default 10 s up and episode_length_s down."""
    if cfg.stairs_time_limit_s is not None:
        return float(cfg.stairs_time_limit_s)
    return STAIRS_UP_TIME_LIMIT_S if scenario == "stairs_up" else float(cfg.episode_length_s)


def evaluate_scenario(policy, train_cfg: TrainCfg, scenario: str, *, cfg: EvaluateCfg) -> dict:
    """Rows for one terrain scenario; cfg: the EvaluateCfg (row values, speed, time limits, envs per row)."""
    su = _Setup(
        policy, train_cfg, cfg.envs_per_command, cfg.speed_m_s, cfg.seed, cfg.num_threads, cfg.height_noise_scale
    )
    t = cfg.episode_length_s
    rows = []
    if scenario in ("stairs_up", "stairs_down"):
        limit = stairs_time_limit_s(cfg, scenario)
        for h in cfg.step_heights_m:
            rows.append(_stairs(su, up=scenario == "stairs_up", step_height_m=h, limit_s=limit))
    elif scenario in ("fractal", "blocks"):
        kind = "fractal" if scenario == "fractal" else "discrete_blocks"
        for d in cfg.difficulties:
            fell, err, has = _survive(su, kind, d, duration_s=t)
            rows.append(_row(f"difficulty_{d:g}", fell, None, err=err, has_err=has, success=~fell))
    elif scenario == "push":
        for p in cfg.push_velocities_m_s:
            fell, err, has = _survive(su, None, 0.0, duration_s=t, push=p)
            rows.append(_row(f"push_{p:g}_m_s", fell, None, err=err, has_err=has, success=~fell))
    elif scenario == "friction":
        for mu in cfg.frictions:
            fell, err, has = _survive(su, "fractal", 1.0, duration_s=t, friction=mu)
            rows.append(_row(f"friction_{mu:g}", fell, None, err=err, has_err=has, success=~fell))
    else:
        raise ValueError(f"unknown scenario {scenario!r}; known: {', '.join(TERRAIN_SCENARIOS)}")
    summary = {
        "success_rate": sum(r["success_rate"] for r in rows) / len(rows),
        "fall_rate": sum(r["fall_rate"] for r in rows) / len(rows),
    }
    out = {"scenario": scenario, "rows": rows, "summary": summary}
    if scenario in ("stairs_up", "stairs_down"):
        out["time_limit_s"] = stairs_time_limit_s(cfg, scenario)
    return out


def format_table(result) -> str:
    limit = f" (within {result['time_limit_s']:g} s)" if "time_limit_s" in result else ""
    lines = [
        f"scenario: {result['scenario']}{limit}",
        "| row | success | falls | lin err (m/s) | time to goal (s) | envs |",
        "|---|---|---|---|---|---|",
    ]
    for r in result["rows"]:
        t = "-" if math.isnan(r["time_to_goal_s"]) else f"{r['time_to_goal_s']:.1f}"
        lines.append(
            f"| {r['row']} | {100 * r['success_rate']:.1f} % | {100 * r['fall_rate']:.1f} % | "
            f"{r['lin_vel_error_m_s']:.3f} | {t} | {r['envs']} |"
        )
    return "\n".join(lines)
