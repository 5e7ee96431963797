"""key=value settings onto a dataclass, with the standard library alone (the runtime imports no OmegaConf):
numbers, true/false, null, [a, b] lists and JSON objects; an unknown key or a bad value is a ConfigError
naming it."""

from __future__ import annotations

import dataclasses
import json
import typing

from locomotion.errors import ConfigError

NULL = ("null", "none", "~")


def _number(key: str, text: str, kind: type):
    try:
        return kind(text)
    except ValueError:
        raise ConfigError(key, f"expected {'an integer' if kind is int else 'a number'}, got {text!r}") from None


def _value(key: str, text: str, hint):
    """text read as the field's type hint (a float, int, bool, str, list of floats, dict, or X | None)."""
    args = typing.get_args(hint)
    if type(None) in args:
        if text.strip().lower() in NULL:
            return None
        hint = next(a for a in args if a is not type(None))
    origin = typing.get_origin(hint) or hint
    if origin is bool:
        if text.lower() not in ("true", "false"):
            raise ConfigError(key, f"expected true or false, got {text!r}")
        return text.lower() == "true"
    if origin in (int, float):
        return _number(key, text, origin)
    if origin is list:
        inner = text.strip()
        if not (inner.startswith("[") and inner.endswith("]")):
            raise ConfigError(key, f"expected a list [a, b, ...], got {text!r}")
        return [_number(key, x.strip(), float) for x in inner[1:-1].split(",") if x.strip()]
    if origin is dict:
        try:
            d = json.loads(text)
        except json.JSONDecodeError:
            raise ConfigError(key, f'expected a JSON object ({{"a": "b"}}), got {text!r}') from None
        if not isinstance(d, dict):
            raise ConfigError(key, f"expected a JSON object, got {text!r}")
        return d
    return text


def parse(cls: type, argv: list[str]):
    """cls(**settings) from key=value arguments."""
    hints = typing.get_type_hints(cls)
    names = [f.name for f in dataclasses.fields(cls)]
    values = {}
    for a in argv:
        key, eq, text = a.partition("=")
        if not eq:
            raise ConfigError(a, "expected key=value")
        if key not in names:
            raise ConfigError(key, f"unknown setting; settings: {', '.join(names)}")
        values[key] = _value(key, text, hints[key])
    return cls(**values)
