"""Trained policies shipped in the repo (pretrained/<name>/): a run dir (config.yaml, one checkpoint
model_<it>.pt without its optimizer state), its export (exported/*.onnx + .json) and its evaluation
(eval_*.json). `pretrained=<name>` in evaluate, replay, play and sim2sim names one; README's model cards
say what each does and which command trained it."""

from __future__ import annotations

from pathlib import Path

from locomotion.errors import ConfigError

PRETRAINED_DIR = Path(__file__).resolve().parent.parent / "pretrained"


def names() -> list[str]:
    if not PRETRAINED_DIR.is_dir():
        return []
    return sorted(p.name for p in PRETRAINED_DIR.iterdir() if (p / "config.yaml").is_file())


def directory(name: str, key: str = "pretrained") -> Path:
    if name not in names():
        raise ConfigError(key, f"no pretrained policy {name!r}; shipped: {', '.join(names()) or 'none'}")
    return PRETRAINED_DIR / name


def checkpoint(name: str, key: str = "pretrained") -> Path:
    d = directory(name, key)
    found = sorted(d.glob("model_*.pt"))
    if len(found) != 1:
        raise ConfigError(key, f"{d} should hold one model_<it>.pt, holds {len(found)}")
    return found[0]


def exported_policy(name: str, key: str = "pretrained") -> Path:
    d = directory(name, key)
    found = sorted((d / "exported").glob("*.onnx"))
    if not found:
        raise ConfigError(key, f"{d}/exported holds no .onnx")
    return found[0]


def output_dir(near: str | Path) -> Path:
    """Where a command writes what it makes of `near` (a checkpoint or export): beside it, except for a shipped
    policy, whose files in the repo stay as shipped: then outputs/pretrained/<name>/."""
    p = Path(near).resolve()
    if PRETRAINED_DIR in p.parents:
        name = p.relative_to(PRETRAINED_DIR).parts[0]
        out = Path("outputs") / "pretrained" / name
        out.mkdir(parents=True, exist_ok=True)
        return out
    return Path(near).parent
