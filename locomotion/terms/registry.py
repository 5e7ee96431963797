"""How a config names a term: by its registry name (the kind's TERMS table) or by a dotted path.

    task.rewards.foot_slip: {func: my_pkg.rewards.foot_slip, weight: -0.1, params: {...}}

(`my_pkg.rewards:foot_slip` says the same.) A term is a function `f(env, **params) -> Tensor`, or a class
`C(env, **params)`, built once, whose instance is called as `c(env) -> Tensor` and may have `reset(env_ids)`
(per-episode state) and `update(env)` (once per step, before the manager computes its terms). Every manager
(manager.TermManager) resolves, builds, resets and updates terms through this module.
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable, Mapping, Sequence
from typing import Any, cast

from locomotion.errors import POSITIVE, PROBABILITY, ConfigError
from terrains.types import terrain_type


def resolve(table: Mapping[str, Callable], func: str, key: str) -> Callable:
    """The term `func` names: a key of table, or `module.path.attribute` (or `module.path:attribute`)
    importable from sys.path."""
    if ":" not in func and "." not in func:
        if func not in table:
            known = ", ".join(sorted(table)) or "none of its own"
            raise ConfigError(key, f"unknown term {func!r}; known: {known} (or module.path.name)")
        return table[func]
    module_name, _, attr = func.partition(":") if ":" in func else func.rpartition(".")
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
    """Each term names a known (or importable) term, and its params are arguments that term takes, of the
    kind its default is (a number for a number, a list for a list, a bool for a bool; a default of None takes
    anything); probabilities and fractions (`*prob`, `*fraction`) in [0, 1], `sigma*` > 0, `tile_types` names of
    terrain types."""
    for name, term in terms.items():
        func = resolve(table, term.func or name, f"{key}.{name}")
        allowed = parameters(func)
        if allowed is None:
            continue
        defaults = _defaults(func)
        for k, value in term.params.items():
            if k not in allowed:
                raise ConfigError(
                    f"{key}.{name}.params.{k}",
                    f"{term.func or name} takes no such parameter; it takes: {', '.join(allowed) or 'none'}",
                )
            check_param(f"{key}.{name}.params.{k}", value, defaults.get(k, inspect.Parameter.empty))


def _defaults(term: Callable) -> dict[str, Any]:
    sig = inspect.signature(term.__init__ if inspect.isclass(term) else term)
    return {n: p.default for n, p in sig.parameters.items()}


def check_param(key: str, value: Any, default: Any) -> None:
    """value is of its default's kind; named probabilities, fractions and widths are in range."""
    name = key.rsplit(".", 1)[-1]
    if default is None or default is inspect.Parameter.empty:
        return
    if isinstance(default, bool):
        ok = isinstance(value, bool)
    elif isinstance(default, (int, float)):
        ok = isinstance(value, (int, float)) and not isinstance(value, bool)
    elif isinstance(default, (list, tuple)):
        ok = isinstance(value, (list, tuple)) or type(value).__name__ == "ListConfig"
    elif isinstance(default, str):
        ok = isinstance(value, str)
    else:
        return
    if not ok:
        raise ConfigError(key, f"expected a {type(default).__name__} like its default {default!r}, got {value!r}")
    if name == "tile_types":
        for t in cast("Sequence[str]", value):  # a list, checked above
            check_terrain_type(key, t)
    if isinstance(default, (int, float)) and not isinstance(default, bool):
        if name.endswith(("prob", "fraction")):
            PROBABILITY.check(key, value)
        elif name.startswith("sigma"):
            POSITIVE.check(key, value)


def check_terrain_type(key: str, name: str) -> None:
    """A terrain type's name or dotted path (terrains.types.terrain_type), or a one-line error at `key`."""
    try:
        terrain_type(name)
    except KeyError as e:
        raise ConfigError(key, str(e.args[0])) from None
