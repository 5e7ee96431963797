"""ConfigError, the bounds a schema field declares (`bounded`, `check_bounds`) and the small range checks
every schema's `validate` uses (a leaf: imports nothing of ours)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, fields, is_dataclass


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


def check_layer_sizes(key: str, dims) -> None:
    if not dims or any(int(h) <= 0 for h in dims):
        raise ConfigError(key, f"must be a non-empty list of positive sizes, got {list(dims)}")


def check_choice(key: str, value: str, known: Sequence[str], *, what: str = "") -> None:
    if value not in known:
        raise ConfigError(key, f"unknown {what + ' ' if what else ''}{value!r}; known: {', '.join(known)}")


@dataclass(frozen=True)
class Bound:
    """The values a numeric setting allows, declared once: beside its schema field (`bounded`) or in a
    table for settings passed on to a library (PPO_BOUNDS). `check_bounds` enforces both kinds."""

    lo: float = -math.inf
    hi: float = math.inf
    lo_open: bool = False  # lo itself excluded
    integer: bool = False

    def __str__(self) -> str:
        what = "an integer" if self.integer else "a number"
        lo = f"{'>' if self.lo_open else '>='} {self.lo:g}" if self.lo > -math.inf else ""
        if self.hi == math.inf:
            return f"{what} {lo}".strip() if lo else f"a finite {what[2:]}"
        return f"{what} in {'(' if self.lo_open else '['}{self.lo:g}, {self.hi:g}]"

    def check(self, key: str, value) -> None:
        if value is None:  # "off", where the field's type allows None
            return
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(key, f"must be {self}, got {value!r}")
        v = float(value)
        inside = self.lo < v if self.lo_open else self.lo <= v
        if not (math.isfinite(v) and inside and v <= self.hi and (not self.integer or v.is_integer())):
            raise ConfigError(key, f"must be {self}, got {value}")


PROBABILITY = Bound(0.0, 1.0)  # probabilities, discount factors, fractions of a whole
POSITIVE = Bound(0.0, lo_open=True)  # rates, durations, scales
NON_NEGATIVE = Bound(0.0)  # coefficients where 0 switches a term off
COUNT = Bound(1, integer=True)
COUNT_OR_ZERO = Bound(0, integer=True)  # 0 means "never" or "all"


def bounded(default, bound: Bound):
    """A dataclass field whose allowed values `check_bounds` enforces."""
    return field(default=default, metadata={"bound": bound})


def check_bounds(node, key: str = "") -> None:
    """Every `bounded` field of a composed (structured) config inside its bound, no key its schema lacks, and
    no NaN or infinity anywhere. Every app validates a DictConfig, so that is what this walks."""
    from omegaconf import DictConfig, ListConfig, OmegaConf

    prefix = f"{key}." if key else ""
    if isinstance(node, DictConfig):
        kind = OmegaConf.get_type(node)
        bounds = (
            {f.name: f.metadata["bound"] for f in fields(kind) if "bound" in f.metadata} if is_dataclass(kind) else {}
        )
        known = {f.name for f in fields(kind)} if is_dataclass(kind) else None
        for name in node:
            name = str(name)
            if known is not None and name not in known:  # added with + or ++, which the schema cannot stop
                raise ConfigError(prefix + name, f"unknown key; known: {', '.join(sorted(known))}")
            if OmegaConf.is_missing(node, name):
                continue
            value = node[name]
            if name in bounds:
                bounds[name].check(prefix + name, value)
            check_bounds(value, prefix + name)
    elif isinstance(node, ListConfig):
        for i, value in enumerate(node):
            check_bounds(value, f"{key}[{i}]")
    elif isinstance(node, float) and not math.isfinite(node):
        raise ConfigError(key, f"must be finite, got {node}")


class RunError(RuntimeError):
    """A run that cannot go on for a reason outside its config (disk full, run dir in use); str() is one
    line that says what is intact and how to continue. The CLI prints it and exits 1."""
