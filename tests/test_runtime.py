"""The robot-side runtime (locomotion/runtime/): its messages, the safety layer's rules one by one, the loop
on MuJoCo in this process and on a robot process over UDP on 127.0.0.1 made to misbehave (each run ends in
damping, with its reason), bad input refused in one line before any command, and the import boundary.
Every network run is bounded (a few seconds) and binds free ports."""

from __future__ import annotations

import select
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from locomotion.deploy.policy import OnnxPolicy
from locomotion.pretrained import exported_policy
from locomotion.runtime.loop import ControlLoop
from locomotion.runtime.messages import (
    BYE, HELLO, ROBOT_DAMPING, LowCommand, LowState, MessageError, RobotInfo, pack_command, pack_state,
    unpack_command, unpack_state,
)  # fmt: skip
from locomotion.runtime.robot import MujocoRobot
from locomotion.runtime.safety import DAMPING, POLICY, SOFT_START, JointLimits, Safety, SafetyCfg, export_limits
from locomotion.runtime.udp import UdpRobot, spawn_robot_process

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def go1():
    return OnnxPolicy(exported_policy("go1_flat"))


def _state(n=12, feet=4, **kw) -> LowState:
    rng = np.random.default_rng(0)
    s = LowState(rng.normal(size=n), rng.normal(size=n), rng.normal(size=n), np.array([1.0, 0, 0, 0]),
                 rng.normal(size=3), np.array([0, 0, 9.81]), rng.normal(size=3), np.ones(feet), stamp_s=12.5, seq=7)  # fmt: skip
    for k, v in kw.items():
        setattr(s, k, v)
    return s


def test_messages_round_trip_and_a_wrong_packet_is_a_message_error():
    s = _state()
    back = unpack_state(pack_state(s), 12, 4)
    for k in LowState.ARRAYS:
        np.testing.assert_array_equal(getattr(back, k), getattr(s, k))
    assert (back.seq, back.stamp_s) == (7, 12.5)
    packet = pack_state(s)
    with pytest.raises(MessageError, match="444 bytes, 452 expected for 12 joints and 4 feet"):
        unpack_state(packet[:-8], 12, 4)
    with pytest.raises(MessageError, match="state message for 12 joints and 4 feet, the robot has 10 and 4"):
        unpack_state(packet, 10, 4)
    with pytest.raises(MessageError, match="not a state"):
        unpack_state(b"junk", 12, 4)
    c = LowCommand(
        np.ones(12), np.full(12, 35.0), np.full(12, 0.5), np.zeros(12), seq=3, state_seq=7, state_stamp_s=1.5
    )
    got = unpack_command(pack_command(c), 12)
    np.testing.assert_array_equal(got.kp_nm_rad, c.kp_nm_rad)
    assert (got.seq, got.state_seq, got.state_stamp_s) == (3, 7, 1.5)
    with pytest.raises(MessageError, match="command for 12 joints, the robot has 11"):
        unpack_command(pack_command(c), 11)
    c.q_target_rad[2] = np.nan
    with pytest.raises(MessageError, match="NaN"):
        unpack_command(pack_command(c), 12)
    assert _state(joint_vel_rad_s=np.full(12, np.nan)).non_finite() == ["joint_vel_rad_s"]


def _safety(**cfg) -> Safety:
    limits = JointLimits(np.full(2, -1.0), np.full(2, 1.0), np.array([10.0, 10.0]))
    return Safety(SafetyCfg(**cfg), limits, homing_rad=np.array([0.5, -0.5]), kp=np.full(2, 20.0), kd=np.full(2, 1.0))


def test_soft_start_ramps_from_the_measured_pose_to_homing_then_hands_over():
    s = _safety(soft_start_s=1.0)
    q0 = np.array([-0.3, 0.4])
    s.check(_state(2, joint_pos_rad=q0, stamp_s=10.0), q0, 10.0)
    np.testing.assert_allclose(s.soft_start_target(10.0), q0)
    mid = s.soft_start_target(10.5)
    np.testing.assert_allclose(mid, (q0 + s.homing) / 2)  # smoothstep's midpoint
    assert s.mode == SOFT_START
    np.testing.assert_allclose(s.soft_start_target(11.0), s.homing)
    assert s.mode == POLICY


def test_targets_are_clamped_into_the_joint_ranges_and_the_torque_limits():
    s = _safety(joint_limit_margin_rad=0.05)
    s.mode = POLICY
    q, qd = np.zeros(2), np.zeros(2)
    out = s.clamp(np.array([0.3, -0.9]), q, qd, tau_ff=np.zeros(2))
    assert out[1] == pytest.approx(-10.0 / 20.0)  # the torque limit binds first: 20 N m/rad x 0.5 rad = 10 N m
    assert out[0] == pytest.approx(0.3)
    qd = np.array([4.0, 0.0])  # moving: kd qd gives headroom for a larger target
    out = s.clamp(np.array([2.0, 0.0]), np.array([0.8, 0.0]), qd, tau_ff=np.zeros(2))
    assert out[0] == pytest.approx(0.95)  # the joint range less its margin
    tau = s.kp * (out - np.array([0.8, 0.0])) - s.kd * qd
    assert np.all(np.abs(tau) <= 10.0 + 1e-9)
    assert s.clamped == {"joint_limit": 1, "torque": 1}


def test_the_go1_exports_limits_are_its_mjcfs(go1):
    lim = export_limits(go1.meta)
    assert lim.lo_rad[0] == pytest.approx(-0.863) and lim.hi_rad[1] == pytest.approx(4.501)
    assert lim.effort_nm[2] == pytest.approx(35.55)


@pytest.mark.parametrize(
    "change, reason",
    [
        (dict(stamp_s=9.0), "state 1.000 s old > max_state_age_s=0.1"),
        (dict(imu_quat_wxyz=np.array([np.cos(0.5), np.sin(0.5), 0.0, 0.0])), "tilt 1.00 rad > max_tilt_rad=0.8"),
        (dict(gyro_rad_s=np.array([0.0, np.inf, 0.0])), "state: gyro_rad_s not finite"),
        (dict(flags=ROBOT_DAMPING), "the robot went to damping on its own"),
    ],
)
def test_each_e_stop_rule_latches_damping(change, reason):
    s = _safety()
    q = np.zeros(2)
    s.check(_state(2, stamp_s=10.0), q, 10.0)  # a healthy state: the robot follows
    assert s.mode == SOFT_START
    s.check(_state(2, **({"stamp_s": 10.0} | change)), q, 10.0)
    assert s.mode == DAMPING and s.reason.startswith(reason), s.reason
    s.check(_state(2, stamp_s=10.0), q, 10.0)  # healthy again: stays damping
    assert s.mode == DAMPING and s.reason.startswith(reason)


def test_the_state_message_gives_the_observation_sim2sim_builds(go1):
    """The runtime's observation, from a LowState, equals deploy/observations.py's from the same MjData."""
    from locomotion.deploy.observations import Robots, quat_rotate_inverse

    robot = MujocoRobot(go1.meta)
    body = robot.body
    with pytest.raises(MessageError, match="command for 11 joints, the robot has 12"):
        robot.write_command(LowCommand(np.ones(11), np.ones(11), np.ones(11), np.ones(11)))  # a joint short
    assert robot.read_state().flags & ROBOT_DAMPING  # damped, not crashed
    assert np.allclose(robot.read_state().accel_m_s2, 0.0, atol=1e-9)  # placed above the ground: falling freely
    hold = robot.body.index.homing_rad
    robot.write_command(LowCommand(hold, np.full(12, 35.0), np.full(12, 0.5), np.zeros(12)))
    body.step(150)  # landed and settled in the homing pose
    s = robot.read_state()
    up_b = quat_rotate_inverse(s.imu_quat_wxyz[None], np.array([[0.0, 0.0, 9.81]]))[0]
    np.testing.assert_allclose(s.accel_m_s2, up_b, atol=0.02)  # standing still: the specific force, g up
    assert s.foot_contact.tolist() == [1.0, 1.0, 1.0, 1.0]
    rng = np.random.default_rng(1)
    body.data.qvel[:] = rng.normal(size=body.model.nv)  # tumbling: every frame matters
    body.data.qpos[3:7] = [np.cos(0.3), np.sin(0.3) * 0.6, np.sin(0.3) * 0.8, 0.0]
    body.step(3)
    loop = ControlLoop(go1, robot, SafetyCfg())
    s = robot.read_state()
    mine = loop._policy_state(s, s.joint_pos_rad[loop.order], s.joint_vel_rad_s[loop.order])
    truth = Robots(body.model, body.index, [body.data]).read()
    for k in ("base_quat_w", "base_lin_vel_b", "base_ang_vel_b", "projected_gravity_b", "joint_pos", "joint_vel"):
        np.testing.assert_allclose(mine[k], truth[k], atol=1e-9, err_msg=k)


def test_in_process_the_policy_walks_after_the_soft_start_and_ends_damping(go1):
    robot = MujocoRobot(go1.meta)
    safety = SafetyCfg(soft_start_s=0.4, max_state_age_s=5.0)  # stamps are wall-clock: a loaded machine stalls
    r = ControlLoop(go1, robot, safety, command=(0.5, 0.0, 0.0)).run(2.4, paced=False)
    assert r.mode == DAMPING and r.reason.startswith("the run's end")
    cmds = list(robot.commands)
    assert cmds[-1].is_damping() and not any(c.is_damping() for c in cmds[:-1])
    np.testing.assert_allclose(cmds[0].q_target_rad, np.asarray(go1.meta["robot"]["homing_pose_rad"]), atol=0.05)
    base = robot.body.data.qpos[robot.body.index.base_qpos_adr : robot.body.index.base_qpos_adr + 3]
    assert r.ticks == 120 and r.policy_ticks == 100 and base[0] > 0.7 and base[2] > 0.2  # 2 s at 0.5 m/s, standing


# generous timeouts where a rule is not under test: a busy machine can hold a process back for 100 ms
PATIENT_ROBOT = ["pretrained=go1_flat", "max_s=30", "fault_at_s=0.9", "command_timeout_s=2"]


def _udp(go1, *robot_settings, duration_s=2.2, **safety):
    proc, address = spawn_robot_process([*PATIENT_ROBOT, *robot_settings])
    robot = UdpRobot(address, process=proc)
    cfg = dict(soft_start_s=0.3, max_state_age_s=2.0) | safety
    r = ControlLoop(go1, robot, SafetyCfg(**cfg), command=(0.3, 0.0, 0.0)).run(duration_s)
    assert robot.report is not None
    return r, robot.report


# the fault the robot process plays from 0.9 s after the first command, the e-stop's reason, the safety settings
MISBEHAVIOURS = {
    "stop_sending": ("state ", dict(max_state_age_s=0.3)),
    "stale_stamps": ("state ", dict(max_state_age_s=0.3)),
    "tilt": ("tilt ", {}),
    "nan": ("state: joint_pos_rad not finite", {}),
    "wrong_size": ("state message: 444 bytes, 452 expected", {}),
}


@pytest.mark.parametrize("fault", list(MISBEHAVIOURS))
def test_a_misbehaving_robot_process_ends_the_runtime_in_damping(go1, fault):
    reason, safety = MISBEHAVIOURS[fault]
    r, robot = _udp(go1, f"fault={fault}", **safety)
    assert r.mode == DAMPING and r.reason.startswith(reason), r.reason
    assert robot["policy_commands"] > 10  # the policy drove it before the fault
    assert robot["last_command_damping"] and robot["ended_by"] == "bye"


def test_a_healthy_robot_process_is_driven_by_the_policy_then_damped(go1):
    r, robot = _udp(go1, duration_s=2.0)
    assert r.reason.startswith("the run's end") and r.policy_ticks > 20
    assert robot["last_command_damping"] and robot["base_x_m"] > 0.1 and robot["base_height_m"] > 0.2
    assert robot["bad_commands"] == 0 and robot["latency_ms"]["p50"] is not None


def _receive(sock, n=12, feet=4) -> LowState:
    """The newest state after 0.1 s (the robot's reply to what was sent before)."""
    s = None
    time.sleep(0.1)
    while select.select([sock], [], [], 0)[0]:
        packet = sock.recv(65536)
        if packet.startswith(b"LRS1"):
            s = unpack_state(packet, n, feet)
    assert s is not None
    return s


def test_the_robot_process_damps_on_a_bad_command_and_when_commands_stop():
    proc, address = spawn_robot_process(["pretrained=go1_flat", "max_s=20", "command_timeout_s=0.2"])
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    try:
        sock.sendto(HELLO, address)
        assert select.select([sock], [], [], 10)[0]
        assert RobotInfo.unpack(sock.recv(65536)).joint_names[2] == "FR_calf_joint"
        hold = LowCommand(np.zeros(12), np.full(12, 20.0), np.full(12, 0.5), np.zeros(12), seq=1)
        sock.sendto(pack_command(hold), address)
        assert _receive(sock).flags == 0  # following our command
        short = LowCommand(np.zeros(11), np.full(11, 20.0), np.full(11, 0.5), np.zeros(11), seq=2)
        sock.sendto(pack_command(short), address)  # a command for 11 joints: the 12th one the model has no value for
        assert _receive(sock).flags & ROBOT_DAMPING
        hold.seq = 3
        sock.sendto(pack_command(hold), address)
        assert _receive(sock).flags == 0
        time.sleep(0.3)  # no command for longer than its timeout
        assert _receive(sock).flags & ROBOT_DAMPING
    finally:
        for _ in range(3):
            sock.sendto(BYE, address)
        out = proc.communicate(timeout=10)[0]
    report = __import__("json").loads(out.splitlines()[-1])
    assert report["bad_commands"] == 1 and "command for 11 joints, the robot has 12" in report["bad_command_error"]
    assert report["watchdog_damping"] == 1


def _runtime(*args, env=None):
    return subprocess.run([sys.executable, "-m", "locomotion.runtime.app", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=120, env=env)  # fmt: skip


def _one_error_line(p, *parts):
    lines = [x for x in p.stderr.splitlines() if x.strip()]
    assert p.returncode == 2 and len(lines) == 1 and lines[0].startswith("error: "), p.stderr[-2000:]
    for part in parts:
        assert part in lines[0], lines[0]
    assert "runtime:" not in p.stdout  # refused before the loop started


@pytest.mark.parametrize(
    "args, parts",
    [
        (["pretrained=go1_flat", "durtion_s=1"], ["durtion_s: unknown setting; settings: soft_start_s"]),
        (["pretrained=go1_flat", "robot=can"], ["robot: unknown 'can'; one of: mujoco, udp"]),
        (["pretrained=go1_flat", "duration_s=abc"], ["duration_s: expected a number, got 'abc'"]),
        (["pretrained=go1_flat", "max_tilt_rad=4"], ["max_tilt_rad: must be in (0, pi)"]),
        (["pretrained=teacher_rough"], ["observation term(s) height_scan_feet need more than the robot's own"]),
        (["pretrained=hexapod_directions"], ["policy: ", "cpg"]),  # its cpg_phase term, or its cpg action
        (["pretrained=go2"], ["no pretrained policy 'go2'"]),
    ],
)
def test_bad_settings_and_exports_are_refused_in_one_line(args, parts):
    _one_error_line(_runtime(*args), *parts)


def _robot_then_runtime(robot_settings: list[str], runtime_args: list[str]):
    proc, (host, port) = spawn_robot_process(["max_s=20", *robot_settings])
    p = _runtime(*runtime_args, "robot=udp", f"address={host}:{port}", "duration_s=1")
    out = proc.communicate(timeout=20)[0]
    return p, __import__("json").loads(out.splitlines()[-1])


def test_an_export_of_another_robot_is_refused_before_any_command():
    p, robot = _robot_then_runtime(["pretrained=a1_flat"], ["pretrained=go1_flat"])
    _one_error_line(p, "policy: an export for the robot 'go1'; this robot is 'a1'")
    assert robot["commands"] == 0 and robot["ended_by"] == "bye"


def test_a_policy_joint_the_robot_lacks_is_refused_before_any_command(tmp_path):
    mjcf = tmp_path / "go1_renamed.xml"
    mjcf.write_text((ROOT / "robots/go1/go1.xml").read_text().replace('"FR_calf_joint"', '"FR_knee_joint"'))
    renamed = ["pretrained=go1_flat", f"mjcf={mjcf}", 'joint_map={"FR_calf_joint": "FR_knee_joint"}']
    p, robot = _robot_then_runtime(renamed, ["pretrained=go1_flat"])
    _one_error_line(p, "robot: the robot has no joint FR_calf_joint that the policy drives", "FR_knee_joint")
    assert robot["commands"] == 0


def test_an_export_on_another_model_file_is_refused_before_a_robot_is_opened(tmp_path):
    """deploy's check of the robot's hashes (robot.mjcf_sha256): the file and both hashes in one line."""
    import json

    import onnx

    from locomotion.deploy.robot_files import sha256

    meta = json.loads((ROOT / "pretrained/go1_flat/exported/policy.json").read_text())
    changed = tmp_path / "go1.xml"
    changed.write_text((ROOT / "robots/go1/go1.xml").read_text().replace('name="trunk"', 'name="trunk" ', 1))
    model = onnx.load(str(ROOT / "pretrained/go1_flat/exported/policy.onnx"))
    del model.metadata_props[:]  # the metadata from the policy.json beside it
    onnx.save(model, str(tmp_path / "policy.onnx"))
    (tmp_path / "policy.json").write_text(json.dumps({**meta, "robot": {**meta["robot"], "mjcf": str(changed)}}))
    p = _runtime(f"policy={tmp_path / 'policy.onnx'}", "robot=udp", "duration_s=1")  # no robot process started
    _one_error_line(p, str(changed), sha256(changed), meta["robot"]["mjcf_sha256"], "re-export it against this one")
    assert "mjcf=" not in p.stderr  # the runtime takes no other model: the hint says what it can do


BLOCKER = """import sys
class _Blocked:
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in ("torch", "hydra", "omegaconf", "rsl_rl"):
            raise ImportError(f"{name} is blocked here (the deploy-only install has none)")
        return None
sys.meta_path.insert(0, _Blocked())
"""


def test_the_runtime_runs_with_torch_hydra_and_omegaconf_unimportable(tmp_path):
    """sitecustomize installs the blocker in this process and in the robot process it starts; the loop runs on
    MuJoCo in-process through the app, then on a robot process over UDP."""
    (tmp_path / "sitecustomize.py").write_text(BLOCKER)
    env = {"PYTHONPATH": f"{tmp_path}:{ROOT}", "PATH": "/usr/bin:/bin"}
    code = f"""import sys
try:
    import omegaconf
except ImportError:
    print('BLOCKED')
from locomotion.deploy.policy import OnnxPolicy
from locomotion.pretrained import exported_policy
from locomotion.runtime.app import RuntimeCfg, run
from locomotion.runtime.loop import ControlLoop
from locomotion.runtime.safety import SafetyCfg
from locomotion.runtime.udp import UdpRobot, spawn_robot_process
try:
    run(RuntimeCfg(pretrained='go1_flat', duration_s=1.0, soft_start_s=0.3, max_state_age_s=5.0))
    proc, address = spawn_robot_process({PATIENT_ROBOT!r})
    robot = UdpRobot(address, process=proc)
    safety = SafetyCfg(soft_start_s=0.3, max_state_age_s=2.0)
    r = ControlLoop(OnnxPolicy(exported_policy('go1_flat')), robot, safety).run(1.0)
    print('UDP', r.reason, robot.report['policy_commands'] > 0, robot.report['last_command_damping'])
finally:
    bad = sorted(m for m in sys.modules if m.split('.')[0] in ('torch', 'hydra', 'omegaconf', 'rsl_rl')
                 or m.startswith(('locomotion.env', 'locomotion.learn', 'locomotion.terms', 'locomotion.sim')))
    print('IMPORTED', bad)
"""
    p = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=120, env=env)
    assert p.returncode == 0, p.stderr[-2000:]
    assert "BLOCKED" in p.stdout and "IMPORTED []" in p.stdout, p.stdout
    assert "ended in damping: the run's end" in p.stdout, p.stdout  # the app, in-process
    assert "UDP the run's end (duration_s=1) True True" in p.stdout, p.stdout
