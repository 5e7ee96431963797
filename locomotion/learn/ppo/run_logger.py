"""rsl-rl's Logger as the Runner uses it: rsl-rl's per-iteration table at debug level (the Runner prints one
progress line instead), its writer opened once and closed once however many learn() calls a run takes (the
Runner learns one iteration per call), and a callback after each iteration with rsl-rl's numbers."""

from __future__ import annotations

import contextlib
import io
import logging
from typing import Callable

import numpy as np
from rsl_rl.utils.logger import Logger

log = logging.getLogger(__name__)


class RunLogger(Logger):
    def __init__(self, after_log: Callable[[dict, dict], None], **logger_kw):
        """after_log(kw, extras): rsl-rl's keywords to Logger.log and the iteration's mean episode extras."""
        super().__init__(**logger_kw)
        self.after_log = after_log
        self.writer_open = False

    def init_logging_writer(self) -> None:
        """rsl-rl's learn() calls this at each start: the writer (and the git state in <run>/git/) once."""
        if self.writer_open:
            return
        with contextlib.redirect_stdout(io.StringIO()):
            super().init_logging_writer()
        self.writer_open = True

    def stop_logging_writer(self) -> None:
        """rsl-rl's learn() calls this at each end; the run's end is the Runner's to say (close)."""

    def close(self) -> None:
        if self.writer_open:
            super().stop_logging_writer()
            self.writer_open = False

    # Logger.log's signature, which this overrides
    def log(  # noqa: PLR0917
        self,
        it: int,
        start_it: int,
        total_it: int,
        collect_time: float,
        learn_time: float,
        loss_dict: dict,
        learning_rate: float,
        action_std,
        rnd_weight: float | None,
        print_minimal: bool = False,
        width: int = 80,
        pad: int = 40,
    ) -> None:
        kw = {
            "it": it,
            "start_it": start_it,
            "total_it": total_it,
            "collect_time": collect_time,
            "learn_time": learn_time,
            "loss_dict": loss_dict,
        }
        extras = self.mean_extras()  # before rsl-rl's log, which clears them
        with contextlib.redirect_stdout(io.StringIO()) as rsl_rl_table:
            super().log(
                it, start_it, total_it, collect_time, learn_time, loss_dict, learning_rate, action_std, rnd_weight,
                print_minimal, width, pad,
            )  # fmt: skip
        log.debug(rsl_rl_table.getvalue())  # verbose=2: rsl-rl's own per-iteration table
        self.after_log(kw, extras)

    def mean_extras(self) -> dict:
        """The iteration's episode extras (Episode_Reward/..., Metrics/...), each averaged over its reports."""
        acc = {}
        for ep in self.ep_extras:
            for k, v in ep.items():
                acc.setdefault(k, []).append(float(v))
        return {k: float(np.mean(v)) for k, v in acc.items()}
