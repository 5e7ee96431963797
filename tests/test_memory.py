"""The memory estimate (locomotion/memory.py): calibrated against real batches, and a huge num_envs refused fast."""

import json
import re
import subprocess
import sys
import time

import pytest

from locomotion import memory
from locomotion.errors import ConfigError

# RSS growth of a real BatchSim (and a whole env) in a fresh process, so that nothing else has grown it
MEASURE = r"""
import gc, json, sys
import torch
from locomotion import memory
from locomotion.env import LocomotionEnv
from locomotion.envcfg import make_env_cfg
from locomotion.robot import build_scene
from locomotion.sim import BatchSim

def rss_bytes():
    line = next(l for l in open("/proc/self/status") if l.startswith("VmRSS:"))
    return int(line.split()[1]) * 1024

torch.set_num_threads(1)
cfg = lambda n: make_env_cfg(num_envs=n, **{"sim.num_threads": 1})
model, _ = build_scene(cfg(1).robot, cfg(1).sim)
LocomotionEnv(cfg(1))  # one-time allocations (imports, the per-thread MjData) out of the way
name, n = sys.argv[1], int(sys.argv[2])
gc.collect()
before = rss_bytes()
if name == "env":
    env = LocomotionEnv(cfg(n))
    env.step(torch.zeros(n, env.num_actions))
    estimate = memory.batch_bytes(model, n)
else:
    sim = BatchSim(model, n, num_threads=1, skip_static=name == "persistent")
    sim.step(10)
    estimate = n * memory.mujoco_bytes_per_env(model, persistent=name == "persistent")
out = [rss_bytes() - before, estimate]
print(json.dumps(out))
"""


@pytest.fixture(scope="module")
def model():
    from locomotion.envcfg import make_env_cfg
    from locomotion.robot import build_scene

    cfg = make_env_cfg(num_envs=8)
    return build_scene(cfg.robot, cfg.sim)[0]


@pytest.fixture
def available():
    got = memory.available_bytes()
    if got is None:
        pytest.skip("no /proc/meminfo or cgroup limit here: the check is skipped")
    return got


@pytest.mark.parametrize("name, num_envs", [("batch", 4096), ("persistent", 512), ("env", 4096)])
def test_estimate_within_2x_of_measured_rss(name, num_envs):
    argv = [sys.executable, "-c", MEASURE, name, str(num_envs)]
    run = subprocess.run(argv, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    measured, estimate = json.loads(run.stdout.splitlines()[-1])
    print(f"{name} x {num_envs}: measured {measured / num_envs:.0f} B/env, estimated {estimate / num_envs:.0f}")
    assert 0.5 * measured <= estimate <= 2.0 * measured, (measured, estimate)


def test_huge_num_envs_refused_within_a_second(model, available):
    start = time.perf_counter()
    with pytest.raises(ConfigError) as e:
        memory.check_fits(model, 50_000_000)
    assert time.perf_counter() - start < 1.0
    msg = str(e.value)
    assert e.value.key == "num_envs" and "\n" not in msg
    m = re.fullmatch(
        r"num_envs: 50000000 envs need about ([\d.]+) GB \(.+ each: .+\), ([\d.]+) GB is available; "
        r"at most (\d+) fit",
        msg,
    )
    assert m, msg
    need_gb, available_gb, most = float(m[1]), float(m[2]), int(m[3])
    assert need_gb > available_gb == pytest.approx(available / 1e9, rel=0.05)
    memory.check_fits(model, most)  # the largest N quoted fits


def test_batchsim_checks_before_allocating(model, available):
    from locomotion.sim import BatchSim

    start = time.perf_counter()
    with pytest.raises(ConfigError, match="^num_envs: "):
        BatchSim(model, 50_000_000, num_threads=1)
    assert time.perf_counter() - start < 1.0


def test_small_num_envs_pass(model, available):
    memory.check_fits(model, 64)
    memory.check_fits(model, 64, persistent=True)
    assert memory.batch_bytes(model, 64) < memory.batch_bytes(model, 64, persistent=True) < available


def test_message_names_the_key_and_a_limit_that_fits(model, monkeypatch):
    monkeypatch.setattr(memory, "available_bytes", lambda: 2_000_000_000)
    with pytest.raises(ConfigError, match=r"^sweep\.num_envs: .*, 2\.0 GB is available; at most \d+ fit$") as e:
        memory.check_fits(model, 10_000_000, key="sweep.num_envs")
    most = int(str(e.value).split("at most ")[1].split()[0])
    memory.check_fits(model, most)
    assert memory.batch_bytes(model, most) > 0.95 * 2_000_000_000  # rounded to two digits, not far below
