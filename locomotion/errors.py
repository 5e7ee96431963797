"""ConfigError and the small range checks every schema's `validate` uses (a leaf: imports nothing of ours)."""

from __future__ import annotations

import math
from collections.abc import Sequence


class ConfigError(ValueError):
    """A bad configuration value; str() is one line naming the key."""

    def __init__(self, key: str, message: str):
        self.key = key
        super().__init__(f"{key}: {message}")


def check_range(
    key: str, value: Sequence[float] | None, *, lo_bound: float = -math.inf, hi_bound: float = math.inf
) -> None:
    """value is None (off) or [min, max] with finite bounds, min <= max, inside [lo_bound, hi_bound]."""
    if value is None:
        return
    if len(value) != 2:
        raise ConfigError(key, f"expected [min, max], got {list(value)}")
    lo, hi = float(value[0]), float(value[1])
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise ConfigError(key, f"bounds must be finite, got [{lo}, {hi}]")
    if lo > hi:
        raise ConfigError(key, f"min {lo} > max {hi}")
    if lo < lo_bound or hi > hi_bound:
        raise ConfigError(key, f"[{lo}, {hi}] outside the allowed [{lo_bound}, {hi_bound}]")


def check_positive(key: str, value: float | None, allow_zero: bool = False) -> None:
    if value is None or (value < 0 if allow_zero else value <= 0):
        raise ConfigError(key, f"must be {'>= 0' if allow_zero else '> 0'}, got {value}")


def check_fraction(key: str, value: float) -> None:
    if not 0.0 <= value <= 1.0:
        raise ConfigError(key, f"must be in [0, 1], got {value}")


def check_choice(key: str, value: str, known: Sequence[str], *, what: str = "") -> None:
    if value not in known:
        raise ConfigError(key, f"unknown {what + ' ' if what else ''}{value!r}; known: {', '.join(known)}")
