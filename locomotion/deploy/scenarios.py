"""The scenarios of `sim2sim` (deploy/sim2sim.py), as `evaluate` runs them in the training env:

velocity_grid  evaluate's ten commands; the lin/yaw errors of the robots that never fell, and the falls
stairs_up      spawn 0.3 m outside a pyramid_stairs tile facing its centre, walk at speed_m_s with the
               heading held; success: over the top platform within the limit (10 s), before any fall
stairs_down    spawn on the top platform facing out; success: back on the ground level within 20 s
robustness     the velocity grid as evaluate's scenario=robustness runs it outside the training env: nominal;
               pushes (push_velocities_m_s, each robot once at a random time and direction while walking, a
               fall within 3 s of it counted); the model variant (runner.apply_model_variant; its keys
               work in any scenario)
goal, directions   a goal or direction-bits policy's own task (deploy/tasks.py)

Long: the velocity scenarios and the settings of every scenario in one place, as evaluate's config.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from locomotion.deploy.commands import scaled_grid
from locomotion.deploy.policy import OnnxPolicy
from locomotion.deploy.runner import Sim2Sim, apply_model_variant
from locomotion.deploy.scene import PhysicsOptions
from locomotion.errors import ConfigError
from locomotion.progress import Progress

HEADING_GAIN = 1.0  # as evaluate's rollout: commanded yaw rate (rad/s) per rad of heading error
STAIRS_SPAWN_OUTSIDE_M = 0.3
SCENARIOS = ("velocity_grid", "stairs_up", "stairs_down", "robustness", "goal", "directions")
PUSH_WINDOW_S = 3.0  # as evaluate's: a fall this soon after a push is the push's
VARIANT_KEYS = (
    "joint_damping_Nms_rad",
    "joint_friction_loss_Nm",
    "joint_armature_scale",
    "link_mass_scale",
    "link_inertia_scale",
)


@dataclass
class Sim2SimCfg:
    policy: str | None = None  # an exported .onnx (metadata inside, or policy.json beside it)
    pretrained: str | None = None  # or a shipped policy by name (pretrained/<name>/)
    scenario: str | None = None  # None: the policy's own task (velocity_grid, goal or directions)
    envs_per_command: int = 8  # robots per grid command / per step height (evaluate's name)
    robots_per_command: int | None = None  # deprecated: envs_per_command
    episode_length_s: float = 20.0
    settle_s: float = 1.0
    command_scale: float | None = None  # grid speeds x this; None: fit to the trained vx range
    step_heights_m: list[float] = field(default_factory=lambda: [0.12])
    speed_m_s: float = 0.5
    stairs_time_limit_s: float | None = None  # None: 10 s up, episode_length_s down (as evaluate)
    goal_distance_m: float = 3.0  # goal: goal_directions goals this far, reached within the limit (evaluate's)
    goal_time_limit_s: float = 10.0
    goal_directions: int = 8
    direction_min_progress_m: float = 2.0  # directions: success = this far along the bit, within the drift
    direction_max_heading_drift_deg: float = 30.0
    # physics; None: the policy's training value (its metadata)
    timestep_s: float | None = None
    decimation: int | None = None
    solver_iterations: int | None = None
    ls_iterations: int | None = None
    cone: str | None = None
    integrator: str | None = None
    friction: float | None = None
    mjcf: str | None = None  # another MJCF of the robot; None: the one it trained with
    joint_map: dict[str, str] = field(default_factory=dict)  # policy joint -> the MJCF's joint name
    body_map: dict[str, str] = field(default_factory=dict)  # policy body -> the MJCF's body name
    # robustness: the pushes, and the model variant's values (also usable alone in any scenario)
    push_velocities_m_s: list[float] = field(default_factory=lambda: [0.5, 1.0, 1.5])
    joint_damping_Nms_rad: float | None = None  # robustness's variant row: 1.0
    joint_friction_loss_Nm: float | None = None  # robustness: 0.3
    joint_armature_scale: float | None = None  # robustness: 2.0
    link_mass_scale: list[float] | None = None  # robustness: [0.85, 1.15]
    link_inertia_scale: list[float] | None = None  # robustness: [0.85, 1.15]
    seed: int = 1
    output_json: str | None = None  # default: sim2sim_<scenario>.json beside the policy
    video: str | None = None  # an .mp4 of robot 0 of the first row
    rrd: str | None = None  # a rerun recording of the same robot (open with `rerun <file>`)
    threads: int = 1  # onnxruntime threads


def validate(cfg: Sim2SimCfg) -> None:
    if cfg.scenario is not None and cfg.scenario not in SCENARIOS:
        raise ConfigError("scenario", f"unknown scenario {cfg.scenario!r}; known: {', '.join(SCENARIOS)}")
    for k in ("envs_per_command", "goal_directions"):
        if int(getattr(cfg, k)) < 1:
            raise ConfigError(k, f"must be >= 1, got {getattr(cfg, k)}")
    for k in (
        "episode_length_s",
        "speed_m_s",
        "timestep_s",
        "stairs_time_limit_s",
        "friction",
        "command_scale",
        "goal_distance_m",
        "goal_time_limit_s",
        "direction_min_progress_m",
        "direction_max_heading_drift_deg",
    ):
        v = getattr(cfg, k)
        if v is not None and not (math.isfinite(v) and v > 0):
            raise ConfigError(k, f"must be a positive number, got {v}")
    if not 0 <= cfg.settle_s < cfg.episode_length_s:
        raise ConfigError("settle_s", f"must be in [0, episode_length_s={cfg.episode_length_s}), got {cfg.settle_s}")
    if any(not 0 < h <= 0.5 for h in cfg.step_heights_m):
        raise ConfigError("step_heights_m", f"values must be in (0, 0.5], got {list(cfg.step_heights_m)}")
    if any(not 0 <= v <= 10 for v in cfg.push_velocities_m_s):
        raise ConfigError("push_velocities_m_s", f"values must be in [0, 10], got {list(cfg.push_velocities_m_s)}")
    for k in VARIANT_KEYS[:3]:
        v = getattr(cfg, k)
        if v is not None and not (math.isfinite(v) and v >= 0):
            raise ConfigError(k, f"must be a number >= 0, got {v}")
    for k in VARIANT_KEYS[3:]:
        r = getattr(cfg, k)
        if r is not None and (len(r) != 2 or not 0 < r[0] <= r[1] or not math.isfinite(r[1])):
            raise ConfigError(k, f"must be [lo, hi] with 0 < lo <= hi, got {list(r)}")
    if cfg.scenario == "robustness" and cfg.episode_length_s < cfg.settle_s + 1.0 + PUSH_WINDOW_S + 1.0:
        raise ConfigError("episode_length_s", "robustness pushes need >= settle_s + 5 s (a push and 3 s after it)")


def physics_options(cfg: Sim2SimCfg) -> PhysicsOptions:
    keys = ("timestep_s", "decimation", "solver_iterations", "ls_iterations", "cone", "integrator", "friction")
    return PhysicsOptions(**{k: getattr(cfg, k) for k in keys})


class _Recording:
    """Robot 0 of the first row as an .mp4 (video=) and a rerun file (rrd=); either may be off."""

    def __init__(self, sim: Sim2Sim, video: str | None, rrd: str | None):
        self.sim, self.time_s = sim, 0.0
        self.video = self.stream = None
        if video:
            from locomotion.deploy.video import Video

            self.video = Video(sim.model, sim.datas[0], video, fps=round(1 / sim.control_dt))
        if rrd:
            from locomotion.deploy.rerun_geoms import RobotStream

            self.stream = RobotStream(sim.model, app_id="legged-locomotion-sim2sim", path=rrd)

    def frame(self, command: np.ndarray) -> None:
        self.time_s += self.sim.control_dt
        if self.video is not None:
            self.video.frame()
        if self.stream is not None:
            s = self.sim.state
            self.stream.log(
                self.sim.datas[0],
                self.time_s,
                command=command[0],
                lin_vel_b=s["base_lin_vel_b"][0],
                ang_vel_b=s["base_ang_vel_b"][0],
            )

    def close(self) -> None:
        if self.video is not None:
            self.video.close()
        if self.stream is not None:
            self.stream.close()


def scenario_sim(policy: OnnxPolicy, n: int, cfg: Sim2SimCfg, *, terrain=None) -> Sim2Sim:
    options = physics_options(cfg)
    return Sim2Sim(
        policy, n, physics=options, mjcf=cfg.mjcf, joint_map=cfg.joint_map, body_map=cfg.body_map, terrain=terrain
    )


def velocity_grid(policy: OnnxPolicy, cfg: Sim2SimCfg, *, push_m_s: float | None = None, variant: bool = True) -> dict:
    """variant: apply the cfg's model variant keys (robustness's nominal and push rows pass False)."""
    c = policy.meta["command"]
    grid = scaled_grid(c["lin_vel_x_m_s"], c["ang_vel_z_rad_s"], cfg.command_scale)
    m = cfg.envs_per_command
    sim = scenario_sim(policy, m * len(grid), cfg)
    applied = apply_model_variant(sim, cfg) if variant else {}
    cmd = np.repeat(np.array([g[1:] for g in grid], float), m, 0)
    steps, settle = round(cfg.episode_length_s / sim.control_dt), round(cfg.settle_s / sim.control_dt)
    lin, yaw, count = np.zeros(sim.n), np.zeros(sim.n), 0
    rng = np.random.default_rng(10_000 + cfg.seed)
    lo, hi = cfg.settle_s + 1.0, cfg.episode_length_s - PUSH_WINDOW_S
    push_at = ((lo + (hi - lo) * rng.random(sim.n)) / sim.control_dt).astype(int)
    angle = 2 * math.pi * rng.random(sim.n)
    fell_at = np.full(sim.n, -1)
    rec = _Recording(sim, cfg.video, cfg.rrd)
    progress = Progress(f"sim2sim {cfg.scenario}", steps, unit=f"steps of {sim.n} robots")
    for t in range(steps):
        progress.update(t)
        if push_m_s:
            v = sim.index.base_qvel_adr
            for i in np.flatnonzero((push_at == t) & ~sim.fallen):
                sim.datas[i].qvel[v : v + 2] += push_m_s * np.array([math.cos(angle[i]), math.sin(angle[i])])
        fell_at[sim.step(cmd)] = t
        rec.frame(cmd)
        if t < settle:
            continue
        s = sim.state
        lin += np.linalg.norm(s["base_lin_vel_b"][:, :2] - cmd[:, :2], axis=1)
        yaw += np.abs(s["base_ang_vel_b"][:, 2] - cmd[:, 2])
        count += 1
    rec.close()
    after_push = sim.fallen & (fell_at >= push_at) & (fell_at <= push_at + round(PUSH_WINDOW_S / sim.control_dt))
    rows = []
    for i, (name, vx, vy, wz) in enumerate(grid):
        sl = slice(i * m, (i + 1) * m)
        ok = ~sim.fallen[sl]
        k = int(ok.sum()) * count
        rows.append(
            {
                "command": name,
                "vx": vx,
                "vy": vy,
                "yaw_rate": wz,
                "lin_vel_error_m_s": float(lin[sl][ok].sum() / k) if k else math.nan,
                "yaw_rate_error_rad_s": float(yaw[sl][ok].sum() / k) if k else math.nan,
                "fall_rate": float(sim.fallen[sl].mean()),
            }
        )
    moving = [r for r in rows if abs(r["vx"]) <= 1.0 and (r["vx"], r["vy"]) != (0.0, 0.0)]
    summary = {
        "lin_vel_error_m_s": float(np.mean([r["lin_vel_error_m_s"] for r in moving])),
        "yaw_rate_error_rad_s": float(np.mean([r["yaw_rate_error_rad_s"] for r in rows])),
        "fall_rate": float(sim.fallen.mean()),
        "robots": sim.n,
        "episode_length_s": cfg.episode_length_s,
    }
    if push_m_s:
        summary["push_m_s"], summary["push_fall_rate"] = push_m_s, float(after_push.mean())
    if applied:
        summary["model_variant"] = applied
    return {"rows": rows, "summary": summary, "physics": sim.physics}


def stairs_terrain(meta: dict, step_height_m: float):
    """One pyramid_stairs tile at step_height_m with the training terrain's tile geometry (evaluate's)."""
    from terrains import TerrainConfig, TerrainGrid

    base = dict(meta.get("terrain") or {})
    params = dict((base.get("params") or {}).get("pyramid_stairs") or {})
    params.update(step_height_min_m=step_height_m, step_height_max_m=step_height_m)
    base.update(
        kind="grid",
        num_rows=1,
        num_cols=1,
        border_m=4.0,
        proportions={"pyramid_stairs": 1.0},
        params={"pyramid_stairs": params},
        seed=7,
        curriculum=False,
        difficulty_range=[0.0, 0.0],
    )
    return TerrainGrid(TerrainConfig.from_dict(base))


def stairs(policy: OnnxPolicy, cfg: Sim2SimCfg, *, up: bool) -> dict:
    rows = []
    limit = cfg.stairs_time_limit_s or (10.0 if up else cfg.episode_length_s)
    for row, h in enumerate(cfg.step_heights_m):
        terrain = stairs_terrain(policy.meta, h)
        m = cfg.envs_per_command
        sim = scenario_sim(policy, m, cfg, terrain=terrain)
        steps = round(limit / sim.control_dt)
        progress = Progress(
            f"sim2sim {cfg.scenario} row {row + 1}/{len(cfg.step_heights_m)} ({h:g} m)", steps, unit="steps"
        )
        centre = terrain.origins_w[0, 0, :2]
        top = float(terrain.height_range[1])
        rng = np.random.default_rng(cfg.seed)
        yaw_target = np.zeros(m)
        for i in range(m):
            side = i % 4  # all four sides, as evaluate
            out = np.array([math.cos(side * math.pi / 2), math.sin(side * math.pi / 2)])
            across = np.array([-out[1], out[0]])
            jitter = 2 * rng.random() - 1
            if up:
                xy = centre + (terrain.tile_size_m / 2 + STAIRS_SPAWN_OUTSIDE_M) * out + 0.3 * jitter * across
                yaw_target[i] = side * math.pi / 2 + math.pi
            else:
                xy = centre + 0.2 * jitter * across
                yaw_target[i] = side * math.pi / 2
            sim.place(i, xy, yaw_target[i])
        lo, hi = policy.meta["command"]["ang_vel_z_rad_s"]
        t_goal = np.full(m, math.nan)
        fell_before_goal = np.zeros(m, bool)  # as evaluate's stairs rows: the climb is what is judged
        rec = _Recording(sim, None if rows else cfg.video, None if rows else cfg.rrd)
        for k in range(steps):
            progress.update(k)
            yaw = _yaw(sim.state["base_quat_w"])
            err = (yaw_target - yaw + math.pi) % (2 * math.pi) - math.pi
            cmd = np.stack([np.full(m, cfg.speed_m_s), np.zeros(m), np.clip(HEADING_GAIN * err, lo, hi)], 1)
            fell_before_goal |= sim.step(cmd) & np.isnan(t_goal)
            rec.frame(cmd)
            xy = sim.state["base_pos_w"][:, :2]
            ground = terrain.height_at(xy[:, 0], xy[:, 1])
            goal = ground > top - 0.5 * h if up else ground < 0.5 * h
            t_goal[goal & ~sim.fallen & np.isnan(t_goal)] = (k + 1) * sim.control_dt
        rec.close()
        reached = ~np.isnan(t_goal)
        rows.append(
            {
                "row": f"step_{100 * h:.0f}cm",
                "step_height_m": h,
                "success_rate": float(reached.mean()),
                "fall_rate": float(fell_before_goal.mean()),  # falls after the goal are not followed
                "time_to_goal_s": float(np.nanmedian(t_goal)) if reached.any() else math.nan,
                "robots": m,
                "time_limit_s": limit,
            }
        )
    return {"rows": rows, "physics": sim.physics}


def _yaw(q):
    w, x, y, z = q.T
    return np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
