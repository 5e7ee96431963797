import os

from terrains import TerrainConfig
from terrains.cli import export_terrain, main


def test_export_terrain_writes_mesh_and_previews(tmp_path):
    cfg = TerrainConfig(num_rows=1, num_cols=2, tile_size_m=4.0, border_m=0.5,
                        proportions={"pyramid_stairs": 1.0, "fractal": 1.0})
    out = export_terrain(cfg, str(tmp_path), name="t")
    for k in ("obj", "stl", "glb", "top_png", "3d_png"):
        assert os.path.getsize(out[k]) > 1000, k
    with open(out["top_png"], "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"


def test_main_export_from_yaml(tmp_path):
    y = tmp_path / "c.yaml"
    y.write_text("kind: plane\nnum_rows: 1\nnum_cols: 1\n")
    assert main(["export", "--config", str(y), "--out", str(tmp_path / "o"), "--no-previews"]) == 0
    assert (tmp_path / "o" / "c.obj").exists()
