"""A newcomer's first hour (#67): a tracker without a login is one line before any work, a run that stops
before its first checkpoint leaves no run dir, and nothing a user runs writes into the repo root."""
import logging
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

from locomotion.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def no_wandb_login(tmp_path, monkeypatch):
    for k in ("WANDB_API_KEY", "WANDB_MODE", "WANDB_BASE_URL"):
        monkeypatch.delenv(k, raising=False)
    monkeypatch.setenv("HOME", str(tmp_path))
    monkeypatch.setenv("NETRC", str(tmp_path / ".netrc"))
    return tmp_path


def test_wandb_without_a_login_is_one_line_saying_how(no_wandb_login, monkeypatch):
    pytest.importorskip("wandb")
    from locomotion.learn.ppo.ppo import validate_train
    from locomotion.schemas import make_train_cfg

    cfg = make_train_cfg(["num_envs=2", "logger=wandb"])
    with pytest.raises(ConfigError) as e:
        validate_train(cfg)
    assert str(e.value) == "logger: wandb: no W&B login here: run `wandb login`, or set WANDB_MODE=offline"
    monkeypatch.setenv("WANDB_MODE", "offline")
    validate_train(cfg)
    monkeypatch.delenv("WANDB_MODE")
    (no_wandb_login / ".netrc").write_text("machine api.wandb.ai\n  login user\n  password 0123456789\n")
    validate_train(cfg)  # what `wandb login` writes


def test_an_offline_wandb_run_writes_under_its_run_dir(tmp_path, monkeypatch):
    """W&B's offline files went to ./wandb/ (the repo root, not ignored)."""
    import os

    from locomotion.apps import train as train_app

    monkeypatch.delenv("WANDB_DIR", raising=False)
    seen = {}
    monkeypatch.setattr(train_app, "train_ppo", lambda cfg, path: seen.setdefault("dir", os.environ["WANDB_DIR"]))
    train_app.train_in(SimpleNamespace(algo=SimpleNamespace(name="ppo")), tmp_path / "run")  # pyright: ignore
    assert seen["dir"] == str((tmp_path / "run").absolute()) and "WANDB_DIR" not in os.environ
    monkeypatch.setenv("WANDB_DIR", "/elsewhere")
    train_app.train_in(SimpleNamespace(algo=SimpleNamespace(name="ppo")), tmp_path / "run2")  # pyright: ignore
    assert os.environ["WANDB_DIR"] == "/elsewhere"


def _hydra_dir(monkeypatch, path: Path):
    from hydra.core import hydra_config

    monkeypatch.setattr(hydra_config.HydraConfig, "get", staticmethod(
        lambda: SimpleNamespace(runtime=SimpleNamespace(output_dir=str(path)))))


def test_a_run_that_stops_before_its_first_checkpoint_leaves_no_run_dir(tmp_path, monkeypatch, capsys):
    from locomotion.apps._cli import STARTED_FILES, remove_stub_run_dir

    stub = tmp_path / "outputs" / "2026-12-24" / "10-00-00_velocity_go1"
    (stub / ".hydra").mkdir(parents=True)
    (stub / "train.log").write_text("started\n")
    (stub / "config.yaml").write_text("num_envs: 2\n")
    handler = logging.FileHandler(stub / "train.log")
    logging.getLogger().addHandler(handler)
    _hydra_dir(monkeypatch, stub)
    remove_stub_run_dir(STARTED_FILES)
    assert not stub.exists() and handler not in logging.getLogger().handlers
    assert f"removed the unfinished run dir {stub}" in capsys.readouterr().err
    kept = tmp_path / "outputs" / "kept"
    (kept / ".hydra").mkdir(parents=True)
    (kept / "model_0.pt").write_bytes(b"x")
    _hydra_dir(monkeypatch, kept)
    remove_stub_run_dir(STARTED_FILES)
    assert (kept / "model_0.pt").is_file()


def test_a_torchrun_rank_other_than_0_leaves_no_stub(tmp_path, monkeypatch):
    """Rank 1 left a run dir holding only .hydra and train.log; a dir it shares with rank 0 stays."""
    from locomotion.apps._cli import HYDRA_FILES, remove_stub_run_dir

    own, shared = tmp_path / "own", tmp_path / "shared"
    for d in (own, shared):
        (d / ".hydra").mkdir(parents=True)
        (d / "train.log").write_text("")
    (shared / "config.yaml").write_text("num_envs: 2\n")  # rank 0's, written before its first iteration
    for d in (own, shared):
        _hydra_dir(monkeypatch, d)
        remove_stub_run_dir(HYDRA_FILES)
    assert not own.exists() and (shared / "config.yaml").is_file()


def test_wandb_and_terrain_exports_are_ignored_and_the_docs_write_under_outputs():
    ignored = (ROOT / ".gitignore").read_text().split()
    assert "wandb/" in ignored and "out/" in ignored and "outputs/" in ignored
    assert "out_dir=out/" not in (ROOT / "docs" / "terrains.md").read_text()
    assert "--out out/" not in (ROOT / "docs" / "terrains.md").read_text()



def test_no_tracked_file_names_a_path_of_one_machine():
    """benchmarks/docs_commands_smoke.sh changed into one checkout, and five pretrained results recorded their
    checkpoint by that checkout's absolute path: stored paths are relative to the repo (or the card's folder)."""
    import subprocess

    roots = ["/" + d + "/" for d in ("work", "root", "home")]  # spelled apart: this file is tracked too
    found = subprocess.run(["git", "grep", "-n", "-I", *sum((["-e", r] for r in roots), [])], cwd=ROOT,
                           capture_output=True, text=True).stdout.splitlines()
    assert found == []


def test_a_pretrained_checkpoint_is_recorded_relative_to_where_the_command_runs(monkeypatch):
    from locomotion.learn.io.runs import expand_checkpoint_overrides

    monkeypatch.chdir(ROOT)
    assert expand_checkpoint_overrides(["pretrained=go1_flat"], "evaluate") == [
        "checkpoint=" + str(next((ROOT / "pretrained" / "go1_flat").glob("model_*.pt")).relative_to(ROOT))]


def test_play_without_a_display_says_rerun_true_in_one_line(monkeypatch):
    """MuJoCo's viewer printed "could not initialize GLFW" and the process ended."""
    import glfw

    from locomotion.deploy.play import check_display

    monkeypatch.setattr(glfw, "init", lambda: False)
    with pytest.raises(ConfigError) as e:
        check_display()
    assert str(e.value).startswith("rerun: no display") and "rerun=true" in str(e.value) and "\n" not in str(e.value)


def test_the_progress_line_shows_a_dash_before_the_first_episode_and_warming_up_in_sacs_warm_up(
    tmp_path, monkeypatch, caplog
):
    """It showed `return nan | ep len nan` and `ent coef nan`."""
    from locomotion import api
    from tests.test_registry import TINY_SAC

    monkeypatch.chdir(tmp_path)
    with caplog.at_level(logging.INFO, logger="locomotion"):
        api.train([*TINY_SAC, "algo.sac.learning_starts=1000"])
        api.train(["num_envs=8", "algo.num_steps_per_env=4", "max_iterations=1", "max_time_min=null",
                   "sim.num_threads=1", "torch_threads=1", "export=false", "quick_check=false"])
    lines = [r.getMessage() for r in caplog.records if r.getMessage().startswith("it 1/")]
    assert len(lines) == 2 and not any("nan" in line for line in lines)
    assert "return - | ep len - | lin err " in lines[0] and "ent coef warming up" in lines[0]  # 4 steps: no episode
    from locomotion.learn.io.trackers import or_dash

    assert or_dash(float("nan"), ".2f") == "-" and or_dash(0.123, ".2f") == "0.12"  # PPO's, same helper


def test_sim2sim_takes_evaluates_name_for_robots_per_row_and_the_old_one_with_a_note(caplog):
    from locomotion.deploy.scenarios import Sim2SimCfg
    from locomotion.deploy.sim2sim import check_names

    cfg = Sim2SimCfg(robots_per_command=2)
    with caplog.at_level(logging.WARNING, logger="sim2sim"):
        check_names(cfg)
    assert cfg.envs_per_command == 2 and cfg.robots_per_command is None
    assert "robots_per_command is deprecated: envs_per_command=2" in caplog.text


def test_stairs_up_refuses_an_episode_length_it_would_ignore():
    """scenario=stairs_up ran its own 10 s whatever episode_length_s said."""
    from locomotion.deploy.scenarios import Sim2SimCfg
    from locomotion.deploy.sim2sim import check_names as validate
    from locomotion.eval.config import validate_evaluate
    from locomotion.schemas import compose

    msg = r"^episode_length_s: stairs_up climbs for stairs_time_limit_s \(null: 10 s\), not episode_length_s: give stairs_time_limit_s=5 instead$"
    with pytest.raises(ConfigError, match=msg):
        validate(Sim2SimCfg(scenario="stairs_up", episode_length_s=5.0))
    validate(Sim2SimCfg(scenario="stairs_up", episode_length_s=5.0, stairs_time_limit_s=5.0))
    validate(Sim2SimCfg(scenario="stairs_down", episode_length_s=5.0))  # the descent's limit is episode_length_s
    ckpt = next((ROOT / "pretrained" / "go1_flat").glob("model_*.pt"))
    with pytest.raises(ConfigError, match=msg):
        validate_evaluate(compose("evaluate", [f"checkpoint={ckpt}", "scenario=stairs_up", "episode_length_s=5"]))
    validate_evaluate(compose("evaluate", [f"checkpoint={ckpt}", "scenario=stairs_up"]))


def test_sim2sim_shows_a_dash_where_every_robot_fell_as_evaluate_does():
    from locomotion.deploy.sim2sim import format_table

    nan = float("nan")
    physics = {"timestep_s": 0.01, "decimation": 2, "cone": "pyramidal", "integrator": "implicitfast",
               "solver_iterations": 4, "ls_iterations": 4, "ground_friction": [1.0]}
    row = {"command": "vx +1.0", "lin_vel_error_m_s": nan, "yaw_rate_error_rad_s": nan, "fall_rate": 1.0}
    table = format_table({"rows": [row], "summary": row, "physics": physics}, "velocity_grid")
    assert "nan" not in table and "| vx +1.0 | - | - | 100.0 % |" in table


def test_the_docs_default_physics_is_the_configs():
    """docs/robots.md said 5 ms / 200 Hz while the default is 10 ms x 2 (100 Hz)."""
    import re

    from locomotion.schemas import make_train_cfg

    cfg = make_train_cfg([])
    m = re.search(r"`sim\.timestep_s` \(physics, ([\d.]+) s = (\d+) Hz by default.*?(\d) = 50 Hz by default",
                  (ROOT / "docs" / "robots.md").read_text(), re.S)
    assert m and float(m.group(1)) == cfg.sim.timestep_s and int(m.group(2)) == round(1 / cfg.sim.timestep_s)
    assert int(m.group(3)) == cfg.sim.decimation


def test_the_readme_shows_no_switch_that_is_already_on():
    from locomotion.schemas import make_train_cfg

    assert str(make_train_cfg([]).algo.symmetry.enabled) == "auto"
    assert "\ntrain algo.symmetry.enabled=true " not in (ROOT / "README.md").read_text()


def test_evaluate_reports_each_row_as_it_is_done_with_an_eta(monkeypatch, caplog):
    """evaluate's tables appeared only at the end of minutes of silence."""
    from locomotion.eval import scenarios
    from locomotion.eval.config import EvaluateCfg

    cfg = EvaluateCfg(checkpoint="x", scenario="stairs_up", step_heights_m=[0.08, 0.12], physics="both")
    seen = []

    def rows(su, scenario):
        for h in cfg.step_heights_m:
            seen.append(len(caplog.records))  # what had been logged when this row started
            yield {"row": f"step_{100 * h:.0f}cm", "success_rate": 1.0, "fall_rate": 0.0}

    monkeypatch.setattr(scenarios, "_rows_of", rows)
    monkeypatch.setattr(scenarios, "_Setup", lambda *a: None)
    train_cfg = SimpleNamespace(randomization=None)
    with caplog.at_level(logging.INFO, logger="locomotion"):
        out = scenarios.evaluate_scenario(None, train_cfg, "stairs_up", cfg=cfg)  # pyright: ignore[reportArgumentType]
    lines = [r.getMessage() for r in caplog.records]
    assert len(out["rows"]) == 4 and seen == [0, 1, 2, 3]  # a line per row, before the next one starts
    assert lines[0].startswith("evaluate stairs_up: 1/4 | step_8cm (nominal): success 100.0 %, falls 0.0 % | ETA ")
    assert lines[3].startswith("evaluate stairs_up: 4/4 | step_12cm (training): ") and lines[3].endswith("ETA 0:00")


def test_a_long_loop_reports_at_most_once_per_interval(monkeypatch, caplog):
    from locomotion import progress

    clock = iter([0.0, 1.0, 6.0, 7.0, 12.5])
    monkeypatch.setattr(progress.time, "perf_counter", lambda: next(clock))
    p = progress.Progress("replay, 4 robots", 100, unit="steps")
    with caplog.at_level(logging.INFO, logger="locomotion"):
        for done in (10, 50, 60, 90):
            p.update(done)
    assert [r.getMessage() for r in caplog.records] == [
        "replay, 4 robots: 50/100 steps | ETA 0:06", "replay, 4 robots: 90/100 steps | ETA 0:01"]


def test_each_sim2sim_physics_variant_writes_its_own_file():
    """Every physics variant overwrote the same sim2sim_velocity_grid.json."""
    from locomotion.deploy.scenarios import Sim2SimCfg
    from locomotion.deploy.sim2sim import physics_tag

    assert physics_tag(Sim2SimCfg()) == ""  # the policy's own physics: sim2sim_<scenario>.json as before
    assert physics_tag(Sim2SimCfg(timestep_s=0.002, cone="elliptic")) == "_timestep_s=0.002_cone=elliptic"
    assert physics_tag(Sim2SimCfg(mjcf="vendor/go1.xml", link_mass_scale=[0.85, 1.15])) == (
        "_mjcf=go1_link_mass_scale=0.85-1.15")


def test_replays_are_named_by_terrain_and_time():
    import re

    from locomotion.eval.replay import replay_stem

    assert re.fullmatch(r"replay_stairs_\d{4}-\d\d-\d\d_\d\d-\d\d-\d\d", replay_stem("stairs"))
    assert replay_stem(None).startswith("replay_own_terrain_")


def test_weights_that_do_not_fit_say_which():
    """The error ended at "Error(s) in loading state_dict for BeliefStudent:" with nothing after the colon."""
    from locomotion.learn.ppo.runner import Runner

    def load(*a):
        raise RuntimeError('Error(s) in loading state_dict for BeliefStudent:\n\tMissing key(s) in state_dict: "gru.w".')

    fake = SimpleNamespace(alg=SimpleNamespace(load=load), checkpoint_key="resume")
    with pytest.raises(ConfigError) as e:
        Runner._load_weights(fake, {}, "m.pt", None, True)  # pyright: ignore[reportArgumentType]
    assert str(e.value).endswith('BeliefStudent: Missing key(s) in state_dict: "gru.w".')


def test_the_first_install_says_each_step(tmp_path, monkeypatch, capsys):
    """The first run's install (~150 s) printed nothing (pip -q)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("tasks_under_test", ROOT / "tasks.py")
    assert spec and spec.loader
    tasks = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tasks)
    ran = []
    monkeypatch.setattr(tasks, "STAMP", tmp_path / ".installed")
    monkeypatch.setattr(tasks, "PY", tmp_path / "python")  # not there: the venv is created first
    monkeypatch.setattr(tasks, "_run", lambda cmd, **kw: ran.append([str(c) for c in cmd]))
    tasks.ensure_venv()
    out = capsys.readouterr().out
    assert "(first run): 3 steps" in out and "[1/3] create" in out and "[3/3] install the project" in out
    assert all("-q" not in cmd for cmd in ran) and len(ran) == 3


def test_verbose_0_still_says_where_the_results_went(capsys, caplog):
    from locomotion.apps._cli import announce

    logger = logging.getLogger("locomotion")
    level = logger.level
    try:
        logger.setLevel(logging.WARNING)  # verbose=0
        announce("run dir: outputs/x")
        assert capsys.readouterr().out == "run dir: outputs/x\n"
        logger.setLevel(logging.INFO)
        with caplog.at_level(logging.INFO, logger="locomotion"):
            announce("run dir: outputs/y")
        assert capsys.readouterr().out == "" and "run dir: outputs/y" in caplog.text  # the log line, not twice
    finally:
        logger.setLevel(level)


def test_a_run_dir_in_use_by_another_run_is_never_removed(tmp_path, monkeypatch):
    """The RunError of a run dir in use stops this job before its first checkpoint; the dir is the other run's."""
    from locomotion.apps._cli import STARTED_FILES, remove_stub_run_dir
    from locomotion.learn.io.checkpoints import run_dir_lock

    other = tmp_path / "run"
    (other / ".hydra").mkdir(parents=True)
    (other / "config.yaml").write_text("num_envs: 2\n")
    _hydra_dir(monkeypatch, other)
    import subprocess

    holder = subprocess.Popen([sys.executable, "-c", "import fcntl, sys, time; f = open(sys.argv[1], 'a+'); "
                               "fcntl.flock(f, fcntl.LOCK_EX); print('held', flush=True); time.sleep(30)",
                               str(other / ".lock")], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout and holder.stdout.readline().strip() == "held"
        remove_stub_run_dir(STARTED_FILES)
        assert (other / "config.yaml").is_file()
    finally:
        holder.kill()
        holder.wait()
    with run_dir_lock(other):
        pass  # this process's own lock, released: a stub again
    remove_stub_run_dir(STARTED_FILES)
    assert not other.exists()
