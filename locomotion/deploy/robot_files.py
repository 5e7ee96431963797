"""The robot model an export was trained on, as hashes: the MJCF's sha256 and every file it names (meshes,
textures, height fields, skins, included MJCFs), so a policy run against another model file is refused in
one line instead of walking on a robot it never saw (`robot.mjcf_sha256`, `robot.assets` in policy.json)."""

from __future__ import annotations

import hashlib
import xml.etree.ElementTree as ET
from pathlib import Path

from locomotion.errors import ConfigError

# element -> the compiler attribute naming its directory (MuJoCo's rules; assetdir sets both)
_DIR_OF = {"mesh": "meshdir", "skin": "meshdir", "hfield": "meshdir", "texture": "texturedir"}


def sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _asset_dirs(root: ET.Element, here: Path) -> dict[str, Path]:
    dirs = {"meshdir": here, "texturedir": here}
    for c in root.iter("compiler"):
        if c.get("assetdir"):
            dirs = dict.fromkeys(dirs, here / c.get("assetdir", ""))
        for k in dirs:
            if c.get(k):
                dirs[k] = here / c.get(k, "")
    return dirs


def asset_files(mjcf: Path) -> dict[str, Path]:
    """Every file the MJCF at mjcf needs besides itself, by its path relative to the MJCF's directory
    (includes followed; a missing file is a ConfigError naming it)."""
    mjcf = Path(mjcf)
    found: dict[str, Path] = {}
    todo = [mjcf]
    while todo:
        path = todo.pop()
        try:
            root = ET.parse(path).getroot()
        except (ET.ParseError, OSError) as e:
            raise ConfigError("mjcf", f"{path}: {e}") from None
        dirs = _asset_dirs(root, path.parent)
        for el in root.iter():
            name = el.get("file")
            if not name:
                continue
            f = path.parent / name if el.tag == "include" else dirs[_DIR_OF.get(el.tag, "meshdir")] / name
            if not f.is_file():
                raise ConfigError("mjcf", f"{path.name} names {name} ({el.tag}), not found at {f}")
            rel = Path(f).resolve()
            key = str(rel.relative_to(mjcf.parent.resolve()) if rel.is_relative_to(mjcf.parent.resolve()) else rel)
            found[key] = f
            if el.tag == "include":
                todo.append(f)
    return found


def model_hashes(mjcf: Path) -> dict:
    """{"mjcf_sha256": ..., "assets": {relative path: sha256}}: what an export records of its robot."""
    return {
        "mjcf_sha256": sha256(Path(mjcf)),
        "assets": {k: sha256(f) for k, f in sorted(asset_files(Path(mjcf)).items())},
    }


def check_model(robot: dict, mjcf: Path) -> None:
    """The MJCF (and its assets) must be the files the policy was trained on: a ConfigError naming the file
    and both hashes otherwise."""
    got = sha256(mjcf)
    want = robot["mjcf_sha256"]
    if got != want:
        raise ConfigError(
            "mjcf",
            f"{mjcf}: sha256 {got}, the policy was trained on {want} (robot.mjcf_sha256); "
            "give mjcf=<file> to run it on another model of the robot on purpose",
        )
    files = asset_files(mjcf)
    for rel, want in (robot.get("assets") or {}).items():
        if rel not in files:
            raise ConfigError("mjcf", f"{mjcf}: names no {rel}, which the policy's model had (robot.assets)")
        got = sha256(files[rel])
        if got != want:
            raise ConfigError("mjcf", f"{files[rel]}: sha256 {got}, the policy was trained on {want} (robot.assets)")
