import subprocess
import sys

import numpy as np
import pytest

from terrains import TERRAIN_TYPES, TerrainConfig, TerrainGrid
from terrains.types import TileGeometry, centred_coords, lerp, register_terrain, spawn_mask


@pytest.fixture
def waves():
    @register_terrain("waves", defaults=dict(amplitude_min_m=0.0, amplitude_max_m=0.1, wavelength_m=1.0))
    def _waves(difficulty, rng, params) -> TileGeometry:
        a = lerp(params["amplitude_min_m"], params["amplitude_max_m"], difficulty)
        dx, dy = centred_coords(params)
        z = a * np.sin(2 * np.pi * dx / params["wavelength_m"])
        z[spawn_mask(params)] = 0.0
        return TileGeometry(z, bounds=(-a, a))

    yield "waves"
    TERRAIN_TYPES.pop("waves")


def test_docs_example_type(waves):
    g = TerrainGrid(TerrainConfig(num_rows=2, num_cols=1, proportions={waves: 1.0},
                                  params={waves: {"wavelength_m": 2.0}}))
    assert g.tile_types == ["waves"]
    assert 0.09 < g.heightmap.max() <= 0.1 + 1e-12
    with pytest.raises(ValueError, match="params.waves.wavelength"):
        TerrainConfig(proportions={waves: 1.0}, params={waves: {"wavelength": 2.0}}).validate()


def test_package_imports_only_allowed_modules():
    code = ("import sys, terrains, terrains.cli; "
            "bad=[m for m in ('locomotion','robots','matplotlib','yaml','torch') if m in sys.modules]; "
            "print(bad); sys.exit(1 if bad else 0)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       cwd=__import__("os").path.dirname(__import__("os").path.dirname(
                           __import__("os").path.dirname(__import__("os").path.abspath(__file__)))))
    assert r.returncode == 0, r.stdout + r.stderr
