"""How a config names a term: by its registry name (the module's TERMS table) or by a dotted path.

    task.rewards.foot_slip: {func: "my_pkg.rewards:foot_slip", weight: -0.1, params: {...}}

A term is a function `f(env, **params) -> Tensor`, or a class `C(env, **params)` whose instances are
called as `c(env) -> Tensor` and may have `reset(ids)` (per-episode state) and `update(env, reset_ids)`
(once per step, before the observations are computed). The managers build class terms once and reset them.
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable, Mapping
from typing import Any

from locomotion.errors import ConfigError


def resolve(table: Mapping[str, Callable], func: str, key: str) -> Callable:
    """The term `func` names: a key of table, or `module.path:attribute` importable from sys.path."""
    if ":" not in func:
        if func not in table:
            raise ConfigError(key, f"unknown term {func!r}; known: {', '.join(sorted(table))} (or module.path:name)")
        return table[func]
    module_name, _, attr = func.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as e:
        raise ConfigError(key, f"cannot import {module_name!r} for term {func!r}: {e}") from None
    term = getattr(module, attr, None)
    if term is None or not callable(term):
        raise ConfigError(key, f"{module_name} has no callable {attr!r}")
    return term


def parameters(term: Callable) -> list[str] | None:
    """The params a term takes (after env); None if it takes any (**kwargs)."""
    sig = inspect.signature(term.__init__ if inspect.isclass(term) else term)
    names = list(sig.parameters)
    if any(p.kind == p.VAR_KEYWORD for p in sig.parameters.values()):
        return None
    return names[2:] if inspect.isclass(term) else names[1:]  # after (self,) env


def check_terms(key: str, terms: Mapping[str, Any], table: Mapping[str, Callable]) -> None:
    """Each term names a known (or importable) term, and its params are arguments that term takes."""
    for name, term in terms.items():
        func = resolve(table, term.func or name, f"{key}.{name}")
        allowed = parameters(func)
        if allowed is None:
            continue
        for k in term.params:
            if k not in allowed:
                raise ConfigError(
                    f"{key}.{name}.params.{k}",
                    f"{term.func or name} takes no such parameter; it takes: {', '.join(allowed) or 'none'}",
                )


def build(env, func: Callable, params: Mapping[str, Any]) -> tuple[Callable, dict]:
    """(callable, params) for one configured term: a class term is instantiated with its params."""
    if isinstance(func, type):  # inspect.isclass, in a form the type checker narrows
        return func(env, **params), {}
    return func, dict(params)
