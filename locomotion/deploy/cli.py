"""The deploy commands' command line: key=value overrides (Hydra's syntax for plain keys: `null`, `true`,
numbers, `[a, b]`, `{k: v}`, `map.key=value`) set on a settings dataclass, a bad key or value one line on
stderr and exit 2. Plain Python, no OmegaConf or Hydra: `sim2sim` and `play` run on a deploy-only install
(numpy, mujoco, onnxruntime; pyproject's `deploy` extra)."""

from __future__ import annotations

import dataclasses
import logging
import sys
import types
import typing
from typing import Any, Callable

from locomotion.errors import ConfigError


def _split_top(text: str, sep: str) -> list[str]:
    """text split at sep outside brackets and quotes."""
    parts, depth, quote, cur = [], 0, "", ""
    for ch in text:
        if quote:
            quote = "" if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        elif ch == sep and depth == 0:
            parts.append(cur)
            cur = ""
            continue
        cur += ch
    return [*parts, cur]


def parse_value(text: str) -> Any:
    """One override's value: null, true/false, an int, a float, a [list], a {map}, else the string."""
    t = text.strip()
    if len(t) >= 2 and t[0] == t[-1] and t[0] in "'\"":
        return t[1:-1]
    if t.startswith("[") and t.endswith("]"):
        inner = t[1:-1].strip()
        return [parse_value(x) for x in _split_top(inner, ",")] if inner else []
    if t.startswith("{") and t.endswith("}"):
        inner = t[1:-1].strip()
        pairs = [_split_top(x, ":") for x in _split_top(inner, ",")] if inner else []
        if any(len(p) != 2 for p in pairs):
            raise ValueError(f"{text!r} is not a {{key: value}} map")
        return {str(parse_value(k)): parse_value(v) for k, v in pairs}
    low = t.lower()
    if low in ("null", "none", "~"):
        return None
    if low in ("true", "false"):
        return low == "true"
    for cast in (int, float):
        try:
            return cast(t)
        except ValueError:
            pass
    return t


def _coerce(key: str, value: Any, hint: Any, *, raw: str) -> Any:
    """value as the field's type hint (str, int, float, bool, list[X], dict[str, X], X | None)."""
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin in (typing.Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        (hint,) = [a for a in args if a is not type(None)]
        return _coerce(key, value, hint, raw=raw)
    wrong = ConfigError(key, f"expects {getattr(hint, '__name__', hint)}, got {raw!r}")
    if origin is list:
        if not isinstance(value, list):
            raise wrong
        return [_coerce(key, v, args[0] if args else Any, raw=raw) for v in value]
    if origin is dict:
        if not isinstance(value, dict):
            raise wrong
        return {str(k): _coerce(key, v, args[1] if args else Any, raw=raw) for k, v in value.items()}
    if hint is str:
        return raw.strip().strip("'\"") if not isinstance(value, str) else value
    if hint is bool:
        if not isinstance(value, bool):
            raise wrong
        return value
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise wrong
        return value
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise wrong
        return float(value)
    return value


def parse_overrides(schema: type, args: list[str]):
    """schema() with each `key=value` of args set; a ConfigError naming the key for an unknown key or a bad
    value."""
    hints = typing.get_type_hints(schema)
    cfg = schema()
    for arg in args:
        key, eq, raw = arg.lstrip("+").partition("=")
        if not eq:
            raise ConfigError(arg, "expected key=value")
        name, _, sub = key.partition(".")
        if name not in hints or not any(f.name == name for f in dataclasses.fields(schema)):
            known = ", ".join(f.name for f in dataclasses.fields(schema))
            raise ConfigError(key, f"unknown key; known: {known}")
        try:
            value = parse_value(raw)
        except ValueError as e:
            raise ConfigError(key, str(e)) from None
        if sub:  # map.key=value: one entry of a dict field
            if typing.get_origin(hints[name]) is not dict:
                raise ConfigError(key, f"{name} is not a map")
            entry = _coerce(key, value, typing.get_args(hints[name])[1], raw=raw)
            setattr(cfg, name, {**getattr(cfg, name), sub: entry})
        else:
            setattr(cfg, name, _coerce(key, value, hints[name], raw=raw))
    return cfg


def run_cli(schema: type, fn: Callable, argv: list[str] | None = None) -> None:
    args = list(sys.argv[1:] if argv is None else argv)
    if any(a in ("--help", "-h") for a in args):
        from locomotion.apps.help import app_help
        from locomotion.apps.registry import APPS

        ref = f"{schema.__module__}:{schema.__name__}"
        print(app_help(next(a.name for a in APPS.values() if a.schema == ref)))
        sys.exit(0)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    try:
        fn(parse_overrides(schema, args))
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
