"""Refactors must not change behaviour: a fixed-seed rollout is bit-identical to the one recorded in
tests/fixtures (tests/rollout_fixture.py says how it is made and how to re-record it on purpose)."""
import numpy as np
import pytest

from tests.rollout_fixture import CASES, fixture_path, record


@pytest.mark.parametrize("case", sorted(CASES))
def test_rollout_matches_the_recorded_fixture(case):
    path = fixture_path(case)
    if not path.exists():
        pytest.skip(f"no {path.name} for this CPU kind (tests/rollout_fixture.py PER_CPU_KIND): record it with "
                    f"`python tests/rollout_fixture.py {case}` on a commit whose behaviour is trusted")
    want = np.load(path)
    got = record(case)
    assert sorted(got) == sorted(want.files)
    assert want["done"].sum() > 5, "the fixture must include falls"
    kinds = sorted(path.parent.glob(f"rollout_{case}*.npz"))  # a CPU kind's trajectory may have none (AVX2's teacher)
    assert any(np.load(p)["time_out"].sum() > 0 for p in kinds), "the case must include time-outs"
    for key in sorted(want.files):
        a, b = got[key], want[key]
        assert a.shape == b.shape, (key, a.shape, b.shape)
        bad = np.flatnonzero([not np.array_equal(x, y) for x, y in zip(a, b)])
        assert len(bad) == 0, f"{key} differs from step {bad[0]} on"
