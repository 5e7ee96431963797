"""Checkpoints under faults: every reader refuses a bad file in one line, a full disk or a taken run dir
stops a run cleanly with the last checkpoint intact and resumable."""
import errno
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from locomotion.errors import ConfigError, RunError
from locomotion.learn.io import checkpoints
from locomotion.learn.ppo.ppo import train, validate_train
from locomotion.schemas import make_train_cfg

ROOT = Path(__file__).resolve().parents[1]
TINY = ["quick_check=false", "num_envs=8", "algo.num_steps_per_env=4", "max_time_min=null", "sim.num_threads=1", "torch_threads=1",
        "export=false"]


def _bad_files(tmp_path: Path, good: Path) -> dict[str, tuple[Path, str]]:
    """name -> (file, what the one-line error must say)."""
    raw = good.read_bytes()
    (tmp_path / "truncated.pt").write_bytes(raw[: len(raw) // 2])
    (tmp_path / "corrupt.pt").write_bytes(b"\x80\x04not a pickle at all" * 10)
    torch.save({"weights": torch.zeros(3)}, tmp_path / "foreign.pt")
    future = torch.load(good, weights_only=False)
    future["infos"]["format_version"] = checkpoints.FORMAT_VERSION + 1
    torch.save(future, tmp_path / "future.pt")
    return {
        "missing": (tmp_path / "missing.pt", "checkpoint not found"),
        "truncated": (tmp_path / "truncated.pt", "truncated or corrupt"),
        "corrupt": (tmp_path / "corrupt.pt", "truncated or corrupt"),
        "foreign": (tmp_path / "foreign.pt", "is not one of our checkpoints"),
        "future": (tmp_path / "future.pt", f"format {checkpoints.FORMAT_VERSION + 1}; this version reads up to"),
    }


@pytest.mark.parametrize("kind", ["missing", "truncated", "corrupt", "foreign", "future"])
def test_every_reader_refuses_a_bad_checkpoint_in_one_line(kind, tiny_run, tmp_path, capsys):
    path, says = _bad_files(tmp_path, tiny_run / "model_0.pt")[kind]
    with pytest.raises(ConfigError) as e:
        checkpoints.read_checkpoint(path, "resume")
    assert str(e.value).startswith(f"resume: ") and says in str(e.value) and str(path) in str(e.value)
    assert "\n" not in str(e.value)
    # the CLI's readers, each through its own precheck: exit 2, one line naming the key
    from locomotion.apps._cli import precheck
    from locomotion.eval.config import validate_evaluate
    from locomotion.eval.replay import validate_replay
    from locomotion.schemas import register_schemas
    register_schemas()
    for app, argv, validate, key in [
        ("evaluate", [f"checkpoint={path}"], validate_evaluate, "checkpoint"),
        ("replay", [f"checkpoint={path}"], validate_replay, "checkpoint"),
        ("train", [f"resume={path}"], validate_train, "resume"),
        ("train", [f"init_from={path}"], validate_train, "init_from"),
    ]:
        with pytest.raises(SystemExit) as exit_:
            precheck(app, argv, validate)
        err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
        assert exit_.value.code == 2 and len(err) == 1 and err[0].startswith(f"error: {key}: "), (app, err)


def test_a_checkpoint_of_another_observation_layout_or_action_is_refused(tiny_run):
    ckpt = tiny_run / "model_0.pt"
    validate_train(make_train_cfg([f"resume={ckpt}"]))  # the same task: fits
    with pytest.raises(ConfigError, match=r"^task\.observations\.policy\.terms\.joint_vel: term \d+ differs"):
        validate_train(make_train_cfg([f"resume={ckpt}", "task.observations.policy.terms.joint_vel.scale=0.1"]))
    with pytest.raises(ConfigError, match=r"^init_from: checkpoint drives actions 'joint_position', this run"):
        validate_train(make_train_cfg([f"init_from={ckpt}", "task.actions.kind=torque"]))


def test_a_full_disk_stops_the_run_with_the_last_checkpoint_intact_and_resumable(tmp_path, monkeypatch):
    run = tmp_path / "run"
    real_save, calls = torch.save, []

    def save_until_the_disk_fills(obj, f, *args, **kw):
        calls.append(1)
        if len(calls) == 2:  # the second checkpoint: half written, then ENOSPC
            f.write(b"\0" * 1000)
            raise OSError(errno.ENOSPC, "No space left on device")
        return real_save(obj, f, *args, **kw)

    monkeypatch.setattr(torch, "save", save_until_the_disk_fills)
    cfg = make_train_cfg([*TINY, "max_iterations=3", "save_interval=1"])
    with pytest.raises(RunError) as e:
        train(cfg, run)
    monkeypatch.setattr(torch, "save", real_save)
    msg = str(e.value)
    assert msg.startswith(f"cannot write checkpoint {run / 'model_1.pt'}: No space left on device; ")
    assert f"{run / 'model_0.pt'} is intact: resume={run / 'model_0.pt'}" in msg and "\n" not in msg
    assert sorted(p.name for p in run.iterdir() if p.name.startswith((".model", "model"))) == ["model_0.pt"]
    assert checkpoints.read_checkpoint(run / "model_0.pt")["iter"] == 0
    train(make_train_cfg([*TINY, "max_iterations=3", "save_interval=1", f"resume={run / 'model_0.pt'}"]), tmp_path / "r2")
    assert checkpoints.read_checkpoint(tmp_path / "r2" / "model_2.pt")["iter"] == 2  # it went on to the end


def _hold_lock(run: Path) -> subprocess.Popen:
    code = ("import sys, time; from pathlib import Path; from locomotion.learn.io.checkpoints import run_dir_lock\n"
            "with run_dir_lock(Path(sys.argv[1])):\n    print('held', flush=True); time.sleep(900)")
    p = subprocess.Popen([sys.executable, "-c", code, str(run)], cwd=ROOT, stdout=subprocess.PIPE, text=True)
    assert p.stdout is not None and p.stdout.readline().strip() == "held"
    return p


def test_a_second_run_into_a_run_dir_in_use_is_refused_and_a_dead_holder_frees_it(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    holder = _hold_lock(run)
    try:
        with pytest.raises(RunError, match=rf"^{run} is in use by another run \(pid {holder.pid}\)"):
            train(make_train_cfg([*TINY, "max_iterations=1"]), run)
        assert not (run / "model_0.pt").exists()
    finally:
        holder.kill()
        holder.wait()
    train(make_train_cfg([*TINY, "max_iterations=1"]), run)  # the OS released the dead holder's lock
    assert (run / "model_0.pt").is_file()


@pytest.mark.slow
def test_the_command_line_exits_1_with_one_line_when_the_run_dir_is_in_use(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    holder = _hold_lock(run)
    try:
        p = subprocess.run([sys.executable, "-m", "locomotion.apps.train", *TINY, "max_iterations=1",
                            f"hydra.run.dir={run}"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    finally:
        holder.kill()
        holder.wait()
    err = [line for line in p.stderr.splitlines() if line.strip()]
    assert p.returncode == 1 and len(err) == 1 and err[0].startswith(f"error: {run} is in use"), p.stderr[-2000:]
    assert "it 1/1" not in p.stdout and not list(run.glob("model_*.pt")) and not (run / "metrics.csv").exists()
