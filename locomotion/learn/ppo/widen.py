"""`init_from` a checkpoint whose observation groups lack terms this run adds (a payload estimate on the shipped
teacher, say): the columns of the terms both runs have keep their first-layer weights and normalizer statistics;
an added term's columns get zero weight, so the new run starts from exactly the checkpoint's policy and value, and
a normalizer fitted to this run's first observations, so the term's input is on the scale of the others when
learning starts to use it (the checkpoint's normalizer has seen millions of samples and would barely move)."""

from __future__ import annotations

import torch

from locomotion.errors import ConfigError

FIRST_LAYER = "mlp.0.weight"
NORMALIZER = "obs_normalizer."


def stored_terms(run_cfg: dict, group: str) -> list[str]:
    """The term names of an observation group, in column order, from a checkpoint's stored config."""
    return list(((run_cfg.get("task") or {}).get("observations") or {}).get(group, {}).get("terms") or {})


def widen_inputs(
    state: dict, *, old_terms: list[str], new_slices: dict[str, slice], sample: torch.Tensor, key: str = "init_from"
) -> dict:
    """A copy of an MLP model's state dict (rsl-rl's MLPModel: `mlp.0.weight`, optional `obs_normalizer.*`)
    whose input is laid out as new_slices (term -> its columns in this run) instead of old_terms (the
    checkpoint's order, each term as wide as here). sample (batch, columns): this run's observations of the
    group, for the added terms' normalizer. Terms the checkpoint has and this run lacks are a ConfigError."""
    dropped = [t for t in old_terms if t not in new_slices]
    if dropped:
        raise ConfigError(
            key,
            f"the checkpoint observes {', '.join(dropped)}, which this run does not: only added "
            f"terms can start from it (this run: {', '.join(new_slices)})",
        )
    width = lambda t: new_slices[t].stop - new_slices[t].start
    old_dim, new_dim = sum(width(t) for t in old_terms), max(s.stop for s in new_slices.values())
    w_old = state[FIRST_LAYER]
    if w_old.shape[1] != old_dim:
        raise ConfigError(
            key,
            f"the checkpoint's {w_old.shape[1]} input columns are not its terms "
            f"{', '.join(old_terms)} at this run's widths ({old_dim} columns)",
        )
    old_cols = torch.zeros(new_dim, dtype=torch.bool)  # this run's columns that come from the checkpoint
    index = torch.zeros(new_dim, dtype=torch.long)  # ...and where they were there
    start = 0
    for t in old_terms:
        s = new_slices[t]
        old_cols[s] = True
        index[s] = torch.arange(start, start + width(t))
        start += width(t)
    out = dict(state)
    w = torch.zeros(w_old.shape[0], new_dim, dtype=w_old.dtype)
    w[:, old_cols] = w_old[:, index[old_cols]]
    out[FIRST_LAYER] = w
    if NORMALIZER + "_mean" in state:
        mean, var = sample.mean(0, keepdim=True), sample.var(0, unbiased=False, keepdim=True)
        for name, fresh in (("_mean", mean), ("_var", var), ("_std", var.sqrt())):
            old = state[NORMALIZER + name]
            v = fresh.to(old.dtype).clone()
            v[:, old_cols] = old[:, index[old_cols]]
            out[NORMALIZER + name] = v
    return out


def widen_checkpoint(loaded: dict, *, env, obs_groups: dict) -> list[str]:
    """Widen a read checkpoint's actor and critic in place to this run's policy and critic groups where the run
    adds terms (a model over several groups is left to the strict load). Returns the added `group.term`s."""
    stored = (loaded.get("infos") or {}).get("config") or {}
    obs, added = env.get_observations(), []
    for model, group in (("actor", "policy"), ("critic", "critic")):
        old, new = stored_terms(stored, group), env.obs_manager.term_slices(group)
        if not old or old == list(new) or obs_groups[model] != [group]:
            continue
        key = f"{model}_state_dict"
        loaded[key] = widen_inputs(loaded[key], old_terms=old, new_slices=new, sample=obs[group])
        added += [f"{group}.{t}" for t in new if t not in old]
    return sorted(set(added))
