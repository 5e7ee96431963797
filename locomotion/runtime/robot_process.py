"""The robot process: plain MuJoCo in its own process, in real time, behind UDP on 127.0.0.1 (a stand-in for a
real robot's low-level interface). It answers a hello with its RobotInfo, then every physics step sends a
state to whoever said hello and applies the newest valid command. Like a real robot it damps on its own
(kp = 0) on a bad command and when no command came for command_timeout_s; it can misbehave on purpose
(fault=..., drop rates) for the tests and the loopback benchmark. It prints its address first and a JSON
report last, and ends on a bye or after max_s.

    python -m locomotion.runtime.robot_process pretrained=go1_flat fault=tilt fault_at_s=1.0
"""

from __future__ import annotations

import json
import select
import socket
import sys
import time
from dataclasses import asdict, dataclass, field

import numpy as np

from locomotion.runtime.messages import BYE, HELLO, LowCommand, MessageError, pack_state, unpack_command
from locomotion.runtime.robot import MujocoBody

FAULTS = ("none", "stop_sending", "stale_stamps", "tilt", "nan", "wrong_size")
LISTENING = "robot process listening on"
TILT_TORQUE_NM = 60.0  # fault=tilt: about the base's x axis, enough to roll any shipped robot over


@dataclass
class RobotProcessCfg:
    policy: str | None = None  # the export whose robot this simulates (its MJCF and motors)
    pretrained: str | None = None  # or a shipped policy by name
    port: int = 0  # 0: a free port (printed)
    timestep_s: float | None = None  # physics and state rate; None: the export's training timestep
    mjcf: str | None = None  # another MJCF of the robot
    joint_map: dict[str, str] = field(default_factory=dict)  # the export's joint -> the MJCF's joint name
    command_timeout_s: float = 0.1  # no valid command this long: damp on its own
    damping_kd_nm_s_rad: float = 2.0
    fault: str = "none"  # misbehave from fault_at_s on: stop_sending, stale_stamps, tilt, nan, wrong_size
    fault_at_s: float = 1.0  # seconds after the first command
    drop_state_rate: float = 0.0  # this fraction of state packets not sent
    drop_command_rate: float = 0.0  # this fraction of command packets ignored
    seed: int = 0
    max_s: float = 60.0  # ends after this long in any case


def percentiles_ms(x: list) -> dict:
    if not x:
        return {"p50": None, "p99": None, "max": None}
    a = 1000 * np.asarray(x)
    return {"p50": float(np.percentile(a, 50)), "p99": float(np.percentile(a, 99)), "max": float(a.max())}


class RobotProcess:
    def __init__(self, cfg: RobotProcessCfg, meta: dict):
        self.cfg = cfg
        self.body = MujocoBody(meta, timestep_s=cfg.timestep_s, mjcf=cfg.mjcf, joint_map=cfg.joint_map)
        self.n = len(self.body.info.joint_names)
        self.damping = LowCommand.damping(self.n, cfg.damping_kd_nm_s_rad)
        self.body.apply(self.damping)  # motors passive until the first command
        self.rng = np.random.default_rng(cfg.seed)
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", cfg.port))
        self.peer = None
        self.seq = 0
        self.last_command: LowCommand | None = None
        self.last_command_at = None  # time.monotonic() of the newest valid command
        self.first_command_at = None
        self.latency_s: list[float] = []
        self.counts = {"commands": 0, "policy_commands": 0, "bad_commands": 0, "dropped_commands": 0,
                       "dropped_states": 0, "watchdog_damping": 0, "states_sent": 0}  # fmt: skip
        self.bad_command_error = ""
        self.ended_by = "max_s"

    def _receive(self, now: float) -> bool:
        """Every packet waiting; False on a bye."""
        while select.select([self.sock], [], [], 0)[0]:
            packet, addr = self.sock.recvfrom(65536)
            if packet == HELLO:
                self.peer = addr
                self.sock.sendto(self.body.info.pack(), addr)
                continue
            if packet == BYE:
                self.ended_by = "bye"
                return False
            try:
                c = unpack_command(packet, self.n)
            except MessageError as e:
                self.counts["bad_commands"] += 1
                self.bad_command_error = str(e)
                self.body.apply(self.damping)
                self.last_command, self.last_command_at = self.damping, None
                continue
            if self.rng.random() < self.cfg.drop_command_rate:
                self.counts["dropped_commands"] += 1
                continue
            if self.last_command is not None and c.seq <= self.last_command.seq:
                continue  # out of order
            self._apply(c, now)
        return True

    def _apply(self, c: LowCommand, now: float) -> None:
        self.body.apply(c)
        self.last_command, self.last_command_at = c, now
        self.first_command_at = self.first_command_at or now
        self.counts["commands"] += 1
        self.counts["policy_commands"] += int(np.any(c.kp_nm_rad > 0))
        if c.state_stamp_s > 0:
            self.latency_s.append(now - c.state_stamp_s)

    def _watchdog(self, now: float) -> None:
        if self.last_command_at is not None and now - self.last_command_at > self.cfg.command_timeout_s:
            self.body.apply(self.damping)
            self.last_command_at = None
            self.counts["watchdog_damping"] += 1

    def _fault_on(self, now: float) -> bool:
        return self.first_command_at is not None and now - self.first_command_at >= self.cfg.fault_at_s

    def _send(self, now: float, fault: str) -> None:
        if self.peer is None or fault == "stop_sending":
            return
        if self.rng.random() < self.cfg.drop_state_rate:
            self.counts["dropped_states"] += 1
            return
        self.seq += 1
        s = self.body.state(self.seq, now)
        if fault == "stale_stamps":
            assert self.first_command_at is not None
            s.stamp_s = self.first_command_at + self.cfg.fault_at_s
        if fault == "nan":
            s.joint_pos_rad[0] = np.nan
        packet = pack_state(s)
        self.sock.sendto(packet[:-8] if fault == "wrong_size" else packet, self.peer)
        self.counts["states_sent"] += 1

    def _wait(self, deadline: float) -> bool:
        """Receive until the perf_counter deadline (a command stamped as it arrives); False on a bye."""
        while True:
            wait = deadline - time.perf_counter()
            if select.select([self.sock], [], [], max(wait, 0.0))[0] and not self._receive(time.monotonic()):
                return False
            if wait <= 0:
                return True

    def serve(self) -> dict:
        dt = float(self.body.model.opt.timestep)
        t_end = time.monotonic() + self.cfg.max_s
        while self.peer is None and time.monotonic() < t_end:  # powered on by the first hello
            if select.select([self.sock], [], [], 0.05)[0] and not self._receive(time.monotonic()):
                return self.report()
        t0, k = time.perf_counter(), 0
        while time.monotonic() < t_end:
            if not self._wait(t0 + k * dt):
                break
            now = time.monotonic()
            self._watchdog(now)
            fault = self.cfg.fault if self._fault_on(now) else "none"
            base = self.body.index.base_body
            self.body.data.xfrc_applied[base, 3] = TILT_TORQUE_NM if fault == "tilt" else 0.0
            self.body.step()
            self._send(now, fault)
            k = max(k + 1, int((time.perf_counter() - t0) // dt))  # behind: skip ahead, do not catch up
        return self.report()

    def report(self) -> dict:
        last = self.last_command
        d, ix = self.body.data, self.body.index
        return {
            **self.counts,
            "ended_by": self.ended_by,
            "bad_command_error": self.bad_command_error,
            "last_command_damping": bool(last is None or last.is_damping()),
            "latency_ms": percentiles_ms(self.latency_s),
            "base_height_m": float(d.qpos[ix.base_qpos_adr + 2]),
            "base_x_m": float(d.qpos[ix.base_qpos_adr]),
            "settings": asdict(self.cfg),
        }


def main(argv: list[str] | None = None) -> None:
    from locomotion.deploy.policy import OnnxPolicy
    from locomotion.deploy.sim2sim import policy_path
    from locomotion.errors import ConfigError
    from locomotion.runtime.settings import parse

    try:
        cfg = parse(RobotProcessCfg, list(sys.argv[1:] if argv is None else argv))
        if cfg.fault not in FAULTS:
            raise ConfigError("fault", f"unknown {cfg.fault!r}; one of: {', '.join(FAULTS)}")
        proc = RobotProcess(cfg, OnnxPolicy(policy_path(cfg)).meta)
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
    host, port = proc.sock.getsockname()
    print(f"{LISTENING} {host}:{port}", flush=True)
    print(json.dumps(proc.serve()), flush=True)


if __name__ == "__main__":
    main()
