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


USER_TERRAIN = '''
import numpy as np
from terrains.types import TileGeometry, register_terrain


@register_terrain("ridge", defaults=dict(height_max_m=0.1))
def ridge(difficulty, rng, params):
    n = round(params["tile_size_m"] / params["horizontal_scale_m"]) + 1
    z = np.zeros((n, n))
    z[:, n // 2] = difficulty * params["height_max_m"]
    return TileGeometry(z, bounds=(0.0, params["height_max_m"]))
'''


@pytest.fixture
def user_terrain_module(tmp_path, monkeypatch):
    (tmp_path / "my_terrains.py").write_text(USER_TERRAIN)
    monkeypatch.syspath_prepend(str(tmp_path))
    yield "my_terrains"
    sys.modules.pop("my_terrains", None)
    TERRAIN_TYPES.pop("ridge", None)


@pytest.mark.parametrize("sep", [".", ":"])
def test_a_terrain_type_named_by_dotted_path_is_imported_and_built(user_terrain_module, sep):
    name = f"{user_terrain_module}{sep}ridge"
    cfg = TerrainConfig(num_rows=2, num_cols=1, difficulty_range=[1.0, 1.0], proportions={name: 1.0},
                        params={name: {"height_max_m": 0.2}})
    g = TerrainGrid(cfg)
    assert g.tile_types == [name]
    assert g.heightmap.max() == pytest.approx(0.2)  # the ridge at full difficulty, with the overridden height
    with pytest.raises(ValueError, match=rf"params\.{name}\.height_m: unknown parameter"):
        TerrainConfig(proportions={name: 1.0}, params={name: {"height_m": 0.2}}).validate()


@pytest.mark.parametrize(("name", "says"), [
    ("no_such_type", "unknown terrain type 'no_such_type'"),
    ("no_such_pkg.ridge", "cannot import it"),
    ("numpy.zeros", "not a function decorated with terrains.types.register_terrain"),
])
def test_a_bad_terrain_type_is_refused_in_one_line(name, says):
    with pytest.raises(ValueError, match=f"proportions.{name}: .*{says}") as e:
        TerrainConfig(proportions={name: 1.0}).validate()
    assert "\n" not in str(e.value)
