"""Experiment trackers (issue #26): logger=tensorboard|wandb|neptune through rsl-rl's writers, with the config,
checkpoints, training videos and this project's git state stored. W&B and Neptune run offline here."""

import glob
import json
import struct
import subprocess
import sys
import time
from pathlib import Path

import pytest
import torch

from locomotion.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]
TINY = ["quick_check=false", "num_envs=8", "algo.num_steps_per_env=4", "max_iterations=2", "max_time_min=null", "sim.num_threads=1",
        "torch_threads=1", "export=false"]
VIDEO = ["video_every=1", "video_length_s=0.08"]  # 4 policy steps: recorded during the 2nd iteration's rollout


def _train(run: Path, overrides: list[str]) -> Path:
    from locomotion.learn.ppo.ppo import train, validate_train
    from locomotion.schemas import make_train_cfg
    cfg = make_train_cfg(TINY + overrides)
    validate_train(cfg)
    train(cfg, run)
    torch.set_num_threads(1)
    return run


def _wandb_records(path: Path):
    """The protobuf records of an offline W&B run file (run-<id>.wandb: LevelDB's log format, 32 KiB blocks,
    each chunk with a 7-byte header crc32/length/type, after the file's own 7-byte header)."""
    from wandb.proto import wandb_internal_pb2
    data, pos, chunk, block = path.read_bytes(), 7, b"", 32768
    while pos + 7 <= len(data):
        if block - pos % block < 7:  # a block's tail too short for a header is padding
            pos += block - pos % block
            continue
        _crc, n, kind = struct.unpack("<IHB", data[pos:pos + 7])
        chunk, pos = chunk + data[pos + 7:pos + 7 + n], pos + 7 + n
        if kind in (1, 4):  # FULL or LAST
            record = wandb_internal_pb2.Record()
            record.ParseFromString(chunk)
            yield record
            chunk = b""


def _wandb_config(run_file: Path, timeout_s: float = 20.0) -> dict:
    """The run's config; wandb-core may still be writing the run file when wandb.finish returns."""
    deadline = time.time() + timeout_s
    while not (cfg := _read_wandb_config(run_file)) and time.time() < deadline:
        time.sleep(0.2)
    return cfg


def _read_wandb_config(run_file: Path) -> dict:
    cfg = {}
    for r in _wandb_records(run_file):  # config updates, and those folded into the run's first record
        kind = r.WhichOneof("record_type")
        updates = r.config.update if kind == "config" else r.run.config.update if kind == "run" else []
        cfg.update({u.key: json.loads(u.value_json) for u in updates})
    return cfg


def _tb_images(run: Path) -> dict:
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator
    acc = EventAccumulator(str(run), size_guidance={"images": 0})
    acc.Reload()
    return {tag: acc.Images(tag) for tag in acc.Tags()["images"]}


def test_a_wandb_run_stores_the_config_checkpoints_and_video(tmp_path, monkeypatch, needs_rendering):
    pytest.importorskip("wandb")
    monkeypatch.setenv("WANDB_MODE", "offline")
    monkeypatch.setenv("WANDB_DIR", str(tmp_path))
    monkeypatch.setenv("WANDB_SILENT", "true")
    run = _train(tmp_path / "run", ["logger=wandb", "wandb_project=trackers-test", *VIDEO])
    (wb,) = glob.glob(str(tmp_path / "wandb" / "offline-run-*"))
    files = Path(wb) / "files"
    cfg = _wandb_config(next(Path(wb).glob("run-*.wandb")))
    assert {"env_cfg", "train_cfg"} <= set(cfg), list(cfg)
    assert cfg["env_cfg"]["num_envs"] == 8 and cfg["env_cfg"]["logger"] == "wandb"  # our resolved config, plain
    assert cfg["env_cfg"]["robot"]["name"] == "go1"
    assert cfg["train_cfg"]["num_steps_per_env"] == 4
    assert sorted(p.name for p in files.glob("model_*.pt")) == ["model_0.pt", "model_1.pt"]  # save_interval, end
    assert torch.load(files / "model_1.pt", weights_only=False)["iter"] == 1
    assert len(list(files.glob("media/videos/*.mp4"))) == 1  # it_00001.mp4, uploaded once, complete
    assert [p.name for p in (run / "videos").glob("*.mp4")] == ["it_00001.mp4"]
    assert (files / f"{ROOT.name}.diff").exists()  # this project's git state, uploaded


def test_a_tensorboard_run_holds_the_video_and_the_projects_git_state(tmp_path, needs_rendering):
    run = _train(tmp_path / "run", ["logger=tensorboard", *VIDEO])
    images = _tb_images(run)
    (event,) = images["Video/it_00001"]  # TensorBoard's video summary: an animated GIF
    assert event.encoded_image_string.startswith(b"GIF89a")
    assert (event.width, event.height) == (480, 320)
    assert event.step == 1  # recorded during the rollout of iteration 1 (0-based), as the scalars count
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=True)
    diff = (run / "git" / f"{ROOT.name}.diff").read_text()
    assert diff.startswith(f"--- git commit ---\n{head.stdout.strip()}\n") and "--- git diff ---" in diff


def test_unfinished_videos_are_not_left_behind(tmp_path, needs_rendering):
    """A video longer than what training has left is not started (rsl-rl uploads every MP4 it finds)."""
    run = _train(tmp_path / "run", ["video_every=1", "video_length_s=1.0"])  # 50 steps > the 4 left
    assert not (run / "videos").exists()
    assert not _tb_images(run)


def test_a_neptune_run_works_offline(tmp_path, monkeypatch):
    pytest.importorskip("neptune")
    monkeypatch.setenv("NEPTUNE_MODE", "offline")
    monkeypatch.setenv("NEPTUNE_DATA_DIRECTORY", str(tmp_path / "neptune"))
    monkeypatch.setenv("NEPTUNE_API_TOKEN", "ANONYMOUS")
    monkeypatch.setenv("NEPTUNE_USERNAME", "offline")
    _train(tmp_path / "run", ["logger=neptune"])
    (log,) = glob.glob(str(tmp_path / "neptune" / "offline" / "*" / "data-1.log"))
    paths = {tuple(json.loads(line)["obj"]["path"]) for line in open(log)}
    assert ("env_cfg", "num_envs") in paths and ("env_cfg", "algo", "actor_hidden_dims") in paths  # lists too
    assert ("model", "saved_model_1") in paths
    assert ("git_diff", ROOT.name) in paths


def test_an_unknown_logger_is_one_line_naming_the_key():
    from locomotion.learn.ppo.ppo import validate_train
    from locomotion.schemas import make_train_cfg
    with pytest.raises(ConfigError) as e:
        validate_train(make_train_cfg(["num_envs=2", "logger=mlflow"]))
    assert str(e.value) == "logger: unknown 'mlflow'; known: tensorboard, wandb, neptune"


def test_wandb_without_the_package_is_one_line_saying_how_to_install_it(monkeypatch):
    from locomotion.learn.ppo.ppo import validate_train
    from locomotion.schemas import make_train_cfg
    monkeypatch.setitem(sys.modules, "wandb", None)  # `import wandb` fails, find_spec says not installed
    with pytest.raises(ConfigError) as e:
        validate_train(make_train_cfg(["num_envs=2", "logger=wandb"]))
    msg = str(e.value)
    assert msg.startswith("logger: ") and "pip install wandb" in msg and "\n" not in msg


def test_evaluate_at_end_logs_its_table_and_summary_into_the_runs_events(tmp_path, monkeypatch):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    from locomotion.apps.train import train
    from locomotion.schemas import make_train_cfg
    monkeypatch.chdir(tmp_path)
    cfg = make_train_cfg(["num_envs=8", "algo.num_steps_per_env=4", "max_iterations=2", "max_time_min=null",
                          "sim.num_threads=1", "torch_threads=1", "export=false", "evaluate_at_end=true"])
    metric = train(cfg)
    torch.set_num_threads(1)
    (run,) = [p.parent for p in (tmp_path / "outputs").rglob("eval_velocity_grid.json")]
    summary = json.loads((run / "eval_velocity_grid.json").read_text())["summary"]
    acc = EventAccumulator(str(run), size_guidance={"tensors": 0, "scalars": 0})
    acc.Reload()
    (lin,) = acc.Scalars("Eval/lin_vel_error_m_s")
    assert lin.step == 1 and lin.value == pytest.approx(summary["lin_vel_error_m_s"]) == pytest.approx(metric)
    (text,) = acc.Tensors("Eval/velocity_grid/text_summary")
    assert b"| **summary** |" in text.tensor_proto.string_val[0]
