#!/usr/bin/env python3
"""Set up the project's virtual environment and run its two jobs.

    python3 tasks.py train [hydra overrides...]   # the default training (Go1, flat ground, PPO)
    python3 tasks.py test  [pytest args...]       # lint, types and the test suite (what CI runs)

Needs only Python >= 3.11. The first call creates .venv/ and installs the pinned
dependencies (torch==2.13.0 first, so pip takes the CPU build; then every package at the version
constraints.txt names); later calls reuse it unless pyproject.toml or constraints.txt changed.
"""
import hashlib
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent
VENV = ROOT / ".venv"
BIN = VENV / ("Scripts" if os.name == "nt" else "bin")
PY = BIN / "python"
STAMP = VENV / ".installed"
TORCH = "torch==2.13.0"
CONSTRAINTS = ROOT / "constraints.txt"


def _run(cmd, **kw):
    print("+", " ".join(str(c) for c in cmd), flush=True)
    subprocess.run([str(c) for c in cmd], check=True, **kw)


def ensure_venv():
    want = hashlib.sha256(
        (ROOT / "pyproject.toml").read_bytes() + CONSTRAINTS.read_bytes() + TORCH.encode()
    ).hexdigest()
    if STAMP.exists() and STAMP.read_text() == want and PY.exists():
        return
    pip = [PY, "-m", "pip", "install", "--disable-pip-version-check"]  # pip's own lines: each package as it comes
    steps = [
        ("create the virtual environment .venv/", [sys.executable, "-m", "venv", VENV]) if not PY.exists() else None,
        (f"install {TORCH} (the CPU build, ~200 MB)", pip + [TORCH]),
        # [warp]: MuJoCo Warp, so that tests/test_warp_backend.py runs in CI instead of skipping (~150 MB download)
        ("install the project and its pinned dependencies (constraints.txt)", pip + ["-c", CONSTRAINTS, "-e", f"{ROOT}[dev,warp]"]),
    ]
    steps = [s for s in steps if s is not None]
    why = "first run" if not STAMP.exists() else "pyproject.toml or constraints.txt changed"
    print(f"setting up {VENV} ({why}): {len(steps)} steps, about 2-3 minutes", flush=True)
    t0 = time.time()
    for i, (what, cmd) in enumerate(steps, 1):
        print(f"[{i}/{len(steps)}] {what}", flush=True)
        _run(cmd)
    STAMP.write_text(want)
    print(f"{VENV} ready ({time.time() - t0:.0f} s)", flush=True)


def main(argv):
    if not argv or argv[0] not in ("train", "test"):
        print("usage: python3 tasks.py {train|test} [args...]", file=sys.stderr)
        return 2
    ensure_venv()
    job, rest = argv[0], argv[1:]
    env = dict(os.environ, MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))
    if job == "train":
        return subprocess.run([str(BIN / "train"), *rest], cwd=ROOT, env=env).returncode
    checks = [] if rest else [  # the full run (CI's): format, lint and types of locomotion/ and terrains/ first
        [BIN / "ruff", "format", "--check"],
        [BIN / "ruff", "check"],
        [BIN / "pyright"],
    ]
    # the full run spreads test files over one pytest-xdist worker per CPU (a test file's tests stay together, so
    # its module fixtures are built once); given arguments, pytest runs them in this process
    workers = ["-n", "auto", "--dist", "loadfile"] if not rest else []
    pytest = [PY, "-m", "pytest", "-q", "--durations=15", *workers, *(rest or ["tests"])]
    failed = []
    for cmd in [*checks, pytest]:
        print("+", " ".join(str(c) for c in cmd), flush=True)
        if subprocess.run([str(c) for c in cmd], cwd=ROOT, env=env).returncode != 0:
            failed.append(Path(str(cmd[0])).name if cmd is not pytest else "pytest")
    if failed:
        print(f"failed: {', '.join(failed)}", flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
