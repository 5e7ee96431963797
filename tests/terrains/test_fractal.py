import numpy as np
import pytest

from terrains import TERRAIN_TYPES, TerrainConfig, resolve_params

CFG = TerrainConfig()


def tile(d=1.0, seed=0, **over):
    p = resolve_params("fractal", over, CFG)
    return TERRAIN_TYPES["fractal"].fn(d, np.random.default_rng(seed), p).heightmap


def corr_length(h, hs=0.1):
    """Lag (m) at which the x-autocorrelation first drops below 0.5."""
    h = h - h.mean()
    var = (h * h).mean()
    for lag in range(1, h.shape[1] // 2):
        c = (h[:, :-lag] * h[:, lag:]).mean() / var
        if c < 0.5:
            return lag * hs
    return np.inf


def test_seed001_preset():
    p = resolve_params("fractal", {"preset": "seed001"}, CFG)
    assert (p["octaves"], p["amplitude_m"], p["frequency"], p["gain"], p["lacunarity"]) == (2, 0.02, 10.0, 0.25, 2.0)


@pytest.mark.parametrize("amp", [0.01, 0.02, 0.1])
def test_amplitude_bound(amp):
    for seed in range(5):
        h = tile(seed=seed, amplitude_m=amp)
        assert np.abs(h).max() <= amp + 1e-12
        assert np.abs(h).max() > 0.3 * amp  # actually uses the range


def test_doubling_amplitude_doubles_std():
    a = tile(seed=3, amplitude_m=0.02)
    b = tile(seed=3, amplitude_m=0.04)
    assert b.std() / a.std() == pytest.approx(2.0, rel=1e-9)


def test_difficulty_scales_amplitude():
    assert np.abs(tile(d=0.0)).max() == 0.0
    s = [tile(d=d, seed=1).std() for d in (0.25, 0.5, 1.0)]
    assert s[0] < s[1] < s[2]
    assert s[1] / s[2] == pytest.approx(0.5, rel=1e-9)


def test_higher_frequency_shorter_correlation():
    lens = [np.mean([corr_length(tile(seed=s, frequency=f, octaves=1)) for s in range(4)])
            for f in (4.0, 8.0, 16.0)]
    assert lens[0] > lens[1] > lens[2]
    # correlation length ~ 1/frequency (tile 8 m): roughly halves per doubling
    assert 1.4 < lens[0] / lens[1] < 2.8 and 1.4 < lens[1] / lens[2] < 2.8


def test_more_gain_more_high_frequency_roughness():
    smooth = tile(seed=2, gain=0.1, octaves=4)
    rough = tile(seed=2, gain=0.9, octaves=4)
    g = lambda h: np.abs(np.diff(h, axis=1)).mean() / h.std()
    assert g(rough) > g(smooth)


def test_spawn_patch_flat():
    h = tile(seed=4, amplitude_m=0.1)
    n = h.shape[0] // 2
    assert np.all(h[n - 5:n + 6, n - 5:n + 6] == 0.0)
