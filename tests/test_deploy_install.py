"""A deploy-only install: pyproject's `deploy` extra is what `sim2sim`, `play` and locomotion/deploy/ import,
and an installed (not editable) wheel finds its presets and shipped policies. The wheel is built from a copy
of the package's files (no build isolation: setuptools from this venv, nothing downloaded), installed into a
tmp dir, and run from there with every other dependency made unimportable."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import tomllib
from importlib import metadata
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
DEPLOY_MODULES = [
    f"locomotion.deploy.{p.stem}" for p in sorted((ROOT / "locomotion/deploy").glob("*.py")) if p.stem != "__init__"
]


def _dist(requirement: str) -> str:
    return re.split(r"[\s<>=!~;\[]", requirement, maxsplit=1)[0].lower().replace("_", "-")


def _closure(dists: set[str]) -> set[str]:
    """dists and every distribution they require (installed ones; extras' requirements left out)."""
    seen, todo = set(), list(dists)
    while todo:
        d = todo.pop()
        if d in seen:
            continue
        seen.add(d)
        try:
            reqs = metadata.requires(d) or []
        except metadata.PackageNotFoundError:
            continue
        todo += [_dist(r) for r in reqs if "extra ==" not in r]
    return seen


def blocked_modules() -> list[str]:
    """The top-level modules of every base dependency a deploy install does not bring (torch, hydra, omegaconf,
    rsl_rl, ...)."""
    base = {_dist(r) for r in PYPROJECT["project"]["dependencies"]}
    deploy = _closure({_dist(r) for r in PYPROJECT["project"]["optional-dependencies"]["deploy"]})
    owners = metadata.packages_distributions()
    return sorted(
        m
        for m, dists in owners.items()
        if {d.lower().replace("_", "-") for d in dists} & (base - deploy)
        and not {d.lower().replace("_", "-") for d in dists} & deploy
        and not m.startswith("_")
    )


def test_the_deploy_extra_is_numpy_mujoco_and_onnxruntime_pinned_as_the_base():
    deploy = PYPROJECT["project"]["optional-dependencies"]["deploy"]
    assert sorted(_dist(r) for r in deploy) == ["mujoco", "numpy", "onnxruntime"]
    base = set(PYPROJECT["project"]["dependencies"])
    assert set(deploy) <= base, "a deploy pin that differs from the base install's"
    blocked = blocked_modules()
    assert {"torch", "hydra", "omegaconf", "rsl_rl", "yaml", "onnx"} <= set(blocked), blocked
    assert not {"numpy", "mujoco", "onnxruntime"} & set(blocked)


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    """The wheel built from a copy of the package's files, installed (no dependencies) into a tmp dir."""
    src, site = tmp_path_factory.mktemp("src"), tmp_path_factory.mktemp("site")
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, src / name)
    for name in ("locomotion", "terrains", "robots", "conf", "pretrained"):
        shutil.copytree(ROOT / name, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "-q"]
    wheels = src / "dist"
    subprocess.run([*pip, "wheel", "--no-deps", "--no-build-isolation", "-w", str(wheels), str(src)], check=True,
                   cwd=src, timeout=300)
    (wheel,) = wheels.glob("*.whl")
    subprocess.run([*pip, "install", "--no-deps", "--no-index", "--target", str(site), str(wheel)], check=True,
                   timeout=300)
    return site


def _run_installed(site: Path, code: str, cwd: Path) -> subprocess.CompletedProcess:
    """code in a fresh interpreter that sees the installed copy (not this checkout), the blocked modules raising
    ImportError on import."""
    prelude = (
        "import sys, importlib.abc\n"
        f"BLOCKED = set({blocked_modules()!r})\n"
        "class Block(importlib.abc.MetaPathFinder):\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        "        if name.split('.')[0] in BLOCKED:\n"
        "            raise ImportError(f'{name} is not in the deploy install')\n"
        "sys.meta_path.insert(0, Block())\n"
        f"sys.path = [{str(site)!r}] + [p for p in sys.path if p not in ('', {str(ROOT)!r})]\n"
    )
    env = {"PATH": "/usr/bin:/bin", "MUJOCO_GL": "egl"}
    return subprocess.run([sys.executable, "-c", prelude + code], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=300)


def test_an_installed_wheel_finds_its_presets_shipped_policies_and_schema(installed, tmp_path):
    code = (
        "import json\n"
        "import locomotion, locomotion.pretrained as p, locomotion.deploy.play as play\n"
        "from locomotion.deploy import schema, scene\n"
        "print(json.dumps({'package': locomotion.__file__, 'names': p.names(),\n"
        "  'export': str(p.exported_policy('go1_flat')), 'terrains': sorted(x.stem for x in play.CONF_TERRAIN_DIR.glob('*.yaml')),\n"
        "  'schema': schema.SCHEMA_PATH.is_file(), 'robots': str(scene.ROBOTS_DIR)}))\n"
    )
    p = _run_installed(installed, code, tmp_path)
    assert p.returncode == 0, p.stderr[-3000:]
    got = json.loads(p.stdout.splitlines()[-1])
    assert Path(got["package"]).is_relative_to(installed)
    shipped = sorted(d.name for d in (ROOT / "pretrained").iterdir() if (d / "config.yaml").is_file())
    assert got["names"] == shipped
    assert Path(got["export"]).is_relative_to(installed) and Path(got["export"]).is_file()
    assert got["terrains"] == sorted(x.stem for x in (ROOT / "conf/terrain").glob("*.yaml"))
    assert got["schema"] and Path(got["robots"]).is_relative_to(installed)
    conf = sorted(str(f.relative_to(ROOT)) for f in (ROOT / "conf").rglob("*.yaml"))
    assert conf and all((installed / f).is_file() for f in conf), "a conf/ preset missing from the wheel"


def test_sim2sim_and_play_walk_go1_from_the_install_with_only_the_deploy_extra(installed, tmp_path):
    """The deploy modules import, a short sim2sim grid of the shipped go1_flat walks without a fall and tracks
    its commands, play's scripted W key walks it forward, and `sim2sim --help` lists its settings: torch, Hydra,
    OmegaConf and the other base dependencies unimportable throughout."""
    out = tmp_path / "grid.json"
    code = (
        "import importlib, runpy\n"
        f"for m in {DEPLOY_MODULES!r}: importlib.import_module(m)\n"
        f"sys.argv = ['sim2sim', 'pretrained=go1_flat', 'envs_per_command=1', 'episode_length_s=4', 'settle_s=1',"
        f" 'output_json={out}']\n"
        "try:\n"
        "    runpy.run_module('locomotion.deploy.sim2sim', run_name='__main__')\n"
        "except SystemExit as e:\n"
        "    assert not e.code, e.code\n"
        "from locomotion.deploy.play import PlayCfg, play\n"
        "x = play(PlayCfg(pretrained='go1_flat', keys='WWWWW', key_interval_s=0.2, duration_s=4.0)).sim.state\n"
        "print('PLAY_X', float(x['base_pos_w'][0, 0]), bool(x['base_pos_w'][0, 2] > 0.15))\n"
        "from locomotion.apps.registry import sim2sim as cli\n"
        "sys.argv = ['sim2sim', '--help']\n"
        "cli()\n"
        "print('LEAKED', sorted(m for m in sys.modules if m.split('.')[0] in BLOCKED))\n"
    )
    p = _run_installed(installed, code, tmp_path)
    assert p.returncode == 0, p.stderr[-3000:]
    assert "LEAKED []" in p.stdout, p.stdout
    assert "usage: sim2sim [key=value ...]" in p.stdout and "pretrained=<name>: a shipped policy" in p.stdout
    grid = json.loads(out.read_text())
    assert grid["summary"]["fall_rate"] == 0.0
    rows = {r["command"]: r for r in grid["rows"]}
    assert rows["forward_1.0"]["lin_vel_error_m_s"] < 0.3 and rows["turn_left_1.0"]["yaw_rate_error_rad_s"] < 0.3
    x, standing = p.stdout.split("PLAY_X ")[1].split()[:2]
    assert float(x) > 0.5 and standing == "True", p.stdout  # W steps vx to 0.5 m/s: about 1 m in 4 s
