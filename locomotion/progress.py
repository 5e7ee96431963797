"""Progress lines for work that lasts more than a few seconds (evaluate's rollouts and rows, a replay): what
is done of how much, and an ETA, at most one line per `every_s` (and the last), on the `locomotion` logger."""

from __future__ import annotations

import logging
import time

log = logging.getLogger("locomotion.progress")


def eta(seconds: float) -> str:
    s = max(0, int(round(seconds)))
    return f"{s // 60}:{s % 60:02d}"


class Progress:
    """progress.update(done) after each unit of `total`; a line when every_s has passed since the last one."""

    def __init__(self, what: str, total: int | None, *, unit: str = "", every_s: float = 5.0):
        self.what, self.total, self.unit, self.every_s = what, total, unit, every_s
        self.t0 = self.last = time.perf_counter()

    def update(self, done: int, detail: str = "") -> None:
        """every_s=0: a line per update (rows); else one when every_s has passed since the last."""
        now = time.perf_counter()
        if now - self.last < self.every_s:
            return
        self.last = now
        unit = f" {self.unit}" if self.unit else ""
        extra = f" | {detail}" if detail else ""
        if self.total is None:
            log.info(f"{self.what}: {done}{unit} done{extra} | {eta(now - self.t0)} so far")
            return
        left_s = (now - self.t0) / max(done, 1) * (self.total - done)
        log.info(f"{self.what}: {done}/{self.total}{unit}{extra} | ETA {eta(left_s)}")


def row_outcome(row: dict) -> str:
    """A scenario row's result in a progress line."""
    return f"success {100 * row['success_rate']:.1f} %, falls {100 * row['fall_rate']:.1f} %"
