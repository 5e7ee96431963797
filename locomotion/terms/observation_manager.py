"""ObservationManager: each group as clip(concat_k(term_k) + noise) * scale, float32 and finite, and the
ring buffers of the terms whose config asks for a history (`history_length`)."""

from __future__ import annotations

import torch

from locomotion.terms.manager import TermManager
from locomotion.terms.observations import TERMS, ObsGroupCfg


class History:
    """The last `length` values of one term, newest first (seed 004 Table 4.1: 3 x 12 joint positions), as
    (N, length * k). An env whose episode starts has a history of its first value only."""

    def __init__(self, term, params: dict, *, length: int, first: torch.Tensor):
        self.term, self.params, self.length = term, params, length
        self.buffer = first.unsqueeze(1).repeat(1, length, 1)

    def push(self, env, restarted: torch.Tensor) -> None:
        """One step on: the term's value now is the newest; envs restarted hold only it."""
        cur = self.term(env, **self.params)
        self.buffer[:] = torch.cat([cur.unsqueeze(1), self.buffer[:, :-1]], dim=1)
        if len(restarted):
            self.buffer[restarted] = cur[restarted].unsqueeze(1)

    def restart(self, env, ids: torch.Tensor) -> None:
        """Envs ids start over outside a step: their whole history is their value now; the others' stay."""
        self.buffer[ids] = self.term(env, **self.params)[ids].unsqueeze(1)

    def __call__(self, env) -> torch.Tensor:
        return self.buffer.flatten(1)


class ObservationManager(TermManager):
    """Noise amplitudes, clip bounds and scales are per-column vectors, so a group costs one random draw
    however many terms it has. Terms are built on the first update or compute (their shapes need a state);
    one class instance and one history per (term, params) serve every group that names them.

    Histories advance in `update` (once per step, after the resets); the envs reset since the last update or
    compute start theirs from their first state."""

    def __init__(self, groups_cfg: dict[str, ObsGroupCfg], gen: torch.Generator):
        super().__init__(TERMS, "task.observations", share_instances=True)
        self.gen = gen
        self.groups_cfg = groups_cfg
        self.groups = {}  # name -> (terms, noise, lo, hi, scale); terms: (name, callable, params, columns)
        self.histories: dict = {}  # (term, params, length) -> History
        self._restarted: list[torch.Tensor] = []  # ids reset since the histories last saw a state
        self._bias: dict = {}  # name -> [(columns, bias function)]
        self.noise_enabled = True
        # term function name -> () -> (N, k) per-episode sensor bias (the IMU's: DomainRandomization.imu_bias),
        # added with the noise to the groups that enable noise; set by the env before the first compute
        self.sensor_bias: dict = {}

    def _build(self, env) -> None:
        for gname, g in self.groups_cfg.items():
            terms, noise, lo, hi, scale, bias = [], [], [], [], [], []
            for tname, t in g.terms.items():
                func, params = self.build_term(env, tname, t, key=f"{self.key}.{gname}.terms.{tname}")
                if t.history_length:
                    func, params = self._history(env, func, params, length=t.history_length), {}
                k = func(env, **params).shape[-1]
                name = getattr(func, "__name__", type(func).__name__)
                if g.enable_noise and name in self.sensor_bias:  # a history's columns carry no bias
                    bias.append((slice(len(noise), len(noise) + k), self.sensor_bias[name]))
                terms.append((tname, func, params, k))
                noise += [t.noise if g.enable_noise else 0.0] * k
                c = float("inf") if t.clip is None else t.clip
                lo += [-c] * k
                hi += [c] * k
                scale += [t.scale] * k
            vec = lambda x: torch.tensor(x, dtype=torch.float32)
            self.groups[gname] = (terms, vec(noise), vec(lo), vec(hi), vec(scale))
            self._bias[gname] = bias

    def _history(self, env, func, params: dict, *, length: int) -> History:
        key = (func, repr(sorted(params.items())), length)
        if key not in self.histories:
            self.histories[key] = History(func, params, length=length, first=func(env, **params))
        return self.histories[key]

    def reset(self, ids: torch.Tensor) -> None:
        """Envs ids start an episode: class terms reset their per-episode state, histories start over."""
        super().reset(ids)
        self.restart_histories(ids)

    def restart_histories(self, ids: torch.Tensor) -> None:
        """Envs ids' histories hold only the next state the manager sees (at its next update or compute)."""
        self._restarted.append(ids)

    def update(self, env) -> None:
        """Once per step, after the resets and before compute: class terms with state and histories advance."""
        if not self.groups:
            self._build(env)
        super().update(env)
        restarted = self._take_restarted()
        for h in self.histories.values():
            h.push(env, restarted)

    def _take_restarted(self) -> torch.Tensor:
        ids = torch.cat(self._restarted) if self._restarted else torch.zeros(0, dtype=torch.long)
        self._restarted = []
        return ids

    def compute(self, env) -> dict:
        if not self.groups:
            self._build(env)
        if self._restarted:  # envs restarted outside a step (no update): their histories start from now
            restarted = self._take_restarted()
            for h in self.histories.values():
                h.restart(env, restarted)
        out = {}
        for gname, (terms, noise, lo, hi, scale) in self.groups.items():
            x = torch.cat([func(env, **params).float() for _, func, params, _ in terms], dim=-1)
            if self.noise_enabled and bool(noise.any()):
                x = x + noise * (2 * torch.rand(x.shape, generator=self.gen) - 1)
            if self.noise_enabled:
                for cols, bias in self._bias[gname]:
                    x[:, cols] += bias()
            x = torch.minimum(torch.maximum(x, lo), hi) * scale
            out[gname] = torch.nan_to_num(x, nan=0.0, posinf=0.0, neginf=0.0)
        return out

    def term_slices(self, group: str) -> dict:
        """name -> slice of the group's columns (for tests, export and replay)."""
        out, i = {}, 0
        for name, _, _, k in self.groups[group][0]:
            out[name] = slice(i, i + k)
            i += k
        return out
