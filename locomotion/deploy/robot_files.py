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


def _asset_dirs(roots: list[ET.Element], here: Path) -> dict[str, Path]:
    dirs = {"meshdir": here, "texturedir": here}
    for c in (c for root in roots for c in root.iter("compiler")):
        if c.get("assetdir"):
            dirs = dict.fromkeys(dirs, here / c.get("assetdir", ""))
        for k in dirs:
            if c.get(k):
                dirs[k] = here / c.get(k, "")
    return dirs


def _parse(path: Path) -> ET.Element:
    try:
        return ET.parse(path).getroot()
    except (ET.ParseError, OSError) as e:
        raise ConfigError("mjcf", f"{path}: {e}") from None


def asset_files(mjcf: Path) -> dict[str, Path]:
    """Every file the MJCF at mjcf needs besides itself, by its path relative to the MJCF's directory. As
    MuJoCo reads them: includes are spliced into the model (their paths relative to the main file's directory),
    assets resolved through the model's compiler meshdir / texturedir / assetdir. A missing file is a
    ConfigError naming it."""
    mjcf = Path(mjcf)
    here = mjcf.parent
    roots, found, todo = [], {}, [mjcf]
    while todo:
        root = _parse(todo.pop())
        roots.append(root)
        for el in root.iter("include"):
            f = here / el.get("file", "")
            if not f.is_file():
                raise ConfigError("mjcf", f"{mjcf.name} includes {el.get('file')}, not found at {f}")
            found[el.get("file", "")] = f
            todo.append(f)
    dirs = _asset_dirs(roots, here)
    for el in (el for root in roots for el in root.iter() if el.tag != "include" and el.get("file")):
        name = el.get("file", "")
        f = dirs[_DIR_OF.get(el.tag, "meshdir")] / name
        if not f.is_file():
            raise ConfigError("mjcf", f"{mjcf.name} names {name} ({el.tag}), not found at {f}")
        found[str(f.relative_to(here)) if f.is_relative_to(here) else str(f)] = f
    return found


def model_hashes(mjcf: Path) -> dict:
    """{"mjcf_sha256": ..., "assets": {relative path: sha256}}: what an export records of its robot."""
    return {
        "mjcf_sha256": sha256(Path(mjcf)),
        "assets": {k: sha256(f) for k, f in sorted(asset_files(Path(mjcf)).items())},
    }


OTHER_MODEL_HINT = "give mjcf=<file> to run it on another model of the robot on purpose"


def check_model(robot: dict, mjcf: Path, hint: str = OTHER_MODEL_HINT) -> None:
    """The MJCF (and its assets) must be the files the policy was trained on: a ConfigError naming the file
    and both hashes otherwise (hint: what the user can do about it, in this command)."""
    got = sha256(mjcf)
    want = robot["mjcf_sha256"]
    if got != want:
        raise ConfigError(
            "mjcf",
            f"{mjcf}: sha256 {got}, the policy was trained on {want} (robot.mjcf_sha256); {hint}",
        )
    files = asset_files(mjcf)
    for rel, want in (robot.get("assets") or {}).items():
        if rel not in files:
            raise ConfigError("mjcf", f"{mjcf}: names no {rel}, which the policy's model had (robot.assets)")
        got = sha256(files[rel])
        if got != want:
            raise ConfigError("mjcf", f"{files[rel]}: sha256 {got}, the policy was trained on {want} (robot.assets)")
