"""The apps, in one list: each console script's name, the function it calls, its Hydra config (or its
settings' dataclass), what the Python API runs for it, and its one line of help. pyproject's
[project.scripts], `locomotion.api`, `locomotion.schemas` and every `--help` read it (tests/test_registry.py
checks pyproject against it).

Nothing project-side is imported here at module level (a console script starts here, before mujoco is
imported): every reference is a "module:attribute" string, loaded when used.
"""

from __future__ import annotations

import importlib
import os
import sys
from dataclasses import dataclass, field


@dataclass(frozen=True)
class App:
    name: str  # the console script
    main: str  # "module:function": the app's command line, argv from sys.argv
    help: str  # one line
    config: str | None = None  # a Hydra app: conf/<config>.yaml
    schema: str | None = None  # "module:Class": its settings (a Hydra app's <config>_schema)
    validate: str | None = None  # "module:function": validate(cfg), raises a ConfigError
    run: str | None = None  # "module:function": run(cfg, run_dir) -> run_dir, what `locomotion.api` calls
    usage: str = ""  # a plain command line's arguments (no key=value settings)
    choices: dict[str, str] = field(default_factory=dict)  # setting -> "module:CONSTANT" of its allowed values

    @property
    def entry(self) -> str:
        """What pyproject's [project.scripts] names for this app."""
        return f"{__name__}:{self.name.replace('-', '_')}"


APPS: dict[str, App] = {
    a.name: a
    for a in (
        App(
            "train",
            "locomotion.apps.train:main",
            "train a policy on the batched env: rsl-rl's PPO, or stable-baselines3's SAC with algo=sac",
            config="train",
            schema="locomotion.learn.ppo.ppo:TrainCfg",
            validate="locomotion.learn.ppo.ppo:validate_train",
            run="locomotion.apps.train:train_in",
        ),
        App(
            "evaluate",
            "locomotion.apps.evaluate:main",
            "a checkpoint on the velocity grid or a terrain scenario: a table, and its JSON beside the checkpoint",
            config="evaluate",
            schema="locomotion.eval.config:EvaluateCfg",
            validate="locomotion.eval.config:validate_evaluate",
            choices={"scenario": "locomotion.eval.config:SCENARIOS"},
        ),
        App(
            "distill",
            "locomotion.apps.distill:main",
            "a DAgger student (proprioception + noisy heights, GRU belief) from a trained teacher",
            config="distill",
            schema="locomotion.learn.distill.distill:DistillCfg",
            validate="locomotion.learn.distill.distill:validate_distill",
            run="locomotion.learn.distill.distill:distill",
        ),
        App(
            "adapt",
            "locomotion.apps.adapt:main",
            "RMA's phase 2: the adaptation module of a phase-1 policy",
            config="adapt",
            schema="locomotion.learn.distill.adapt:AdaptCfg",
            validate="locomotion.learn.distill.adapt:validate_adapt",
            run="locomotion.learn.distill.adapt:adapt",
        ),
        App(
            "terrain",
            "locomotion.apps.terrain:main",
            "write a terrain config as a mesh (.obj, .stl, .glb) and PNG previews",
            config="terrain_export",
            schema="locomotion.terrain_export:TerrainExportCfg",
            validate="locomotion.terrain_export:validate",
        ),
        App(
            "plot-run",
            "locomotion.learn.io.plots:main",
            "training curves of train runs: RUN_DIR/curves.png and RUN_DIR/reward_terms.png",
            usage="RUN_DIR [RUN_DIR ...]   a train run dir (holding metrics.csv)",
        ),
        App(
            "replay",
            "locomotion.apps.replay:main",
            "a checkpoint for duration_s on num_envs envs: a rerun recording (.rrd), optionally an MP4",
            config="replay",
            schema="locomotion.eval.replay:ReplayCfg",
            validate="locomotion.eval.replay:validate_replay",
        ),
        App(
            "sweep-summary",
            "locomotion.apps.sweep_summary:main",
            "a multirun's jobs in one table: MULTIRUN_DIR/summary.md, summary.csv and curves.png",
            usage="MULTIRUN_DIR   a sweep's dir (multirun/<date>/<time>)",
        ),
        App(
            "runs",
            "locomotion.apps.runs:main",
            "every run under outputs/ and multirun/: kind, task, robot, iterations, best error, latest checkpoint",
            usage="[ROOT ...]   where to look (default: outputs multirun)",
        ),
        App(
            "sim2sim",
            "locomotion.deploy.sim2sim:main",
            "an exported ONNX policy in plain MuJoCo, judged as `evaluate` judges it in the training env",
            schema="locomotion.deploy.scenarios:Sim2SimCfg",
            choices={"scenario": "locomotion.deploy.scenarios:SCENARIOS"},
        ),
        App(
            "play",
            "locomotion.deploy.play:main",
            "a policy live in MuJoCo's viewer, driven from the keyboard (rerun=true without a display)",
            schema="locomotion.deploy.play:PlayCfg",
        ),
        App(
            "export-policy",
            "locomotion.apps.export_policy:main",
            "(re-)export a checkpoint as ONNX + TorchScript with its metadata (into <run dir>/exported/)",
            schema="locomotion.apps.export_policy:ExportCfg",
        ),
        App(
            "runtime",
            "locomotion.runtime.app:main",
            "an exported policy on a robot (MuJoCo here, or a robot process over UDP) behind the safety layer",
            schema="locomotion.runtime.app:RuntimeCfg",
            choices={"robot": "locomotion.runtime.app:ROBOTS"},
        ),
    )
}


def load(ref: str):
    """ "module:attribute" -> the attribute."""
    module, _, attr = ref.partition(":")
    return getattr(importlib.import_module(module), attr)


def app_of_config(config: str) -> App:
    """The app whose Hydra config is conf/<config>.yaml."""
    found = [a for a in APPS.values() if a.config == config]
    if not found:
        known = ", ".join(a.config for a in APPS.values() if a.config)
        raise ValueError(f"app: unknown {config!r}; known: {known}")
    return found[0]


def headless_gl() -> None:
    """MuJoCo's offscreen rendering without a display: EGL, unless the user chose a backend (Linux only:
    macOS renders through CGL without a display)."""
    if sys.platform.startswith("linux") and not any(
        os.environ.get(k) for k in ("MUJOCO_GL", "DISPLAY", "WAYLAND_DISPLAY")
    ):
        os.environ["MUJOCO_GL"] = "egl"


def _main(name: str):
    if any(a in ("--help", "-h") for a in sys.argv[1:]):
        print(load("locomotion.apps.help:app_help")(name))
        return 0
    headless_gl()  # before the app's module imports mujoco
    return load(APPS[name].main)()


def train():
    return _main("train")


def evaluate():
    return _main("evaluate")


def distill():
    return _main("distill")


def adapt():
    return _main("adapt")


def terrain():
    return _main("terrain")


def plot_run():
    return _main("plot-run")


def replay():
    return _main("replay")


def sweep_summary():
    return _main("sweep-summary")


def runs():
    return _main("runs")


def sim2sim():
    return _main("sim2sim")


def play():
    return _main("play")


def export_policy():
    return _main("export-policy")


def runtime():
    return _main("runtime")
