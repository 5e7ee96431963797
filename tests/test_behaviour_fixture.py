"""Refactors must not change behaviour: a fixed-seed rollout is bit-identical to the one recorded in
tests/fixtures (tests/rollout_fixture.py says how it is made and how to re-record it on purpose)."""
import numpy as np
import pytest

from tests.rollout_fixture import CASES, FIXTURE_DIR, record


@pytest.mark.parametrize("case", sorted(CASES))
def test_rollout_matches_the_recorded_fixture(case):
    want = np.load(FIXTURE_DIR / f"rollout_{case}.npz")
    got = record(case)
    assert sorted(got) == sorted(want.files)
    assert want["done"].sum() > 5 and want["time_out"].sum() > 0, "the fixture must include falls and time-outs"
    for key in sorted(want.files):
        a, b = got[key], want[key]
        assert a.shape == b.shape, (key, a.shape, b.shape)
        bad = np.flatnonzero([not np.array_equal(x, y) for x, y in zip(a, b)])
        assert len(bad) == 0, f"{key} differs from step {bad[0]} on"
