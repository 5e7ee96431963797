"""`terrain`'s schema and job: any terrain config written as a mesh (.obj, .stl, .glb) and PNG previews."""

from __future__ import annotations

from dataclasses import dataclass, field

from locomotion.envcfg import TerrainSchema, terrain_config, validate_terrain
from locomotion.errors import Bound, ConfigError, bounded, check_bounds

FORMATS = ("obj", "stl", "glb")


@dataclass
class TerrainExportCfg:
    terrain: TerrainSchema = field(default_factory=TerrainSchema)  # conf/terrain_export.yaml picks rough
    out_dir: str | None = None  # default: the Hydra run dir
    name: str = "terrain"
    formats: list[str] = field(default_factory=lambda: ["obj", "stl", "glb"])
    previews: bool = True
    verbose: int = bounded(1, Bound(0, 2, integer=True))  # 0: warnings only, 1: progress, 2: debug


def validate(cfg) -> None:
    check_bounds(cfg)
    for f in cfg.formats:
        if f not in FORMATS:
            raise ConfigError("formats", f"unknown format {f!r}; known: {', '.join(FORMATS)}")
    validate_terrain(cfg.terrain)


def export(cfg, out_dir: str) -> dict:
    """Writes the meshes and previews into cfg.out_dir (or out_dir); returns {kind: path}."""
    from terrains.cli import export_terrain

    return export_terrain(
        terrain_config(cfg.terrain),
        cfg.out_dir or out_dir,
        name=cfg.name,
        formats=list(cfg.formats),
        previews=cfg.previews,
    )
