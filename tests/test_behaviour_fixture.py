"""Refactors must not change behaviour: a fixed-seed rollout reproduces the one recorded in tests/fixtures
(tests/rollout_fixture.py says how it is made and how to re-record it on purpose).

What holds on every CPU, and is asserted on every CPU (no skip, no per-CPU fixture):
- the rollout is bit-identical between two runs on one machine;
- against the fixture, every robot's state within QPOS_ATOL_M and the same episode ends for the first
  HORIZON_STEPS steps, and the episode-end count over the whole rollout within END_COUNT_TOLERANCE.
Bit-exactness against the fixture does not hold across CPUs: torch's float32 kernels (AVX512 against AVX2
against none) differ in their last bits, and contacts turn that into other trajectories. Measured on this
fixture with torch's kernels forced to the baseline (ATEN_CPU_CAPABILITY=default, 2026-12-24): qpos differs
by <= 1.1e-7 after the first step; the first robot to drift past 1e-6 did so at step 31 (flat: 53); the episode
ends were the same count (flat 18, teacher 20). test_other_torch_kernels_stay_within_the_tolerance runs that.
"""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.rollout_fixture import CASES, fixture_path, installed_versions, record

HORIZON_STEPS = 20  # 0.4 s at 50 Hz
QPOS_ATOL_M = 1e-4
END_COUNT_TOLERANCE = 0.25  # fraction of the fixture's episode ends (at least 2)
ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def rollouts():
    cache: dict = {}

    def get(case: str) -> dict:
        if case not in cache:
            cache[case] = record(case)
        return cache[case]

    return get


def load_fixture(case: str):
    path = fixture_path(case)
    assert path.exists(), f"{path} is missing: record it with `python tests/rollout_fixture.py {case}`"
    want = np.load(path)
    have, recorded = list(installed_versions()), list(want["versions"])
    assert have == recorded, (
        f"{path.name} was recorded with {', '.join(recorded)}; installed: {', '.join(have)} "
        f"(install from constraints.txt, or move the pin: docs/reliability.md 'Moving a pin')"
    )
    return want


def mismatches(got: dict, want) -> list[str]:
    """What differs between a rollout and its fixture beyond what holds across CPUs (empty: it matches)."""
    keys = sorted(k for k in want.files if k != "versions")
    if sorted(k for k in got if k != "versions") != keys:
        return [f"keys {sorted(got)} != {keys}"]
    bad = []
    h = HORIZON_STEPS
    for key in ("qpos", "reward", "done", "time_out"):
        if got[key].shape != want[key].shape:
            bad.append(f"{key} shape {got[key].shape} != {want[key].shape}")
    if bad:
        return bad
    dq = np.abs(got["qpos"][:h] - want["qpos"][:h]).max()
    if not dq <= QPOS_ATOL_M:
        bad.append(f"qpos differs by {dq:.3g} within the first {h} steps (tolerance {QPOS_ATOL_M})")
    for key in ("done", "time_out"):
        steps = np.flatnonzero((got[key][:h] != want[key][:h]).any(1))
        if len(steps):
            bad.append(f"{key} differs at step {steps[0]}")
    if not np.allclose(got["reward"][:h], want["reward"][:h], rtol=1e-3, atol=1e-6):
        bad.append(f"reward differs within the first {h} steps")
    ends, ends_want = int(got["done"].sum()), int(want["done"].sum())
    if abs(ends - ends_want) > max(2, END_COUNT_TOLERANCE * ends_want):
        bad.append(f"{ends} episode ends in the rollout, the fixture has {ends_want}")
    return bad


@pytest.mark.parametrize("case", sorted(CASES))
def test_fixture_covers_falls_and_time_outs(case):
    want = load_fixture(case)
    assert want["done"].sum() > 5, "the fixture must include falls"
    assert want["time_out"].sum() > 0, "the fixture must include time-outs"


@pytest.mark.parametrize("case", sorted(CASES))
def test_rollout_is_bit_identical_between_two_runs(case, rollouts):
    a, b = rollouts(case), record(case)
    for key in sorted(a):
        steps = np.flatnonzero([not np.array_equal(x, y) for x, y in zip(a[key], b[key])])
        assert len(steps) == 0, f"{key} differs between two runs from step {steps[0]} on"


@pytest.mark.parametrize("case", sorted(CASES))
def test_rollout_matches_the_recorded_fixture(case, rollouts):
    want = load_fixture(case)
    assert mismatches(rollouts(case), want) == []


def test_a_changed_behaviour_is_caught():
    """The tolerance is not so loose that a real change passes: one robot's state moved by 1 mm, or one
    extra fall in the horizon, is a mismatch."""
    want = load_fixture("flat")
    got = {k: np.array(want[k]) for k in want.files}
    assert mismatches(got, want) == []
    moved = {**got, "qpos": got["qpos"].copy()}
    moved["qpos"][5, 2, 0] += 1e-3
    assert any("qpos" in m for m in mismatches(moved, want))
    fell = {**got, "done": got["done"].copy()}
    fell["done"][3, 1] = ~fell["done"][3, 1]
    assert any("done" in m for m in mismatches(fell, want))


def test_other_torch_kernels_stay_within_the_tolerance():
    """Another CPU kind, as far as one machine can show it: torch's baseline kernels instead of this CPU's."""
    code = (
        "import sys, torch; torch.set_num_threads(1); sys.path[0] = '.'\n"
        "from tests.rollout_fixture import CASES, record\n"
        "from tests.test_behaviour_fixture import load_fixture, mismatches\n"
        "bad = {c: mismatches(record(c), load_fixture(c)) for c in sorted(CASES)}\n"
        "print(bad); sys.exit(1 if any(bad.values()) else 0)\n"
    )
    env = dict(os.environ, ATEN_CPU_CAPABILITY="default")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
