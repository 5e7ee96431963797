"""One list of apps (locomotion/apps/registry.py): pyproject's console scripts, the Python API and the schemas
read it, every console script answers --help with its own settings, and a console script without a display
renders through EGL."""

import dataclasses
import re
import sys
import tomllib
from pathlib import Path

import pytest

from locomotion.apps import registry
from locomotion.apps.registry import APPS, load

ROOT = Path(__file__).resolve().parents[1]


def test_pyproject_console_scripts_are_the_registry():
    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    assert scripts == {a.name: a.entry for a in APPS.values()}
    for a in APPS.values():
        assert callable(load(a.entry)) and callable(load(a.main))


def test_the_schemas_and_the_api_read_the_registry():
    from locomotion import api
    from locomotion.schemas import SCHEMAS

    assert SCHEMAS == {a.config: load(a.schema) for a in APPS.values() if a.config and a.schema}
    for a in APPS.values():
        if a.config and (ROOT / "conf" / f"{a.config}.yaml").is_file():
            assert a.validate, a.name
    with pytest.raises(ValueError, match="app: unknown 'trian'; known: train, evaluate"):
        api.compose("trian")


@pytest.mark.parametrize("name", list(APPS))
def test_every_console_script_answers_help_with_its_own_settings(name, monkeypatch, capsys):
    app = APPS[name]
    monkeypatch.setattr(sys, "argv", [name, "--help"])
    assert load(app.entry)() in (0, None)
    out = capsys.readouterr().out
    assert out.startswith(f"{name}: {app.help}")
    assert "Key '--help'" not in out and "no runs under" not in out
    if app.schema:
        cls = load(app.schema)
        for f in dataclasses.fields(cls):
            assert f"  {f.name}" in out, f"{name} --help does not show {f.name}"
    else:
        assert f"usage: {name} {app.usage}" in out


def test_evaluate_help_lists_its_settings_not_trains_groups(monkeypatch, capsys):
    monkeypatch.setattr(sys, "argv", ["evaluate", "--help"])
    registry.evaluate()
    out = capsys.readouterr().out
    assert "scenario=velocity_grid" in out and "stairs_up" in out and "pretrained=<name>" in out
    assert "envs_per_command=32" in out
    assert "robot: a1" not in out  # train's config groups


def test_help_shows_a_hydra_apps_composed_defaults(monkeypatch, capsys):
    monkeypatch.setattr(sys, "argv", ["train", "-h"])
    registry.train()
    out = capsys.readouterr().out
    assert "algo=ppo_fast" in out and "sim=100hz" in out  # conf/train.yaml's defaults list, not the schema's
    assert "num_envs=1024" in out and "logger=tensorboard" in out


@pytest.mark.parametrize(
    "env, expected",
    [
        ({}, "egl"),
        ({"DISPLAY": ":0"}, None),
        ({"WAYLAND_DISPLAY": "wayland-0"}, None),
        ({"MUJOCO_GL": "osmesa"}, "osmesa"),
    ],
)
def test_a_console_script_without_a_display_chooses_egl(env, expected, monkeypatch):
    for k in ("MUJOCO_GL", "DISPLAY", "WAYLAND_DISPLAY"):
        monkeypatch.delenv(k, raising=False)
    for k, v in env.items():
        monkeypatch.setenv(k, v)
    monkeypatch.setattr(sys, "platform", "linux")
    registry.headless_gl()
    import os

    assert os.environ.get("MUJOCO_GL") == expected


TINY_SAC = ["quick_check=false", "algo=sac", "num_envs=8", "algo.num_steps_per_env=4", "max_iterations=2",
            "max_time_min=null", "sim.num_threads=1", "torch_threads=1", "algo.sac.batch_size=16",
            "algo.sac.learning_starts=8", "algo.sac.buffer_size=200", "algo.actor_hidden_dims=[16]",
            "algo.critic_hidden_dims=[16]", "export=false"]


def test_api_train_runs_the_algorithm_it_is_given(tmp_path, monkeypatch):
    """api.train(["algo=sac"]) ran PPO: the API had its own copy of the app list and dispatch."""
    from locomotion import api
    from locomotion.learn.sac.sac_checkpoints import BUFFER_FILE

    monkeypatch.chdir(tmp_path)
    run = api.train(TINY_SAC)
    assert (run / BUFFER_FILE).is_file()  # SAC's replay buffer: PPO writes none
    assert run.parent.parent == Path("outputs") and run.name.endswith("_train")


def test_the_docs_list_every_app():
    text = (ROOT / "docs" / "architecture.md").read_text()
    listed = re.search(r"apps/\s+the entry points, a few lines each: (.*?); registry\.py", text, re.S)
    assert listed and [a.strip() for a in re.split(r",\s*", listed.group(1).replace("\n", " "))] == list(APPS)


def test_runs_and_sweep_summary_take_help_as_help_not_as_a_path(capsys):
    from locomotion.apps.runs import main as runs_main
    from locomotion.apps.sweep_summary import main as sweep_main

    assert runs_main(["--help"]) == 0 and sweep_main(["-h"]) == 0
    out = capsys.readouterr().out
    assert "usage: runs [ROOT ...]" in out and "usage: sweep-summary MULTIRUN_DIR" in out
