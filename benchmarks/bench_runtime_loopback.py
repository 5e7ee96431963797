"""The robot-side runtime over loopback: a shipped export against the UDP robot process (127.0.0.1) for N
seconds, three ways: clean, with dropped packets (states and commands, each at --drop-rate), and with the
robot going silent halfway (stop_sending). Prints the loop's period error (tick start minus its deadline,
p50 / p99 / max), end-to-end latency (the state's stamp to its command's arrival at the robot), the state's
age when read, and what the drops and the silence did. Timings depend on the machine and its load: run it
on an idle machine; `nice -n 19` only as a smoke check. Not a test.

    .venv/bin/python benchmarks/bench_runtime_loopback.py --seconds 20 --drop-rate 0.05
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import time
from pathlib import Path

import numpy as np

from locomotion.deploy.policy import OnnxPolicy
from locomotion.pretrained import exported_policy
from locomotion.runtime.loop import ControlLoop
from locomotion.runtime.safety import SafetyCfg
from locomotion.runtime.udp import UdpRobot, spawn_robot_process

ROOT = Path(__file__).resolve().parents[1]


def ms(x) -> str:
    if x is None or len(x) == 0:
        return "- / - / -"
    a = 1000 * np.asarray(x)
    return f"{np.percentile(a, 50):.2f} / {np.percentile(a, 99):.2f} / {a.max():.2f}"


def one_run(policy: OnnxPolicy, a, robot_settings: list[str]) -> dict:
    settings = [f"pretrained={a.pretrained}", f"max_s={a.seconds + 30:g}", *robot_settings]
    if a.robot_timestep_s:
        settings.append(f"timestep_s={a.robot_timestep_s:g}")
    proc, address = spawn_robot_process(settings)
    robot = UdpRobot(address, process=proc)
    safety = SafetyCfg(soft_start_s=a.soft_start_s, max_state_age_s=a.max_state_age_s)
    r = ControlLoop(policy, robot, safety, command=(0.5, 0.0, 0.0)).run(a.seconds)
    return {"loop": r, "robot": robot.report}


def cpu_model() -> str:
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        return next(line.split(":", 1)[1].strip() for line in out.splitlines() if line.startswith("Model name"))
    except (OSError, StopIteration):
        return platform.processor() or "unknown"


def report_lines(name: str, run: dict) -> list[str]:
    r, robot = run["loop"], run["robot"] or {}
    lat = robot.get("latency_ms") or {}
    late = f"{lat.get('p50', 0):.2f} / {lat.get('p99', 0):.2f} / {lat.get('max', 0):.2f}" if lat.get("p50") else "-"
    damping = "-" if r.damping_at_s is None or r.reason.startswith("the run's end") else f"{r.damping_at_s:.3f} s"
    return [
        f"## {name}",
        f"ticks {r.ticks} (policy {r.policy_ticks}), late ticks {r.late_ticks}, "
        f"ticks without a new state {r.reused_states}, max state age {1000 * r.max_state_age_s:.1f} ms",
        f"period error p50 / p99 / max (ms): {ms(r.period_error_s)}",
        f"read to write p50 / p99 / max (ms): {ms(r.compute_s)}",
        f"state stamp to command at the robot p50 / p99 / max (ms): {late}",
        f"robot: {robot.get('states_sent')} states sent, {robot.get('dropped_states')} dropped; "
        f"{robot.get('commands')} commands applied, {robot.get('dropped_commands')} dropped; "
        f"{robot.get('watchdog_damping')} watchdog dampings; base x {robot.get('base_x_m', float('nan')):.2f} m, "
        f"height {robot.get('base_height_m', float('nan')):.2f} m",
        f"ended in {r.mode}: {r.reason}; damping from {damping}",
    ]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--pretrained", default="go1_flat")
    p.add_argument("--seconds", type=float, default=20.0)
    p.add_argument("--drop-rate", type=float, default=0.05)
    p.add_argument("--robot-timestep-s", type=float, default=None, help="the robot's physics and state rate")
    p.add_argument("--soft-start-s", type=float, default=1.0)
    p.add_argument("--max-state-age-s", type=float, default=0.1)
    p.add_argument("--json", default=None, help="also write the numbers here")
    a = p.parse_args()
    policy = OnnxPolicy(exported_policy(a.pretrained))
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    print(f"# runtime loopback: {a.pretrained}, {a.seconds:g} s per run, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
          f"commit {commit.stdout.strip()}, CPU {cpu_model()}")  # fmt: skip
    rate = a.drop_rate
    runs = {
        "clean": [],
        f"drops: {100 * rate:g} % of states and of commands": [f"drop_state_rate={rate}", f"drop_command_rate={rate}"],
        f"the robot stops sending at {a.seconds / 2:g} s": ["fault=stop_sending", f"fault_at_s={a.seconds / 2:g}"],
    }
    out = {}
    for name, settings in runs.items():
        run = one_run(policy, a, settings)
        print("\n".join(report_lines(name, run)), flush=True)
        r = run["loop"]
        out[name] = {"period_error_ms": ms(r.period_error_s), "robot": run["robot"], "reason": r.reason,
                     "damping_at_s": r.damping_at_s, "reused_states": r.reused_states, "late_ticks": r.late_ticks}  # fmt: skip
    if a.json:
        Path(a.json).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
