"""`terrain`: write any terrain config as a mesh (.obj, .stl, .glb) and PNG previews.

terrain terrain=stairs out_dir=outputs/stairs_preview
"""

from __future__ import annotations

import logging

from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig

from locomotion.apps._cli import run
from locomotion.envcfg import to_typed
from locomotion.terrain_export import export, validate

log = logging.getLogger(__name__)


def export_job(cfg: DictConfig) -> dict:
    paths = export(to_typed(cfg), HydraConfig.get().runtime.output_dir)
    for kind, p in paths.items():
        log.info(f"{kind}: {p}")
    return paths


def main():
    run("terrain_export", export_job, validate)


if __name__ == "__main__":
    main()
