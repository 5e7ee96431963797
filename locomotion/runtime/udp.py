"""The Robot behind UDP (UdpRobot: the runtime's side of robot_process.py's protocol, on 127.0.0.1), and
spawn_robot_process(): a robot process started for it, its address read from its first line and its
report from its last."""

from __future__ import annotations

import json
import select
import socket
import subprocess
import sys
import time

from locomotion.errors import ConfigError
from locomotion.runtime.messages import BYE, HELLO, LowCommand, LowState, MessageError, RobotInfo, pack_command
from locomotion.runtime.messages import unpack_state
from locomotion.runtime.robot import Robot
from locomotion.runtime.robot_process import LISTENING

HELLO_EVERY_S = 0.2


class UdpRobot(Robot):
    def __init__(self, address: tuple[str, int], *, timeout_s: float = 5.0, process: subprocess.Popen | None = None):
        self.address, self.process = address, process
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.report: dict | None = None  # the robot process's, after close()
        self.info = self._hello(timeout_s)
        self.num_feet = len(self.info.foot_names)
        self.latest: LowState | None = None
        t_end = time.monotonic() + timeout_s
        while self.latest is None:
            if time.monotonic() > t_end:
                raise ConfigError(
                    "robot", f"{address[0]}:{address[1]} named itself but sent no state in {timeout_s:g} s"
                )
            self._drain(0.05)

    def _hello(self, timeout_s: float) -> RobotInfo:
        t_end = time.monotonic() + timeout_s
        while time.monotonic() < t_end:
            self.sock.sendto(HELLO, self.address)
            if select.select([self.sock], [], [], HELLO_EVERY_S)[0]:
                packet, _ = self.sock.recvfrom(65536)
                try:
                    return RobotInfo.unpack(packet)
                except MessageError:
                    continue  # a state that overtook the info: ask again
        raise ConfigError("robot", f"no robot answered at {self.address[0]}:{self.address[1]} in {timeout_s:g} s")

    def _drain(self, wait_s: float = 0.0) -> None:
        """Every waiting packet read; the newest state kept. A packet that is no state of this robot raises."""
        while select.select([self.sock], [], [], wait_s)[0]:
            wait_s = 0.0
            packet, _ = self.sock.recvfrom(65536)
            if packet[:4] == b"LRI1":
                continue
            s = unpack_state(packet, len(self.info.joint_names), self.num_feet)
            if self.latest is None or s.seq > self.latest.seq:
                self.latest = s

    def read_state(self) -> LowState:
        self._drain()
        assert self.latest is not None
        return self.latest

    def write_command(self, command: LowCommand) -> None:
        self.sock.sendto(pack_command(command), self.address)

    def close(self) -> None:
        if self.sock.fileno() < 0:
            return
        for _ in range(3):  # UDP: a bye may be lost
            self.sock.sendto(BYE, self.address)
        self.sock.close()
        if self.process is not None:
            self.report = finish(self.process)


def finish(process: subprocess.Popen, timeout_s: float = 10.0) -> dict | None:
    """The robot process's JSON report (its last line), after it ended (killed if it does not in timeout_s)."""
    try:
        out, _ = process.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        process.kill()
        out, _ = process.communicate()
    lines = [x for x in (out or "").splitlines() if x.startswith("{")]
    return json.loads(lines[-1]) if lines else None


def spawn_robot_process(settings: list[str], *, timeout_s: float = 60.0) -> tuple[subprocess.Popen, tuple[str, int]]:
    """python -m locomotion.runtime.robot_process <settings> port=0; its address. A setting it refuses is its
    ConfigError here (one line)."""
    p = subprocess.Popen(
        [sys.executable, "-m", "locomotion.runtime.robot_process", *settings, "port=0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert p.stdout is not None and p.stderr is not None
    ready = select.select([p.stdout], [], [], timeout_s)[0]
    line = p.stdout.readline() if ready else ""
    if not line.startswith(LISTENING):
        p.kill()
        err = [x for x in p.stderr.read().splitlines() if x.strip()]
        if not err:
            raise ConfigError("robot", f"the robot process did not start in {timeout_s:g} s")
        key, _, message = err[-1].removeprefix("error: ").partition(": ")
        raise ConfigError(f"robot process {key}", message)
    host, port = line.split()[-1].rsplit(":", 1)
    return p, (host, int(port))
