"""`export-policy`: (re-)export a checkpoint with its metadata (learn/io/export.py), e.g. a run from before the
metadata existed, or a shipped one.

    export-policy checkpoint=latest                       # into <run dir>/exported/
    export-policy checkpoint=outputs/<run>/model_500.pt out_dir=/tmp/go1
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from omegaconf import OmegaConf

from locomotion.deploy.cli import run_cli
from locomotion.errors import ConfigError
from locomotion.learn.io import checkpoints
from locomotion.learn.io.export import export_policy, policy_metadata
from locomotion.learn.io.policy import load_policy, probe_env
from locomotion.learn.io.runs import resolve_checkpoint


def export_checkpoint(checkpoint: str | Path, out_dir: str | Path | None = None) -> dict:
    """A checkpoint (train or distill) exported with its metadata; out_dir default: <run dir>/exported."""
    train_cfg, env = probe_env(checkpoint)
    policy = load_policy(checkpoint, env, train_cfg)
    out = Path(out_dir) if out_dir is not None else Path(checkpoint).parent / "exported"
    ckpt = checkpoints.read_checkpoint(checkpoint)
    name = "student" if "student_state_dict" in ckpt else "policy"
    run_config = OmegaConf.to_container(checkpoints.run_config_node(checkpoint), resolve=True)
    assert isinstance(run_config, dict)  # a run config is a mapping (run_config_node checks)
    return export_policy(policy, out, policy_metadata(env, run_config, model=policy), name=name)


@dataclass
class ExportCfg:
    checkpoint: str = ""  # a checkpoint file, a run dir, `latest` or a run name
    out_dir: str | None = None  # default: <run dir>/exported


def _export(cfg: ExportCfg) -> dict:
    if not cfg.checkpoint:
        raise ConfigError("checkpoint", "give checkpoint=<file, run dir, latest or run name>")
    paths = export_checkpoint(resolve_checkpoint(cfg.checkpoint), cfg.out_dir)
    print("\n".join(f"wrote {p}" for p in paths.values()))
    return paths


def main() -> None:
    run_cli(ExportCfg, _export)


if __name__ == "__main__":
    main()
