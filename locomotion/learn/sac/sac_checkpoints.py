"""An `algo=sac` run's files: model_<it>.pt (the deterministic policy for evaluate and export, SB3's networks,
optimizers, entropy coefficient, counters and observation statistics) and replay_buffer.pt (the newest replay
buffer only, tagged with its iteration)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from locomotion.errors import ConfigError
from locomotion.learn.io import checkpoints
from locomotion.learn.sac.sac_policy import SacPolicy

BUFFER_FILE = "replay_buffer.pt"
_BUFFER_ARRAYS = ("observations", "next_observations", "actions", "rewards", "dones", "timeouts")


def save_state(model, policy: SacPolicy, *, iteration: int, infos: dict) -> dict:
    """What model_<it>.pt holds (the buffer goes to its own file: save_buffer)."""
    ent = model.log_ent_coef if model.ent_coef_optimizer is not None else model.ent_coef_tensor
    return {
        "actor_state_dict": policy.state_dict(),
        "iter": iteration,
        "sb3": {
            "parameters": model.get_parameters(),
            "ent_coef": ent.detach().clone(),
            "num_timesteps": int(model.num_timesteps),
            "n_updates": int(model._n_updates),
            "episode_num": int(model._episode_num),
            "obs_rms": obs_rms(model),
        },
        "infos": infos,
    }


def load_state(model, saved: dict, key: str) -> None:
    load_weights(model, saved, key)
    s = saved["sb3"]
    model.num_timesteps, model._n_updates, model._episode_num = s["num_timesteps"], s["n_updates"], s["episode_num"]


def load_weights(model, saved: dict, key: str) -> None:
    """The networks, optimizers, entropy coefficient and observation statistics (not the counters)."""
    s = saved["sb3"]
    try:
        model.set_parameters(s["parameters"], exact_match=True)
    except (RuntimeError, ValueError, KeyError) as e:
        raise ConfigError(key, f"does not fit this run's SAC networks: {str(e).splitlines()[0]}") from None
    ent = model.log_ent_coef if model.ent_coef_optimizer is not None else model.ent_coef_tensor
    with torch.no_grad():
        ent.copy_(s["ent_coef"])  # in place: the entropy optimizer holds this tensor
    rms = getattr(model.get_env(), "obs_rms", None)
    if rms is not None and s["obs_rms"] is not None:
        rms.mean, rms.var, rms.count = (np.array(s["obs_rms"][k]) for k in ("mean", "var", "count"))


def obs_rms(model) -> dict | None:
    rms = getattr(model.get_env(), "obs_rms", None)
    return None if rms is None else {"mean": rms.mean.copy(), "var": rms.var.copy(), "count": float(rms.count)}


def save_buffer(model, path: Path, iteration: int) -> None:
    rb = model.replay_buffer
    n = rb.buffer_size if rb.full else rb.pos
    arrays = {k: getattr(rb, k)[:n].copy() for k in _BUFFER_ARRAYS}
    checkpoints.atomic_save({"iter": iteration, "pos": rb.pos, "full": rb.full, "arrays": arrays}, path)


def load_buffer(model, path: Path, iteration: int) -> bool:
    """The replay buffer of `iteration` back into the model; False (and the buffer left empty) if the file
    is missing or belongs to another iteration."""
    if not path.is_file():
        return False
    saved = torch.load(str(path), map_location="cpu", weights_only=False)
    rb = model.replay_buffer
    if saved.get("iter") != iteration or any(
        a.shape[1:] != getattr(rb, k).shape[1:] for k, a in saved["arrays"].items()
    ):
        return False
    for k, a in saved["arrays"].items():
        getattr(rb, k)[: len(a)] = a
    rb.pos, rb.full = saved["pos"], saved["full"]
    return True
