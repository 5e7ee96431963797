import glob
import os

import numpy as np
import pytest
import yaml

from terrains import TerrainConfig, TerrainGrid

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FILES = sorted(glob.glob(os.path.join(ROOT, "conf", "terrain", "*.yaml")))


def test_expected_files_exist():
    names = {os.path.basename(f)[:-5] for f in FILES}
    assert {"flat", "fractal", "stairs", "blocks", "rough"} <= names


@pytest.mark.parametrize("path", FILES, ids=lambda p: os.path.basename(p))
def test_keys_are_exactly_config_fields_and_build(path):
    with open(path) as f:
        d = yaml.safe_load(f)
    assert set(d) == set(TerrainConfig.field_names())
    cfg = TerrainConfig.from_dict(d).validate()
    if os.path.basename(path) == "flat.yaml":
        assert cfg.kind == "plane"
    grid = TerrainGrid(cfg)
    assert np.all(np.isfinite(grid.origins_w))
    if os.path.basename(path) == "rough.yaml":
        assert len(set(grid.tile_types)) >= 6
