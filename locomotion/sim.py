"""The one place MuJoCo is stepped: a thin wrapper over mujoco.batch.Batch (sim.backend=mujoco_batch, the
default), or MuJoCo Warp's worlds on a device (sim.backend=warp: sim_warp.WarpSim, the same interface).

N simulations of one compiled model on a C thread pool (GIL released). State
arrays (qpos, qvel, ctrl) are live float64 views, shared with torch without
copying; outputs (sensordata, xpos, actuator_force) are refreshed after each call.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Dict, Optional, Protocol

import mujoco
import mujoco.batch
import numpy as np
import torch

from locomotion.errors import Bound, ConfigError, check_choice
from locomotion.memory import check_fits


@dataclass
class SimCfg:
    timestep_s: float = 0.005  # physics at 200 Hz
    decimation: int = 4  # policy at 50 Hz
    num_threads: int = 0  # 0: all cores
    solver_iterations: int = 10
    ls_iterations: int = 20
    # skip the terrain's static boxes in kinematics (one MjData per env + MuJoCo sleeping, physics unchanged,
    # 1.26x env-steps/s on the rough grid); null: on when the world has > 100 geoms (BatchSim below)
    skip_static_geoms: Optional[bool] = None
    gravity_m_s2: Optional[float] = None  # null: the model's own (9.81 m/s^2 down)
    # mujoco_batch: MuJoCo's C batch on this machine's cores; warp: MuJoCo Warp (the `warp` extra) on warp_device
    backend: str = "mujoco_batch"
    warp_device: str = "cpu"  # warp's device: cpu, cuda:0, ...


BACKENDS = ("mujoco_batch", "warp")


def validate(s: SimCfg, key: str = "sim") -> None:
    Bound(1e-5, 0.1).check(f"{key}.timestep_s", s.timestep_s)  # 10 us .. 100 ms
    Bound(1, 1000, integer=True).check(f"{key}.decimation", s.decimation)
    Bound(0, 1024, integer=True).check(f"{key}.num_threads", s.num_threads)
    Bound(1, 10000, integer=True).check(f"{key}.solver_iterations", s.solver_iterations)
    Bound(1, 10000, integer=True).check(f"{key}.ls_iterations", s.ls_iterations)
    if s.gravity_m_s2 is not None:
        Bound(0.0, 100.0).check(f"{key}.gravity_m_s2", s.gravity_m_s2)
    check_choice(f"{key}.backend", s.backend, BACKENDS, what="backend")
    if s.backend == "warp" and s.skip_static_geoms:
        raise ConfigError(f"{key}.skip_static_geoms", "a mujoco_batch option (MuJoCo's sleeping); warp has none")


def merge_faults(a: Optional[Dict[str, torch.Tensor]], b: Dict[str, torch.Tensor]) -> Dict[str, torch.Tensor]:
    """Per-cause fault masks of two physics calls, or-ed (a None: b)."""
    return b if a is None else {k: a[k] | b[k] for k in b}


_WARNINGS = {
    "bad_qacc": mujoco.mjtWarning.mjWARN_BADQACC,
    "bad_qpos": mujoco.mjtWarning.mjWARN_BADQPOS,
    "bad_qvel": mujoco.mjtWarning.mjWARN_BADQVEL,
    "bad_ctrl": mujoco.mjtWarning.mjWARN_BADCTRL,
}


def _as_tensor(a: np.ndarray) -> torch.Tensor:
    with warnings.catch_warnings():  # outputs are read-only numpy views; we never write them
        warnings.simplefilter("ignore", UserWarning)
        return torch.from_numpy(a)


AUTO_SKIP_STATIC_GEOMS = 100  # skip_static=None turns it on above this many geoms on the world body


def resolve_skip_static(model: mujoco.MjModel, skip_static: Optional[bool]) -> bool:
    return int(model.body_geomnum[0]) > AUTO_SKIP_STATIC_GEOMS if skip_static is None else bool(skip_static)


class PhysicsSim(Protocol):
    """What the env, the actuator and the terms use of a batched simulation (BatchSim, sim_warp.WarpSim)."""

    model: mujoco.MjModel
    num_envs: int
    dt: float
    skip_static: bool
    steps_subsets: bool  # step(nstep, ids) advances ids alone (else every call steps all envs)
    qpos: torch.Tensor
    qvel: torch.Tensor
    ctrl: torch.Tensor
    xfrc_applied: torch.Tensor
    sensordata: torch.Tensor
    xpos: torch.Tensor
    actuator_force: torch.Tensor
    qfrc_bias: torch.Tensor

    def step(self, nstep: int, ids: np.ndarray | None = None) -> Dict[str, torch.Tensor]: ...
    def reset(self, ids: np.ndarray, qpos: torch.Tensor, qvel: torch.Tensor) -> None: ...
    def expand(self, name: str) -> np.ndarray: ...
    def set_const(self, ids: np.ndarray) -> None: ...
    def get_model(self, i: int) -> mujoco.MjModel: ...


def make_sim(model: mujoco.MjModel, num_envs: int, cfg: SimCfg) -> PhysicsSim:
    """The backend cfg.backend names."""
    if cfg.backend == "warp":
        from locomotion.sim_warp import WarpSim

        return WarpSim(model, num_envs, device=cfg.warp_device)
    return BatchSim(model, num_envs, num_threads=cfg.num_threads, skip_static=cfg.skip_static_geoms)


class BatchSim:
    steps_subsets = True

    def __init__(
        self, model: mujoco.MjModel, num_envs: int, *, num_threads: int = 0, skip_static: Optional[bool] = None
    ):
        """skip_static: keep one MjData per env and enable MuJoCo's sleeping, whose bookkeeping skips the
        world's static geoms (the terrain's boxes) in kinematics; every moving tree is set never to sleep, so
        the trajectories are bit-identical. It costs about 0.9 MB of memory per env. None: on when the world
        body has more than AUTO_SKIP_STATIC_GEOMS geoms (the rough grid has ~2,900 boxes)."""
        skip_static = resolve_skip_static(model, skip_static)
        self.model = model
        self.num_envs = num_envs
        self.skip_static = bool(skip_static)
        if skip_static:
            model.opt.enableflags |= int(mujoco.mjtEnableBit.mjENBL_SLEEP)
            model.tree_sleep_policy[:] = int(mujoco.mjtSleepPolicy.mjSLEEP_NEVER)
        check_fits(model, num_envs, persistent=self.skip_static)  # a one-line ConfigError, not a bad_alloc
        self.batch = mujoco.batch.Batch(model, num_envs, num_threads, persistent=skip_static)
        b = self.batch
        self.qpos = torch.from_numpy(b.bind("qpos"))  # (N, nq) live
        self.qvel = torch.from_numpy(b.bind("qvel"))  # (N, nv) live
        self.ctrl = torch.from_numpy(b.bind("ctrl"))  # (N, nu) live
        self.xfrc_applied = torch.from_numpy(b.bind("xfrc_applied"))  # (N, nbody, 6) live
        self.time = b.bind("time")  # (N,) live, s
        self.sensordata = _as_tensor(b.bind("sensordata"))  # (N, nsensordata)
        self.xpos = _as_tensor(b.bind("xpos"))  # (N, nbody, 3)
        self.actuator_force = _as_tensor(b.bind("actuator_force"))  # (N, nu)
        self.qfrc_bias = _as_tensor(b.bind("qfrc_bias"))  # (N, nv) gravity + Coriolis, from the last substep
        self._warn_ids = np.array([int(w) for w in _WARNINGS.values()])
        self._warn_seen = np.zeros((num_envs, len(_WARNINGS)), dtype=np.int64)
        self.dt = float(model.opt.timestep)

    def step(self, nstep: int, ids: np.ndarray | None = None) -> Dict[str, torch.Tensor]:
        """Advance envs ids (all if None) by nstep physics substeps; return per-cause fault masks (N,) bool.

        An env whose MuJoCo call raised keeps its pre-step state; MuJoCo's own
        warnings (bad qacc: it resets that data itself) are reported, not raised.
        """
        faults = {}
        t_before = self.time.copy()
        raised = np.zeros(self.num_envs, dtype=bool)
        try:
            self.batch.step(ids, nstep=nstep)
        except mujoco.batch.SimulationError as e:
            raised[e.ids] = True
        faults["mujoco_error"] = torch.from_numpy(raised)
        # MuJoCo resets a sim's data itself on NaN/huge qpos, qvel or qacc; its clock then restarts
        expected = t_before.copy()
        if ids is None:
            expected += nstep * self.dt
        else:
            expected[ids] += nstep * self.dt
        faults["mujoco_reset"] = torch.from_numpy(~raised & (np.abs(self.time - expected) > 0.5 * self.dt))
        counts = self.batch.warning[:, self._warn_ids, 0]
        rose = counts > self._warn_seen
        self._warn_seen = counts.astype(np.int64)
        rose_t = torch.from_numpy(rose)
        for i, name in enumerate(_WARNINGS):
            faults[name] = rose_t[:, i]
        return faults

    def reset(self, ids: np.ndarray, qpos: torch.Tensor, qvel: torch.Tensor) -> None:
        """Reset envs ids to the model defaults, then write their qpos/qvel and run forward."""
        if len(ids) == 0:
            return
        self.batch.reset(ids, stage=mujoco.mjtStage.mjSTAGE_NONE)
        self.qpos[ids] = qpos.to(self.qpos.dtype)
        self.qvel[ids] = qvel.to(self.qvel.dtype)
        self.batch.forward(ids)
        self._warn_seen[ids] = self.batch.warning[ids][:, self._warn_ids, 0]

    def expand(self, name: str) -> np.ndarray:
        """Per-env values of a model field (for domain randomization)."""
        return self.batch.expand(name)

    def set_const(self, ids: np.ndarray) -> None:
        """Derived inertia quantities follow envs ids' new masses, CoMs, inertias and armatures."""
        self.batch.set_const(ids)

    def get_model(self, i: int) -> mujoco.MjModel:
        """Env i's model (its randomized fields), for rendering."""
        return self.batch.get_model(i)
