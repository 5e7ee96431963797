"""Terrain scenarios for `evaluate`: stairs up and down, fractal, blocks, pushes, a friction sweep.

Each row of a scenario (a step height, a difficulty, a push, a friction) builds its own small world,
places M robots, commands them forward at speed_m_s while a heading controller holds their spawn
heading (what a joystick operator does), and reports the success rate, fall rate, the ends before the
goal by cause, progress, lin-vel tracking error and time to the goal (rollout.py). Rows on random tiles
run once per terrain layout (layout_seeds) and give the spread across layouts. Every row comes twice
(physics=both): nominal physics, and the policy's training randomization. Observation noise is off.

  stairs_up    spawn 0.3 m outside a pyramid_stairs tile facing its centre; success: the base is over
               the top platform within stairs_time_limit_s (default 10 s), before any end of its episode
  stairs_down  spawn on the top platform facing out; success: the base is back on the ground level
               within stairs_time_limit_s (default episode_length_s, 20 s), before any end
  fractal      3 x 3 tiles of the fractal type at each difficulty, spawn on the centre tile, random
               headings; success: min_progress_m covered along the heading before any end (traversal);
               falls over the whole episode_length_s
  blocks       the same on discrete_blocks, each heading redrawn until its path crosses a block (gaps,
               stepping_stones: the same on theirs)
  push         flat ground, walking; at push_at_s a lateral base-velocity kick of each magnitude;
               success: no end of the episode in episode_length_s
  friction     fractal at difficulty 1 with every contact's friction set to each value; traversal
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

import torch

from locomotion import math as lm
from locomotion.env import LocomotionEnv
from locomotion.eval.envs import eval_env
from locomotion.eval.rollout import RUNNING, Outcome, rollout, row
from locomotion.eval.tiles import headings_over_blocks, terrain_preset
from terrains.types import gaps_layout, lerp, pit_depth_m, resolve_params
from locomotion.eval.tiles import tile_cfg as _tile_cfg
from locomotion.envcfg import TerrainSchema
from locomotion.eval.config import STAIRS_UP_TIME_LIMIT_S, EvaluateCfg, row_count
from locomotion.ground import ground_height_m
from locomotion.learn.ppo.ppo import TrainCfg
from locomotion.progress import Progress, row_outcome
from locomotion.terms.randomization import RandomizationCfg

TERRAIN_SCENARIOS = ("stairs_up", "stairs_down", "fractal", "blocks", "push", "friction", "gaps", "stepping_stones")
TRAVERSAL_KINDS = {
    "fractal": "fractal",
    "blocks": "discrete_blocks",
    "gaps": "gaps",
    "stepping_stones": "stepping_stones",
}
# pits are evaluated at their full depth_m, whatever shallower pits a run trained on
EVAL_PARAMS = {kind: {"depth_start_fraction": 1.0} for kind in ("gaps", "stepping_stones")}
STAIRS_SPAWN_OUTSIDE_M = 0.3  # stairs_up spawns this far outside the tile edge
PUSH_AT_S = 3.0


def _make_env(
    train_cfg: TrainCfg,
    n: int,
    terrain: TerrainSchema | None,
    *,
    duration_s: float,
    seed: int,
    threads: int,
    friction=None,
    randomization: RandomizationCfg | None = None,
    height_noise_scale: float = 1.0,
    payload_mass_kg: float | None = None,
) -> LocomotionEnv:
    """randomization: None for nominal physics; friction [lo, hi] replaces its friction range; a payload
    (kg) on every robot replaces its payload range."""
    rz = randomization or RandomizationCfg(name="eval")
    rz = rz if friction is None else dataclasses.replace(rz, friction=friction)
    rz = rz if payload_mass_kg is None else dataclasses.replace(rz, payload_mass_kg=[payload_mass_kg] * 2)
    return eval_env(
        train_cfg,
        num_envs=n,
        duration_s=duration_s,
        seed=seed,
        threads=threads,
        height_noise_scale=height_noise_scale,
        randomization=rz,
        terrain=terrain_preset("flat") if terrain is None else terrain,
    )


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
    """What every row of a scenario shares: the policy, its training config, the EvaluateCfg's settings and
    the randomization of this pass (None: nominal)."""

    policy: Any
    train_cfg: Any
    cfg: EvaluateCfg
    randomization: RandomizationCfg | None = None

    def make_env(self, terrain, duration_s: float, friction=None):
        c = self.cfg
        return _make_env(
            self.train_cfg,
            c.envs_per_command,
            terrain,
            duration_s=duration_s,
            seed=c.seed,
            threads=c.num_threads,
            friction=friction,
            randomization=self.randomization,
            height_noise_scale=c.height_noise_scale,
            payload_mass_kg=c.payload_mass_kg,
        )


def _stairs(su: _Setup, *, up: bool, step_height_m: float, limit_s: float) -> Outcome:
    h, m = float(step_height_m), su.cfg.envs_per_command
    terrain = _tile_cfg(su.train_cfg, "pyramid_stairs", 0.0, params={"step_height_min_m": h, "step_height_max_m": h})
    env = su.make_env(terrain, limit_s)
    assert env.terrain is not None  # a stairs tile
    centre = torch.as_tensor(env.terrain.origins_w[0, 0, :2], dtype=torch.float32)
    top_m = float(env.terrain.height_range[1])
    side = torch.arange(m) % 4  # approach from all four sides
    out = torch.stack([torch.cos(side * math.pi / 2), torch.sin(side * math.pi / 2)], 1)
    across = torch.stack([-out[:, 1], out[:, 0]], 1)
    g = torch.Generator().manual_seed(su.cfg.seed)
    jitter = 2 * torch.rand(m, 1, generator=g) - 1
    if up:
        r = env.terrain.tile_size_m / 2 + STAIRS_SPAWN_OUTSIDE_M
        xy, yaw = centre + r * out + 0.3 * jitter * across, side * math.pi / 2 + math.pi
    else:
        xy, yaw = centre + 0.2 * jitter * across, side * math.pi / 2
    env.place(torch.arange(m), xy, yaw.float())
    goal = (lambda e: on_top_platform(e, top_m, h)) if up else (lambda e: on_ground_level(e, h))
    return rollout(env, su.policy, yaw.float(), speed_m_s=su.cfg.speed_m_s, duration_s=limit_s, goal=goal)


def _walk(su: _Setup, kind, difficulty: float, *, layout_seed: int = 7, friction=None, push=None) -> Outcome:
    """Random headings from the centre of 3 x 3 tiles of `kind` (or flat ground, kind None); traversal: the goal
    is min_progress_m along the heading (push rows: no goal, success is ending no episode)."""
    m, duration_s = su.cfg.envs_per_command, su.cfg.episode_length_s
    terrain = None
    if kind is not None:
        terrain = _tile_cfg(su.train_cfg, kind, difficulty, params=EVAL_PARAMS.get(kind), tiles=3, seed=layout_seed)
    env = su.make_env(terrain, duration_s, friction=None if friction is None else [friction, friction])
    g = torch.Generator().manual_seed(su.cfg.seed)
    yaw = (2 * torch.rand(m, generator=g) - 1) * math.pi
    centre = (
        torch.zeros(m, 2)
        if env.terrain is None
        else torch.as_tensor(env.terrain.origins_w[1, 1, :2], dtype=torch.float32).repeat(m, 1)
    )
    if kind == "discrete_blocks":
        assert terrain is not None
        lowest = float(resolve_params(kind, terrain.params[kind], terrain)["block_height_min_m"])
        yaw, _ = headings_over_blocks(
            env, centre, yaw, gen=g, length_m=su.cfg.min_progress_m, min_height_m=0.5 * lowest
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
    start_xy, heading = centre.clone(), torch.stack([torch.cos(yaw), torch.sin(yaw)], 1)
    goal = None
    if push is None:
        goal = lambda e: ((e.state.base_pos_w[:, :2] - start_xy) * heading).sum(1) >= su.cfg.min_progress_m
    o = rollout(
        env,
        su.policy,
        yaw,
        speed_m_s=su.cfg.speed_m_s,
        duration_s=duration_s,
        on_step=on_step,
        goal=goal,
        until_goal=False,
    )
    if push is not None:  # success: the episode never ended
        o.t_goal_s = torch.where(o.end_cause == RUNNING, torch.tensor(duration_s), torch.tensor(math.nan))
    return o


def stairs_time_limit_s(cfg, scenario: str) -> float:
    """The stairs rollout's limit: cfg.stairs_time_limit_s, or by default 10 s up and episode_length_s down."""
    if cfg.stairs_time_limit_s is not None:
        return float(cfg.stairs_time_limit_s)
    return STAIRS_UP_TIME_LIMIT_S if scenario == "stairs_up" else float(cfg.episode_length_s)


def _rows_of(su: _Setup, scenario: str):
    """One pass of a scenario's rows (one randomization setting), each as it is done."""
    c, seeds = su.cfg, list(su.cfg.layout_seeds)
    if scenario in ("stairs_up", "stairs_down"):  # one layout: a stairs tile has no random part
        limit = stairs_time_limit_s(c, scenario)
        for h in c.step_heights_m:
            o = _stairs(su, up=scenario == "stairs_up", step_height_m=h, limit_s=limit)
            yield row(f"step_{100 * h:.0f}cm", [o], extra={"step_height_m": h})
    elif scenario in TRAVERSAL_KINDS:
        kind = TRAVERSAL_KINDS[scenario]
        for d in c.difficulties:
            outs = [_walk(su, kind, d, layout_seed=s) for s in seeds]
            yield row(f"difficulty_{d:g}", outs, extra=_terrain_extra(su, kind, d))
    elif scenario == "push":  # one layout: flat ground
        for p in c.push_velocities_m_s:
            yield row(f"push_{p:g}_m_s", [_walk(su, None, 0.0, push=p)])
    elif scenario == "friction":
        for mu in c.frictions:
            outs = [_walk(su, "fractal", 1.0, layout_seed=s, friction=mu) for s in seeds]
            yield row(f"friction_{mu:g}", outs)
    elif scenario == "goal":
        from locomotion.eval.goal import goal_rows

        yield from goal_rows(su)
    else:
        raise ValueError(f"unknown scenario {scenario!r}; known: {', '.join(TERRAIN_SCENARIOS)}, goal")


def _terrain_extra(su: _Setup, kind: str, difficulty: float) -> dict:
    """The row's exact terrain parameter, for the table (e.g. blocks 5-20 cm)."""
    t = _tile_cfg(su.train_cfg, kind, difficulty, params=EVAL_PARAMS.get(kind))
    p = resolve_params(kind, t.params[kind], t)  # the generator's defaults under the run's own
    pit = {"pit_depth_m": pit_depth_m(p, difficulty)} if kind in EVAL_PARAMS else {}
    if kind == "gaps":
        g, _ = gaps_layout(p, difficulty)  # as built: snapped to the box grid
        return {"terrain": f"gaps {100 * g:.0f} cm", **pit}
    if kind != "discrete_blocks":
        return {"terrain": f"{kind} difficulty {difficulty:g}", **pit}
    lo = p["block_height_min_m"]
    top = lerp(lo, p["block_height_max_m"], difficulty)
    return {"terrain": f"blocks {100 * lo:.4g}-{100 * top:.4g} cm"}


def evaluate_scenario(policy, train_cfg: TrainCfg, scenario: str, *, cfg: EvaluateCfg) -> dict:
    """Rows for one terrain scenario, per physics pass (cfg.physics: nominal, training randomization, or both)."""
    passes = {"nominal": [("nominal", None)], "training": [("training", train_cfg.randomization)]}
    passes["both"] = passes["nominal"] + passes["training"]
    rows = []
    progress = Progress(f"evaluate {scenario}", row_count(cfg, scenario) * len(passes[cfg.physics]), every_s=0.0)
    for name, rz in passes[cfg.physics]:
        for r in _rows_of(_Setup(policy, train_cfg, cfg, rz), scenario):
            rows.append({**r, "randomization": name})
            progress.update(len(rows), f"{r['row']} ({name}): {row_outcome(r)}")
    summary = {k: sum(r[k] for r in rows) / len(rows) for k in ("success_rate", "fall_rate")}
    out = {"scenario": scenario, "rows": rows, "summary": summary, "layout_seeds": list(cfg.layout_seeds)}
    if scenario in ("stairs_up", "stairs_down"):
        out["time_limit_s"] = stairs_time_limit_s(cfg, scenario)
    if scenario in (*TRAVERSAL_KINDS, "friction"):
        out["min_progress_m"] = cfg.min_progress_m
    if scenario == "goal":
        keys = ("goal_distance_m", "goal_time_limit_s", "goal_directions", "goal_terrains")
        out["settings"] = {k: getattr(cfg, k) for k in keys}
    return out


def format_table(result) -> str:
    limit = f" (within {result['time_limit_s']:g} s)" if "time_limit_s" in result else ""
    goal = f" (success: {result['min_progress_m']:g} m along the heading)" if "min_progress_m" in result else ""
    lines = [
        f"scenario: {result['scenario']}{limit}{goal}",
        "| row | physics | success (spread across layouts) | falls (before the goal) | ended before goal: fall / "
        "time-out / fault | walking at the limit | progress (m) | lin err (m/s) | time to goal (s) | envs x layouts |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in result["rows"]:
        t = "-" if math.isnan(r["time_to_goal_s"]) else f"{r['time_to_goal_s']:.1f}"
        e = r["ended_before_goal"]
        spread = f" +- {100 * r['success_rate_std_across_layouts']:.1f}" if r["layouts"] > 1 else ""
        name = f"{r['row']} ({r['terrain']})" if "terrain" in r else r["row"]
        lines.append(
            f"| {name} | {r['randomization']} | {100 * r['success_rate']:.1f}{spread} % | {100 * r['fall_rate']:.1f} % "
            f"({100 * r['fall_before_goal_rate']:.1f} %) | {e['fall']} / {e['time_out']} / {e['fault']} "
            f"| {100 * r['walking_rate']:.1f} % | {r['progress_m']:.2f} | {r['lin_vel_error_m_s']:.3f} "
            f"| {t} | {r['envs'] // r['layouts']} x {r['layouts']} |"
        )
    return "\n".join(lines)
