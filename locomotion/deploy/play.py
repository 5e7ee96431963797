"""`play`: a policy live in MuJoCo's viewer, driven from the keyboard (or a gamepad).

  play pretrained=go1_flat                       # arrows/WASD: vx, vy; Q/E: yaw rate; space: stop; R: reset
  play checkpoint=latest terrain=stairs          # a checkpoint is exported first (its run's exported/)
  play pretrained=teacher_rough terrain=rough num_robots=4   # N: the next robot in view
  play pretrained=go1_flat rerun=true            # no display: stream to a rerun viewer (web, port 9090)

Each robot is its own MjData (sim2sim's runner, deploy/runner.py); on a terrain grid robot i starts on
tile i. A robot that falls restarts where it started. `keys=` plays a scripted key sequence (one key per
key_interval_s, headless, no viewer): what the tests drive.
"""

from __future__ import annotations

import logging
import warnings

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from locomotion.deploy.commands import Teleop
from locomotion.deploy.observations import yaw_of
from locomotion.deploy.policy import OnnxPolicy
from locomotion.deploy.runner import GOAL_AHEAD_M, Sim2Sim
from locomotion.deploy.scene import PhysicsOptions
from locomotion.errors import ConfigError

log = logging.getLogger("play")
CONF_TERRAIN_DIR = Path(__file__).resolve().parents[2] / "conf" / "terrain"


@dataclass
class PlayCfg:
    policy: str | None = None  # an exported .onnx
    checkpoint: str | None = None  # or a checkpoint (a file, a run dir, latest, a run name): exported first
    pretrained: str | None = None  # or a shipped policy by name
    terrain: str = "flat"  # flat, stairs (one pyramid at step_height_m), or a conf/terrain preset (rough, ...)
    step_height_m: float = 0.12
    num_robots: int = 1
    rerun: bool = False  # stream to a rerun viewer instead of MuJoCo's (machines without a display)
    duration_s: float | None = None  # None: until the viewer closes (rerun: 60 s)
    keys: str = ""  # headless: press these keys in turn, one per key_interval_s (W A S D Q E R N, ' ' stop)
    key_interval_s: float = 0.5
    lin_step_m_s: float = 0.1
    yaw_step_rad_s: float = 0.2
    friction: float | None = None
    timestep_s: float | None = None
    mjcf: str | None = None
    joint_map: dict[str, str] = field(default_factory=dict)


def terrain_of(cfg: PlayCfg, meta: dict):
    """None (a plane), a stairs pyramid, or a preset's grid (terrains package; curriculum off)."""
    if cfg.terrain == "flat":
        return None
    if cfg.terrain == "stairs":
        from locomotion.deploy.scenarios import stairs_terrain

        return stairs_terrain(meta, cfg.step_height_m)
    path = CONF_TERRAIN_DIR / f"{cfg.terrain}.yaml"
    presets = sorted(p.stem for p in CONF_TERRAIN_DIR.glob("*.yaml"))
    if not path.is_file():
        raise ConfigError("terrain", f"unknown terrain {cfg.terrain!r}; known: flat, stairs, {', '.join(presets)}")
    import yaml
    from terrains import TerrainConfig, TerrainGrid

    d = yaml.safe_load(path.read_text()) or {}
    if d.get("kind", "grid") != "grid":
        return None
    keep = {k: v for k, v in d.items() if k in TerrainConfig.field_names()}
    keep.update(num_rows=min(int(keep.get("num_rows", 10)), 4), num_cols=min(int(keep.get("num_cols", 20)), 6))
    return TerrainGrid(TerrainConfig.from_dict(keep))


def resolve_policy(cfg: PlayCfg) -> Path:
    given = [k for k in ("policy", "checkpoint", "pretrained") if getattr(cfg, k)]
    if len(given) != 1:
        raise ConfigError("policy", f"give one of policy=, checkpoint=, pretrained= (got {', '.join(given) or 'none'})")
    if cfg.pretrained:
        from locomotion.pretrained import exported_policy

        return exported_policy(cfg.pretrained)
    if cfg.checkpoint:
        from locomotion.apps.export_policy import export_checkpoint
        from locomotion.learn.io.runs import resolve_checkpoint

        ckpt = resolve_checkpoint(cfg.checkpoint, "checkpoint")
        return Path(export_checkpoint(ckpt)["onnx"])
    return Path(str(cfg.policy))


def goal_ahead_w(base_pos_w: np.ndarray, base_quat_w: np.ndarray) -> np.ndarray:
    """(N, 2) the points GOAL_AHEAD_M along each base's heading: its yaw alone (yaw_of, the base x axis on the
    ground), so a rolled or pitched base puts the goal where it faces."""
    yaw = yaw_of(base_quat_w)
    return base_pos_w[:, :2] + GOAL_AHEAD_M * np.stack([np.cos(yaw), np.sin(yaw)], 1)


GOAL_BOX_M = 0.1  # half size of seed 002's red goal box (as in replays)


class Player:
    """The play loop without a window: keys in, one control period per tick."""

    def __init__(self, policy: OnnxPolicy, cfg: PlayCfg, terrain=None):
        c = policy.meta["command"]
        terms = {t["func"] for t in policy.meta["observation"]["terms"]}
        self.is_goal_policy = bool(terms & {"goal_position_b", "goal_distance"})
        self.teleop = Teleop(
            tuple(c["lin_vel_x_m_s"]),
            tuple(c["lin_vel_y_m_s"]),
            tuple(c["ang_vel_z_rad_s"]),
            lin_step_m_s=cfg.lin_step_m_s,
            yaw_step_rad_s=cfg.yaw_step_rad_s,
            direction_keys="direction_bits" in terms,
        )
        physics = PhysicsOptions(timestep_s=cfg.timestep_s, friction=cfg.friction)
        self.sim = Sim2Sim(
            policy, cfg.num_robots, physics=physics, mjcf=cfg.mjcf, joint_map=cfg.joint_map, terrain=terrain
        )
        self.terrain = terrain
        self.starts = [self._start(i) for i in range(cfg.num_robots)]
        for i, (xy, yaw) in enumerate(self.starts):
            self.sim.place(i, xy, yaw)
        self.view = 0
        self.time_s = 0.0

    def _start(self, i: int):
        if self.terrain is None:
            return (0.0, 0.0), 0.0
        o = self.terrain.origins_w.reshape(-1, 3)
        return (float(o[i % len(o), 0]), float(o[i % len(o), 1])), 0.0

    def press(self, key: int) -> None:
        self.teleop.press(key)

    def tick(self) -> None:
        if self.teleop.take_reset():
            for i, (xy, yaw) in enumerate(self.starts):
                self.sim.place(i, xy, yaw)
        if self.teleop.take_next_robot():
            self.view = (self.view + 1) % self.sim.n
        if self.teleop.take_goal():  # every robot's goal 3 m ahead of where it stands and faces
            s = self.sim.state
            self.sim.goal_w[:] = goal_ahead_w(s["base_pos_w"], s["base_quat_w"])
        self.sim.direction[:] = self.teleop.direction
        cmd = np.tile(np.asarray(self.teleop.command, float), (self.sim.n, 1))
        self.sim.step(cmd)
        for i in np.flatnonzero(self.sim.fallen):
            self.sim.place(int(i), *self.starts[i])
        self.time_s += self.sim.control_dt

    def goal_box(self):
        """(centre (3,), half size) of the red box at the goal of the robot in view; None without a goal."""
        if not self.is_goal_policy:
            return None
        x, y = self.sim.goal_w[self.view]
        z = 0.0 if self.terrain is None else float(self.terrain.height_at(np.array([x]), np.array([y]))[0])
        return np.array([x, y, z + GOAL_BOX_M]), GOAL_BOX_M

    def status(self) -> tuple[str, str]:
        s, k = self.sim.state, self.view
        vx, vy = s["base_lin_vel_b"][k, :2]
        wz = s["base_ang_vel_b"][k, 2]
        c = self.teleop.command
        return (
            "robot\ncommand vx vy yaw\nmeasured vx vy yaw",
            f"{k + 1}/{self.sim.n}\n{c[0]:+.2f} {c[1]:+.2f} {c[2]:+.2f}\n{vx:+.2f} {vy:+.2f} {wz:+.2f}",
        )


def run_scripted(player: Player, keys: str, *, key_interval_s: float, duration_s: float) -> list:
    """Press keys[i] at i * key_interval_s; returns the base positions of the robot in view, per tick."""
    path = []
    every = max(1, round(key_interval_s / player.sim.control_dt))
    for t in range(round(duration_s / player.sim.control_dt)):
        if t % every == 0 and t // every < len(keys):
            ch = keys[t // every]
            player.press(32 if ch == " " else ord(ch.upper()))
        player.tick()
        path.append(player.sim.state["base_pos_w"][player.view].copy())
    return path


def validate(cfg: PlayCfg) -> None:
    if cfg.num_robots < 1:
        raise ConfigError("num_robots", f"must be >= 1, got {cfg.num_robots}")
    if cfg.duration_s is not None and cfg.duration_s <= 0:
        raise ConfigError("duration_s", f"must be > 0, got {cfg.duration_s}")
    bad = [k for k in cfg.keys.upper() if k not in "WASDQERNG "]
    if bad:
        raise ConfigError("keys", f"unknown key(s) {''.join(sorted(set(bad)))!r}; keys: W A S D Q E R N G and space")


def play(cfg: PlayCfg) -> Player:
    validate(cfg)
    policy = OnnxPolicy(resolve_policy(cfg))
    player = Player(policy, cfg, terrain_of(cfg, policy.meta))
    if cfg.keys:
        run_scripted(
            player,
            cfg.keys,
            key_interval_s=cfg.key_interval_s,
            duration_s=cfg.duration_s or len(cfg.keys) * cfg.key_interval_s + 2,
        )
        x, y = player.sim.state["base_pos_w"][player.view, :2]
        log.info(f"after {player.time_s:.1f} s: robot {player.view + 1} at x {x:+.2f} m, y {y:+.2f} m")
    elif cfg.rerun:
        from locomotion.deploy.live import run_rerun

        run_rerun(player, cfg.duration_s or 60.0)
    else:
        from locomotion.deploy.live import run_viewer

        check_display()
        run_viewer(player, cfg.duration_s)
    return player


def check_display() -> None:
    """MuJoCo's viewer without a display prints "could not initialize GLFW" and exits: one line naming the
    way that works here instead."""
    import glfw

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # glfw's own warning repeats what the line below says
        ok = glfw.init()
    if not ok:
        raise ConfigError(
            "rerun",
            "no display for MuJoCo's viewer (GLFW cannot start): add rerun=true to stream "
            "to a rerun viewer (web, port 9090), or keys=... to play a key sequence headless",
        )
    glfw.terminate()


def main() -> None:
    from locomotion.deploy.cli import run_cli

    run_cli(PlayCfg, play)


if __name__ == "__main__":
    main()
