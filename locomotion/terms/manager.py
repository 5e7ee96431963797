"""TermManager: what the reward, observation, termination, event and curriculum managers share.

Each builds its terms from config entries `{func, params, ...}` through registry.resolve (a TERMS name or a
dotted path), builds each class term once with (env, **params), calls `reset(ids)` on the terms that have it
when episodes start and `update(env)` on the terms that have it once per step (before it computes them).
What a manager does with the values (weights, groups, time-outs) is its own.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import torch

from locomotion.terms import registry


class TermManager:
    """Builds, resets and updates the terms of one kind (table: the kind's TERMS, key: its config key).

    share_instances: one instance per (class, params) for every entry that names it (observation groups that
    repeat a term read one height scan); otherwise each entry builds its own (a reward with per-step state)."""

    def __init__(self, table: Mapping[str, Callable], key: str, *, share_instances: bool = False):
        self.table, self.key, self.share_instances = table, key, share_instances
        self.instances: dict = {}  # (class, params) -> instance, where instances are shared
        self._resetting: list = []  # class terms with reset(ids), in build order
        self._updating: list = []  # class terms with update(env), in build order
        self._env = None

    def build_term(self, env, name: str, cfg, *, key: str | None = None) -> tuple[Callable, dict[str, Any]]:
        """(callable, params) of the entry `name` (errors name key, else `<kind's key>.<name>`): a function
        and its params, or a class term's instance and {}."""
        func = registry.resolve(self.table, cfg.func or name, key or f"{self.key}.{name}")
        params = dict(cfg.params)
        if isinstance(func, type):  # inspect.isclass, in a form the type checker narrows
            self._env = env
            return self.instance(func, params), {}
        return func, params

    def instance(self, func: type, params: dict[str, Any]):
        """The instance of class term func with params (shared where share_instances); a class term may ask
        for another it builds on (the noisy height scan reads the clean one)."""
        key = (func, repr(sorted(params.items())))
        if self.share_instances and key in self.instances:
            return self.instances[key]
        term = func(self._env, **params)
        if self.share_instances:
            self.instances[key] = term
        if callable(getattr(term, "reset", None)):
            self._resetting.append(term)
        if callable(getattr(term, "update", None)):
            self._updating.append(term)
        return term

    def reset(self, ids: torch.Tensor) -> None:
        """Envs ids start an episode: every class term with per-episode state resets theirs."""
        for term in self._resetting:
            term.reset(ids)

    def update(self, env) -> None:
        """Once per step, before the terms are computed: class terms with per-step state advance."""
        for term in self._updating:
            term.update(env)
