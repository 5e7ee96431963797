"""Every command line of the README's code blocks runs as written, with a tiny budget appended (a few envs,
one iteration, a second of simulation): one process runs them all in turn, in a scratch directory, each
through its console script's entry (apps/registry.py), and reports each command's exit status.

Placeholders are filled with two tiny runs made first: `outputs/<run>` (the default task) and
`outputs/<teacher>` (the rough teacher). Commands that need what a quick test cannot give (a multi-process
launcher, an install, files of the user's own robot) are listed in NOT_HERE with the reason;
benchmarks/docs_commands_smoke.sh runs those too (minutes).

About 75 s on the 2-core AMD EPYC (2026-12-25), part of the default run that CI makes (`pytest -m 'not docs'`
leaves it out for a quick loop; `pytest -m docs tests/test_docs_commands.py` runs it alone).
"""

from __future__ import annotations

import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOT_HERE = {
    "python3 tasks.py": "creates .venv and installs the pinned packages",
    "torchrun": "two processes and a process group",
    "hydra/launcher=joblib": "a local process pool (joblib workers import everything again)",
    "robot=custom": "needs the user's own my.urdf and my.yaml",
}
TINY = {
    "train": "num_envs=16 algo.num_steps_per_env=2 max_iterations=1 max_time_min=null sim.num_threads=1 torch_threads=1 "
    "quick_check=false terrain.num_rows=1 terrain.num_cols=2",
    "distill": "num_envs=4 max_iterations=1 max_time_min=null num_threads=1 torch_threads=1",
    "adapt": "num_envs=4 max_iterations=1 max_time_min=null num_threads=1 torch_threads=1",
    "evaluate": "envs_per_command=1 num_threads=1 torch_threads=1 settle_s=0.2",
    "replay": "duration_s=0.2 num_envs=1 num_threads=1 video_width=64 video_height=48",
    "sim2sim": "envs_per_command=1 settle_s=0.2",
    "play": "keys=W key_interval_s=0.1 duration_s=0.2",
    "runtime": "duration_s=1 soft_start_s=0.3 max_state_age_s=5",  # a loaded machine's stalls are no e-stop here
    "terrain": "terrain.num_rows=1 terrain.num_cols=1",
}
# a preset whose own settings do not fit the tiny budget: what it needs beside it
PRESET_TINY = {"+experiment=seed002_ppo": "algo.ppo.num_mini_batches=1"}  # 512 mini-batches of 16 x 2048 steps
EPISODE_S = {"robustness": 5.5, "stairs_up": None, "stairs_down": 1.0}  # robustness: a push and 3 s after it
PLACEHOLDERS = [
    ("outputs/<run>/model_176.pt", "outputs/base/model_0.pt"),
    ("outputs/<run>/model_100.pt", "outputs/base/model_0.pt"),
    ("outputs/<teacher>/model_<it>.pt", "outputs/teacher/model_0.pt"),
    ("outputs/<run>", "outputs/base"),
    ("teacher5/run", "outputs/teacher"),
    ("multirun/<date>/<time>", "multirun/sweep"),
    ("outputs/teacher/run/model_494.pt", "outputs/teacher/model_0.pt"),
]


def readme_lines() -> list[str]:
    """Each command line of the README's bash blocks, comments off."""
    text = (ROOT / "README.md").read_text()
    lines = [re.sub(r"\s+#.*$", "", line).strip() for b in re.findall(r"```bash\n(.*?)```", text, re.S)
             for line in b.splitlines()]
    return [line for line in lines if line]


def readme_commands(lines: list[str]) -> list[str]:
    """`a && b` and `a; b` as two commands."""
    return [c.strip() for line in lines for c in re.split(r"&&|;", line) if c.strip()]


def why_not_here(command: str) -> str | None:
    return next((why for key, why in NOT_HERE.items() if key in command), None)


def tiny(command: str) -> list[str]:
    """argv of command with its placeholders filled and the tiny budget of its app after its own settings."""
    for placeholder, value in PLACEHOLDERS:
        command = command.replace(placeholder, value)
    argv = shlex.split(command)
    extra = TINY.get(argv[0], "").split()
    extra += [a for preset, more in PRESET_TINY.items() if preset in argv for a in more.split()]
    if argv[0] in ("evaluate", "sim2sim"):
        scenario = next((a.split("=", 1)[1] for a in argv if a.startswith("scenario=")), "velocity_grid")
        length = EPISODE_S.get(scenario, 1.0)
        extra += [f"episode_length_s={length}"] if length else ["stairs_time_limit_s=1"]
    if argv[0] == "replay" and any(a.startswith("terrain=") for a in argv):
        extra += ["terrain.num_rows=1", "terrain.num_cols=1"]
    if argv[0] == "train" and "-m" in argv:
        extra.append("hydra.sweep.dir=multirun/sweep")
    return argv + extra


def _run_all(commands: list[str]) -> list[dict]:
    """In this process, one after the other: {command, argv, code, seconds, tail}."""
    import contextlib
    import io
    import logging
    import time

    from locomotion.apps.registry import APPS, load

    results = []
    root = logging.getLogger()
    for command in commands:
        argv = tiny(command)
        handlers, level = list(root.handlers), root.level
        out, t0, code = io.StringIO(), time.perf_counter(), 0
        sys.argv = argv
        try:
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
                code = load(APPS[argv[0]].entry)() or 0
        except SystemExit as e:
            code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        except Exception as e:  # noqa: BLE001 - reported with the command
            code, _ = 1, out.write(f"{type(e).__name__}: {e}")
        finally:
            for h in list(root.handlers):
                if h not in handlers:
                    root.removeHandler(h)
                    h.close()
            root.handlers[:] = handlers
            root.setLevel(level)
            from hydra.core.global_hydra import GlobalHydra

            GlobalHydra.instance().clear()
        results.append({"command": command, "argv": argv, "code": code,
                        "seconds": round(time.perf_counter() - t0, 1), "tail": out.getvalue()[-1500:]})
    return results


SETUP = ["train hydra.run.dir=outputs/base", "train +experiment=teacher_rough hydra.run.dir=outputs/teacher"]


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    commands = readme_commands([line for line in readme_lines() if why_not_here(line) is None])
    scratch = tmp_path_factory.mktemp("docs")
    (scratch / "pretrained").symlink_to(ROOT / "pretrained")  # the README's commands run in the checkout
    env = dict(os.environ, PYTHONPATH=str(ROOT), MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"), WANDB_MODE="offline",
               WANDB_SILENT="true")
    p = subprocess.run([sys.executable, __file__, json.dumps(SETUP + commands)], cwd=scratch, env=env,
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-3000:]
    found = json.loads(p.stdout.splitlines()[-1])
    slowest = sorted(found, key=lambda r: -r["seconds"])[:8]
    print("slowest:", "; ".join(f"{r['seconds']} s {r['command']}" for r in slowest))
    return {r["command"]: r for r in found}, scratch


def test_the_readme_has_commands_and_the_quick_test_skips_few():
    lines = readme_lines()
    assert len(readme_commands(lines)) > 40
    assert sum(why_not_here(line) is not None for line in lines) <= 5


SHIPPED = [  # placeholders as shipped policies: what the quick check below composes against
    ("outputs/<run>/model_176.pt", "pretrained/go1_flat/model_400.pt"),
    ("outputs/<run>/model_100.pt", "pretrained/go1_flat/model_400.pt"),
    ("outputs/<teacher>/model_<it>.pt", "pretrained/teacher_rough/model_732.pt"),
    ("teacher5/run", "pretrained/teacher_rough"),
    ("outputs/teacher/run/model_494.pt", "pretrained/teacher_rough/model_732.pt"),
]


def test_every_readme_command_of_a_hydra_app_composes_and_validates(monkeypatch):
    """The default run's quick part: each README command's settings exist and pass the app's checks (the
    precheck every command runs before any work), placeholders as shipped policies; not those that name
    `latest` or sweep (-m), which need runs."""
    from locomotion import api
    from locomotion.apps.registry import APPS

    monkeypatch.chdir(ROOT)
    monkeypatch.setenv("WANDB_MODE", "offline")  # `train logger=wandb`: the README says to log in or go offline
    checked = 0
    for command in readme_commands([line for line in readme_lines() if why_not_here(line) is None]):
        for placeholder, value in SHIPPED:
            command = command.replace(placeholder, value)
        argv = shlex.split(command)
        app = APPS.get(argv[0])
        if app is None or app.config is None or "latest" in command or "-m" in argv or "<" in command:
            continue
        api.compose(app.config, argv[1:])
        checked += 1
    assert checked >= 30


@pytest.mark.docs
def test_every_readme_command_runs_as_written(results):
    by_command, _ = results
    failed = [f"{c}: exit {r['code']} ({' '.join(r['argv'])})\n{r['tail']}" for c, r in by_command.items()
              if r["code"] != 0]
    assert not failed, "\n\n".join(failed)


@pytest.mark.docs
def test_results_land_where_a_user_looks(results):
    """The evaluate and replay logs beside their results, not in outputs/eval/<time>/; no ./wandb/, no out/."""
    _, scratch = results
    base = scratch / "outputs" / "base"
    assert list(base.glob("replay_own_terrain_*.rrd")) and list(base.glob("replay_own_terrain_*.mp4"))
    assert list(base.glob("replay_own_terrain_*.log")) and list(base.glob("replay_stairs_*.rrd"))
    assert (base / "eval_velocity_grid.log").is_file() or (base / "eval_robustness.log").is_file()
    assert not (scratch / "outputs" / "eval").exists() and not (scratch / "outputs" / "replay").exists()
    assert not (scratch / "wandb").exists() and not (scratch / "out").exists()


if __name__ == "__main__":  # the runner: argv[1] is the JSON list of commands; prints the results as JSON
    print(json.dumps(_run_all(json.loads(sys.argv[1]))))
