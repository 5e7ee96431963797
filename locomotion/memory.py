"""How much memory N envs need, checked against what this machine (or its cgroup) has before allocating.

The per-env figures are fits to the RSS growth of real batches (MuJoCo 4.1.0, Go1; tests/test_memory.py).
"""

from __future__ import annotations

from pathlib import Path

import mujoco

from locomotion.errors import ConfigError

# a persistent batch's MjData: malloc reserves narena + nbuffer (~15-22 MB) but touches only what is written;
# measured after 50 substeps: 227 kB (flat, 22 geoms), 352 kB (blocks, 822), 421 kB (stairs, 1522),
# 600 kB (rough, 2922), i.e. 224 kB plus 128 B per geom
PERSISTENT_BASE_BYTES = 224_000
PERSISTENT_GEOM_BYTES = 128
# the env's torch buffers (observations, histories, actions, commands, ...): the default flat Go1 env, after
# its first step, holds 4.0 kB per env beyond its batch; not PPO's rollout storage, which the trainer adds
ENV_BUFFER_BYTES = 4_500


def available_bytes() -> int | None:
    """MemAvailable, or less where a cgroup limit leaves less; None where neither can be read."""
    found = []
    try:
        meminfo = Path("/proc/meminfo").read_text().splitlines()
        found += [int(line.split()[1]) * 1024 for line in meminfo if line.startswith("MemAvailable:")]
    except OSError:
        pass
    try:
        limit = Path("/sys/fs/cgroup/memory.max").read_text().strip()
        if limit != "max":
            found.append(int(limit) - int(Path("/sys/fs/cgroup/memory.current").read_text()))
    except (OSError, ValueError):
        pass
    return min(found) if found else None


def mujoco_bytes_per_env(model: mujoco.MjModel, persistent: bool = False) -> int:
    """One simulation's state row, the outputs BatchSim binds and its warning counters; persistent: its MjData."""
    state = mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_INTEGRATION)
    outputs = model.nsensordata + 3 * model.nbody + model.nu + model.nv  # sensordata, xpos, actuator_force, ...
    warnings = 3 * int(mujoco.mjtWarning.mjNWARNING)  # the batch's (count, time) int32 pairs and BatchSim's int64 copy
    row_bytes = 8 * (state + outputs + warnings)
    if not persistent:
        return row_bytes
    touched = PERSISTENT_BASE_BYTES + PERSISTENT_GEOM_BYTES * model.ngeom
    return row_bytes + min(touched, model.narena + model.nbuffer)


def batch_bytes(model: mujoco.MjModel, num_envs: int, *, persistent: bool = False) -> int:
    """num_envs envs: their simulations plus the env's own buffers."""
    return num_envs * (mujoco_bytes_per_env(model, persistent) + ENV_BUFFER_BYTES)


def _size(n_bytes: float) -> str:
    unit, scale = next((u, s) for u, s in (("GB", 1e9), ("MB", 1e6), ("kB", 1e3), ("B", 1)) if n_bytes >= s)
    return f"{n_bytes / scale:.1f} {unit}"


def _round_down(n: int) -> int:
    """n to two significant digits, rounded down (a limit to quote: it must still fit)."""
    scale = 10 ** max(len(str(n)) - 2, 0)
    return n // scale * scale


def check_fits(model: mujoco.MjModel, num_envs: int, key: str = "num_envs", *, persistent: bool = False) -> None:
    """ConfigError(key) when num_envs envs would need more memory than is available (not checked where unknown)."""
    available = available_bytes()
    need = batch_bytes(model, num_envs, persistent=persistent)
    if available is None or need <= available:
        return
    per_env = mujoco_bytes_per_env(model, persistent)
    each = f"{_size(per_env + ENV_BUFFER_BYTES)} each: {_size(per_env)} MuJoCo + {_size(ENV_BUFFER_BYTES)} env buffers"
    most = _round_down(available // (per_env + ENV_BUFFER_BYTES))
    message = f"{num_envs} envs need about {_size(need)} ({each}), {_size(available)} is available; at most {most} fit"
    raise ConfigError(key, message)
