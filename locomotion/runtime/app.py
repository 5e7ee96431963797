"""`runtime`: an exported policy on a robot through the robot-side runtime (docs/runtime.md): the control loop
at the policy's control period behind the safety layer, on MuJoCo in this process or on a robot process over
UDP on 127.0.0.1. Every setting is checked, and the export checked against the robot, before any command.

  runtime pretrained=go1_flat robot=udp duration_s=10 command=[0.5,0,0]
  runtime pretrained=go1_flat robot=udp address=127.0.0.1:9100   # a robot process already running there
"""

from __future__ import annotations

import json
import sys
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

import numpy as np

from locomotion.errors import ConfigError, check_positive
from locomotion.runtime.safety import SafetyCfg, validate_safety

ROBOTS = ("mujoco", "udp")


@dataclass
class RuntimeCfg(SafetyCfg):
    policy: str | None = None  # an exported .onnx (metadata inside, or policy.json beside it)
    pretrained: str | None = None  # or a shipped policy by name (pretrained/<name>/)
    robot: str = "mujoco"  # mujoco (in this process) or udp (a robot process on 127.0.0.1)
    address: str | None = None  # robot=udp: host:port of a running robot process; None: start one here
    robot_timestep_s: float | None = None  # a robot process started here: its physics and state rate
    duration_s: float = 10.0  # then damping, and the end
    command: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])  # vx m/s, vy m/s, yaw rate rad/s
    output_json: str | None = None  # the loop's and the robot's reports


def validate(cfg: RuntimeCfg) -> None:
    validate_safety(cfg)
    check_positive("duration_s", cfg.duration_s)
    if cfg.robot not in ROBOTS:
        raise ConfigError("robot", f"unknown {cfg.robot!r}; one of: {', '.join(ROBOTS)}")
    if len(cfg.command) != 3 or not all(np.isfinite(cfg.command)):
        raise ConfigError("command", f"expected [vx m/s, vy m/s, yaw rate rad/s], got {cfg.command}")
    if cfg.address is not None:
        if cfg.robot != "udp":
            raise ConfigError("address", "only with robot=udp")
        host, _, port = cfg.address.rpartition(":")
        if host != "127.0.0.1" or not port.isdigit():
            raise ConfigError("address", f"expected 127.0.0.1:<port>, got {cfg.address!r}")
    if cfg.output_json is not None and not Path(cfg.output_json).parent.is_dir():
        raise ConfigError("output_json", f"no directory {Path(cfg.output_json).parent}")


def safety_of(cfg: RuntimeCfg) -> SafetyCfg:
    return SafetyCfg(**{f.name: getattr(cfg, f.name) for f in fields(SafetyCfg)})


def open_robot(cfg: RuntimeCfg, meta: dict, policy_file: Path):
    if cfg.robot == "mujoco":
        from locomotion.runtime.robot import MujocoRobot

        return MujocoRobot(meta, damping_kd_nm_s_rad=cfg.damping_kd_nm_s_rad)
    from locomotion.runtime.udp import UdpRobot, spawn_robot_process

    if cfg.address is not None:
        host, _, port = cfg.address.rpartition(":")
        return UdpRobot((host, int(port)))
    settings = [f"policy={policy_file}", f"max_s={cfg.duration_s + 30:g}"]
    if cfg.robot_timestep_s is not None:
        settings.append(f"timestep_s={cfg.robot_timestep_s:g}")
    proc, address = spawn_robot_process(settings)
    try:
        return UdpRobot(address, process=proc)
    except BaseException:
        proc.kill()
        raise


def ms(x) -> str:
    if len(x) == 0:
        return "-"
    a = 1000 * np.asarray(x)
    return f"{np.percentile(a, 50):.2f} / {np.percentile(a, 99):.2f} / {a.max():.2f}"


def summary(r, robot_report: dict | None) -> list[str]:
    lines = [
        f"ended in {r.mode}: {r.reason}",
        f"ticks {r.ticks} (policy {r.policy_ticks}), late {r.late_ticks}, no new state {r.reused_states}, "
        f"max state age {1000 * r.max_state_age_s:.1f} ms, clamped ticks {r.clamped}",
        f"period error p50 / p99 / max: {ms(r.period_error_s)} ms; read to write: {ms(r.compute_s)} ms",
    ]
    if robot_report:
        lat = robot_report["latency_ms"]
        if lat["p50"] is not None:
            lines.append(f"state stamp to command at the robot p50 / p99 / max: "
                         f"{lat['p50']:.2f} / {lat['p99']:.2f} / {lat['max']:.2f} ms")  # fmt: skip
        lines.append(f"robot: {robot_report['commands']} commands, {robot_report['watchdog_damping']} watchdog "
                     f"dampings, last command damping: {robot_report['last_command_damping']}")  # fmt: skip
    return lines


def run(cfg: RuntimeCfg) -> dict:
    validate(cfg)
    from locomotion.deploy.observations import ObservationBuilder, RayHeights
    from locomotion.deploy.policy import OnnxPolicy
    from locomotion.deploy.scene import robot_mjcf
    from locomotion.deploy.sim2sim import policy_path
    from locomotion.runtime.loop import ControlLoop, check_policy

    path = policy_path(cfg)  # pyright: ignore[reportArgumentType]  (it reads .policy and .pretrained)
    policy = OnnxPolicy(path)
    check_policy(policy.meta, ObservationBuilder(policy.meta, 1, RayHeights(None)))
    # the model file its limits come from is the one it was trained on (its hashes)
    robot_mjcf(
        policy.meta,
        None,
        hint="the runtime runs a policy on the model it was trained on: re-export it against this one",
    )
    robot = open_robot(cfg, policy.meta, path)
    try:
        loop = ControlLoop(policy, robot, safety_of(cfg), command=cfg.command)
    except ConfigError:
        robot.close()  # no command was sent
        raise
    where = f"{cfg.robot} {cfg.address or ''}".strip()
    print(f"runtime: {path.parent.parent.name if cfg.pretrained else path} on {where} for {cfg.duration_s:g} s "
          f"at {1 / loop.period_s:g} Hz (soft start {cfg.soft_start_s:g} s)", flush=True)  # fmt: skip
    r = loop.run(cfg.duration_s)
    robot_report = getattr(robot, "report", None)
    print("\n".join(summary(r, robot_report)), flush=True)
    out = {"loop": asdict(r), "robot": robot_report, "settings": asdict(cfg)}
    if cfg.output_json:
        Path(cfg.output_json).write_text(json.dumps(out))
        print(f"wrote {cfg.output_json}")
    return out


def main(argv: list[str] | None = None) -> None:
    from locomotion.runtime.settings import parse

    try:
        out = run(parse(RuntimeCfg, list(sys.argv[1:] if argv is None else argv)))
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
    except KeyboardInterrupt:
        print("stopped (Ctrl-C): the last command sent was damping", file=sys.stderr)
        sys.exit(130)
    from locomotion.runtime.loop import END

    if not out["loop"]["reason"].startswith(END):
        sys.exit(1)  # an e-stop ended it: its reason was printed


if __name__ == "__main__":
    main()
