"""`terrain`: write any terrain config as a mesh (.obj, .stl, .glb) and PNG previews.

    terrain terrain=stairs out_dir=outputs/stairs_preview
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Optional

from hydra.core.config_store import ConfigStore
from hydra.core.hydra_config import HydraConfig
from omegaconf import OmegaConf

from locomotion.apps._cli import run
from locomotion.config import ConfigError, TerrainSchema, validate_terrain
from terrains import TerrainConfig


@dataclass
class TerrainExportCfg:
    terrain: TerrainSchema = field(default_factory=TerrainSchema)  # conf/terrain_export.yaml picks rough
    out_dir: Optional[str] = None  # default: the Hydra run dir
    name: str = "terrain"
    formats: List[str] = field(default_factory=lambda: ["obj", "stl", "glb"])
    previews: bool = True


ConfigStore.instance().store(name="terrain_export_schema", node=TerrainExportCfg)
FORMATS = ("obj", "stl", "glb")


def validate(cfg) -> None:
    for f in cfg.formats:
        if f not in FORMATS:
            raise ConfigError("formats", f"unknown format {f!r}; known: {', '.join(FORMATS)}")
    validate_terrain(cfg.terrain)


def export(cfg) -> dict:
    from terrains.cli import export_terrain
    out = cfg.out_dir or HydraConfig.get().runtime.output_dir
    tc = TerrainConfig.from_dict(OmegaConf.to_container(cfg.terrain, resolve=True))
    paths = export_terrain(tc, out, name=cfg.name, formats=list(cfg.formats), previews=cfg.previews)
    for kind, p in paths.items():
        print(f"{kind}: {p}")
    return paths


def main():
    run("terrain_export", export, validate)


if __name__ == "__main__":
    main()
