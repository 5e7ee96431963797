"""Experiment trackers through rsl-rl's own writers: `logger=tensorboard|wandb|neptune` (TrainCfg.logger).

rsl-rl builds the writer from the train cfg's `logger` entry; this module chooses it, gives its
store_config a plain config, puts this project's git state into <run>/git/, and logs a finished training
video to the writer: TensorBoard (an animated GIF, TensorBoard's video format) and W&B (the MP4), and the
evaluate table of evaluate_at_end into the TensorBoard events."""

from __future__ import annotations

import csv

import importlib.util
import io
import shutil
from pathlib import Path

from locomotion.errors import ConfigError, check_choice

LOGGERS = ("tensorboard", "wandb", "neptune")
_PACKAGE = {"wandb": "wandb", "neptune": "neptune"}  # the import each tracker needs (pip installs the same name)
_WRITER = {"wandb": "rsl_rl.utils:WandbLogWriter", "neptune": "locomotion.learn.io.neptune_writer:NeptuneWriter"}
_TB_VIDEO_FPS = 25  # at most: GIF frame delays below 20 ms are slowed down by viewers


def check_logger(name: str) -> None:
    """A known tracker whose package is installed (checked before any work, one line naming `logger`)."""
    check_choice("logger", name, LOGGERS)
    package = _PACKAGE.get(name)
    if package is not None and importlib.util.find_spec(package) is None:
        raise ConfigError("logger", f"{name} needs the {package} package, not installed here: pip install {package}")
    if name == "wandb" and not _wandb_can_log():
        raise ConfigError("logger", "wandb: no W&B login here: run `wandb login`, or set WANDB_MODE=offline")


def _wandb_can_log() -> bool:
    """A W&B key (WANDB_API_KEY, or the netrc entry `wandb login` writes), or a mode that needs none; checked
    before any work, as wandb.init fails at the run's start with a long traceback."""
    import netrc
    import os
    from urllib.parse import urlparse

    if os.environ.get("WANDB_API_KEY") or os.environ.get("WANDB_MODE", "").lower() in ("offline", "disabled", "dryrun"):
        return True
    host = urlparse(os.environ.get("WANDB_BASE_URL", "https://api.wandb.ai")).hostname or "api.wandb.ai"
    try:
        return netrc.netrc(os.environ.get("NETRC")).authenticators(host) is not None
    except (OSError, netrc.NetrcParseError):
        return False


def or_dash(value: float, spec: str, missing: str = "-") -> str:
    """A progress number, or `missing` while there is none (NaN: no episode has ended, SAC's warm-up)."""
    return missing if value != value else format(value, spec)


def writer_cfg(cfg) -> str | dict:
    """rsl-rl's `logger` entry for a TrainCfg: tensorboard, or the class and project of its W&B / Neptune writer."""
    if cfg.logger == "tensorboard":
        return "tensorboard"
    project = cfg.wandb_project if cfg.logger == "wandb" else cfg.neptune_project
    return {"class_name": _WRITER[cfg.logger], "project_name": project}


class PlainCfg:
    """The env config as rsl-rl's writers store it (store_config calls env_cfg.to_dict()): our resolved
    config, a plain dict, instead of the typed dataclass (whose asdict the trackers cannot serialize)."""

    def __init__(self, cfg: dict):
        self.cfg = cfg

    def to_dict(self) -> dict:
        return self.cfg


def attach(logger, resolved_cfg: dict | None) -> None:
    """Set up rsl-rl's Logger: the plain config its writer stores, and this project's git commit, status and
    diff in <run>/git/ (rsl-rl records the repository around its own package only)."""
    import locomotion

    if resolved_cfg is not None:
        logger.env_cfg = PlainCfg(resolved_cfg)
    logger.git_status_repos.insert(0, str(Path(locomotion.__file__).resolve().parent))


def log_video(writer, partial: Path, path: Path, *, it: int) -> None:
    """Move a finished MP4 (recorded in its own temporary folder) to path and log it: every writer here is a
    TensorBoard SummaryWriter (W&B's and Neptune's too), and rsl-rl's LogWriters upload the file (W&B: wandb.Video)."""
    from rsl_rl.utils.log_writer import LogWriter
    from torch.utils.tensorboard import SummaryWriter

    path.parent.mkdir(parents=True, exist_ok=True)
    shutil.move(partial, path)
    partial.parent.rmdir()
    if isinstance(writer, SummaryWriter):
        writer._get_file_writer().add_summary(_gif_summary(f"Video/{path.stem}", path), it)
        writer.flush()
    if isinstance(writer, LogWriter):
        writer.save_video(path, it)


def _gif_summary(tag: str, path: Path):
    """TensorBoard's video summary (what SummaryWriter.add_video writes, without its moviepy dependency)."""
    import imageio.v3 as iio
    from PIL import Image
    from tensorboard.compat.proto.summary_pb2 import Summary  # pyright: ignore[reportAttributeAccessIssue]

    fps = float(iio.immeta(path).get("fps") or _TB_VIDEO_FPS)
    stride = max(1, round(fps / _TB_VIDEO_FPS))
    frames = [Image.fromarray(f) for f in iio.imread(path)[::stride]]
    buf = io.BytesIO()
    duration_ms = int(round(1000.0 * stride / fps))
    frames[0].save(buf, format="GIF", save_all=True, append_images=frames[1:], duration=duration_ms, loop=0)
    h, w = frames[0].height, frames[0].width
    image = Summary.Image(height=h, width=w, colorspace=3, encoded_image_string=buf.getvalue())
    return Summary(value=[Summary.Value(tag=tag, image=image)])


def log_evaluation(run_dir: Path, summary: dict, table: str, *, step: int) -> None:
    """The evaluate table (text) and its summary numbers (Eval/<key>) into the run's TensorBoard events,
    which every logger writes; after training, when rsl-rl's writer is closed."""
    from torch.utils.tensorboard import SummaryWriter

    with SummaryWriter(log_dir=str(run_dir)) as w:
        w.add_text("Eval/velocity_grid", table, global_step=step)
        for k, v in summary.items():
            if isinstance(v, (int, float)):
                w.add_scalar(f"Eval/{k}", float(v), global_step=step)


def append_csv_row(path: Path, rows: list[dict]) -> None:
    """Append rows[-1] to the CSV at path; a column that appears late rewrites the file with it."""
    row = rows[-1]
    keys = list(dict.fromkeys(k for r in rows for k in r))
    new = not path.exists()
    if not new:
        with open(path) as f:
            header = f.readline().strip().split(",")
        if header != keys:  # a new column appeared: rewrite the whole file
            existing = list(csv.DictReader(open(path)))
            keys = list(dict.fromkeys(header + keys))
            with open(path, "w", newline="") as f:
                w = csv.DictWriter(f, keys)
                w.writeheader()
                w.writerows(existing)
    with open(path, "a", newline="") as f:
        w = csv.DictWriter(f, keys, extrasaction="ignore")
        if new:
            w.writeheader()
        w.writerow(row)
