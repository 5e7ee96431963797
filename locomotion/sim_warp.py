"""sim.backend=warp: BatchSim's interface on MuJoCo Warp (mujoco-warp, the `warp` extra), N worlds on a device.

The same arrays as BatchSim (qpos, qvel, ctrl, xfrc_applied in; sensordata, xpos, actuator_force, qfrc_bias
out), as torch tensors of Warp's float32 arrays: on the CPU device they are the arrays themselves
(warp.to_torch, no copy); on a GPU the env's tensors stay on the host, so they are host copies, the inputs
written to the device before each call and everything read back after it (a few kB per env and call).
Warp steps every world at once: there is no subset step (steps_subsets False; the actuator runs latency per
substep), a reset runs forward on all worlds and puts the others' outputs back, and nothing is reset by the
simulator itself (MuJoCo's bad-qacc reset): a bad qacc is a fault and the env restarts that world.
"""

from __future__ import annotations

import copy
from typing import Callable, Dict

import mujoco
import numpy as np
import torch

from locomotion.errors import ConfigError

_FAULTS = ("mujoco_error", "mujoco_reset", "bad_qacc", "bad_qpos", "bad_qvel", "bad_ctrl", "warp_overflow")
_INPUTS = ("qpos", "qvel", "ctrl", "xfrc_applied")
_OUTPUTS = ("qpos", "qvel", "sensordata", "xpos", "actuator_force", "qfrc_bias")
_DERIVED = ("body_subtreemass", "body_invweight0", "dof_invweight0", "actuator_acc0", "tendon_invweight0")
_MAXVAL = 1e10  # MuJoCo's mjMAXVAL: its bad qpos/qvel check


def _import_warp():
    try:
        import mujoco_warp as mjw
        import warp as wp
    except ImportError as e:
        raise ConfigError("sim.backend", f"warp needs mujoco-warp (pip install -e .[warp]): {e}") from None
    wp.config.log_level = wp.LOG_WARNING  # no line per compiled module
    return wp, mjw


def contact_capacity(model: mujoco.MjModel) -> tuple[int, int]:
    """(contacts, constraint rows) per world: 4 contacts per robot geom that collides (a foot on a box edge
    touches two or three boxes), 4 rows per pyramidal condim-3 contact plus one per dof and limited joint."""
    moving = model.body_rootid[model.geom_bodyid] != 0
    ncon = 4 * max(1, int(np.count_nonzero(moving & (model.geom_contype != 0))))
    nrows = 2 * (model.geom_condim.max(initial=3) - 1)
    return ncon, ncon * int(nrows) + model.nv + int(np.count_nonzero(model.jnt_limited))


class WarpSim:
    steps_subsets = False  # every call steps all worlds (actuator.step_with_latency switches ctrl per substep)
    skip_static = False

    def __init__(self, model: mujoco.MjModel, num_envs: int, *, device: str = "cpu"):
        """Refuses, in one line naming it, what mujoco-warp does not support (a solver option, a geom type,
        a sensor), before the kernels compile (~35 s on a 2-core CPU the first time; warp caches them)."""
        wp, mjw = _import_warp()
        self.wp, self.mjw = wp, mjw
        self.model, self.num_envs = model, num_envs
        try:
            self.device = wp.get_device(device)
        except (RuntimeError, ValueError) as e:
            raise ConfigError("sim.warp_device", f"{device!r}: {str(e).splitlines()[0]}") from None
        ncon, njmax = contact_capacity(model)
        with wp.ScopedDevice(self.device):
            try:
                self.wm = mjw.put_model(model)
            except (NotImplementedError, ValueError) as e:
                raise ConfigError("sim.backend", f"warp does not support this model: {e}") from None
            self.wd = mjw.make_data(model, nworld=num_envs, nconmax=ncon, njmax=njmax)
        self.zero_copy = self.device.is_cpu
        self._dev = {n: wp.to_torch(getattr(self.wd, n)) for n in {*_INPUTS, *_OUTPUTS}}
        self._dev["xfrc_applied"] = self._dev["xfrc_applied"].view(num_envs, model.nbody, 6)
        host = {n: t if self.zero_copy else t.cpu() for n, t in self._dev.items()}
        self.qpos, self.qvel, self.ctrl = host["qpos"], host["qvel"], host["ctrl"]  # (N, nq), (N, nv), (N, nu)
        self.xfrc_applied = host["xfrc_applied"]  # (N, nbody, 6)
        self.sensordata, self.xpos = host["sensordata"], host["xpos"]  # (N, nsensordata), (N, nbody, 3)
        self.actuator_force, self.qfrc_bias = host["actuator_force"], host["qfrc_bias"]  # (N, nu), (N, nv)
        self._host = host
        self._overflow = wp.to_torch(self.wd.overflow)  # (N,) OverflowType bits, cleared after each read
        self._expanded: Dict[str, tuple[np.ndarray, torch.Tensor]] = {}  # field -> (host rows, device rows)
        self.dt = float(model.opt.timestep)
        self._graph = None

    # ------------------------------------------------------------------ host <-> device
    def _push(self) -> None:
        if not self.zero_copy:
            for n in _INPUTS:
                self._dev[n].copy_(self._host[n])

    def _pull(self) -> None:
        if not self.zero_copy:
            for n in _OUTPUTS:
                self._host[n].copy_(self._dev[n])

    def _step_once(self) -> None:
        if self.device.is_cpu:
            self.mjw.step(self.wm, self.wd)
            return
        if self._graph is None:  # a CUDA graph of one step, captured after every model field was expanded
            with self.wp.ScopedDevice(self.device), self.wp.ScopedCapture() as capture:
                self.mjw.step(self.wm, self.wd)
            self._graph = capture.graph
        self.wp.capture_launch(self._graph)

    # ------------------------------------------------------------------ BatchSim's interface
    def step(self, nstep: int, ids: np.ndarray | None = None) -> Dict[str, torch.Tensor]:
        """All worlds, nstep physics substeps; per-cause fault masks (N,) bool, BatchSim's causes plus
        warp_overflow (more contacts or constraint rows than allocated: contact_capacity)."""
        if ids is not None and len(ids) != self.num_envs:
            raise ValueError("WarpSim steps every world at once (steps_subsets is False)")
        self._push()
        for _ in range(nstep):
            self._step_once()
        self._pull()
        return self._faults()

    def _faults(self) -> Dict[str, torch.Tensor]:
        ov = self._overflow.to("cpu", copy=True)
        self._overflow.zero_()
        bits = self.mjw.OverflowType
        capacity = int(bits.NEFC | bits.NJMAX_NNZ | bits.BROADPHASE | bits.NARROWPHASE | bits.CCD | bits.CONTACT_MATCH)
        bad = lambda t: ~torch.isfinite(t).all(1) | (t.abs() > _MAXVAL).any(1)
        none = torch.zeros(self.num_envs, dtype=torch.bool)
        masks = {
            "bad_qacc": (ov & int(bits.BADQACC)) != 0,
            "bad_qpos": bad(self.qpos),
            "bad_qvel": bad(self.qvel),
            "bad_ctrl": bad(self.ctrl),
            "warp_overflow": (ov & capacity) != 0,
        }
        return {k: masks.get(k, none) for k in _FAULTS}

    def _only(self, ids: np.ndarray, fn: Callable[[], None]) -> None:
        """fn() runs on every world; the outputs of the worlds not in ids are put back as they were."""
        others = torch.ones(self.num_envs, dtype=torch.bool)
        others[torch.as_tensor(ids, dtype=torch.long)] = False
        others = others.to(self._dev["qpos"].device)
        kept = {n: self._dev[n][others].clone() for n in ("sensordata", "xpos", "actuator_force", "qfrc_bias")}
        fn()
        for n, rows in kept.items():
            self._dev[n][others] = rows

    def reset(self, ids: np.ndarray, qpos: torch.Tensor, qvel: torch.Tensor) -> None:
        """Reset envs ids to the model defaults, then write their qpos/qvel and run forward."""
        if len(ids) == 0:
            return
        self._sync_model(ids)
        mask = torch.zeros(self.num_envs, dtype=torch.bool, device=self._dev["qpos"].device)
        mask[torch.as_tensor(ids, dtype=torch.long, device=mask.device)] = True
        self._push()  # the other worlds' inputs as the env left them
        self.mjw.reset_data(self.wm, self.wd, reset=self.wp.from_torch(mask))
        rows = torch.as_tensor(ids, dtype=torch.long)
        for n in ("qpos", "qvel", "ctrl", "xfrc_applied"):  # the reset rows, host side
            self._host[n][rows] = self._dev[n][rows.to(mask.device)].to(self._host[n].device)
        self.qpos[rows] = qpos.to(self.qpos.dtype)
        self.qvel[rows] = qvel.to(self.qvel.dtype)
        self._push()
        self._only(ids, lambda: self.mjw.forward(self.wm, self.wd))
        self._pull()
        self._overflow[mask] = 0

    def expand(self, name: str) -> np.ndarray:
        """Per-env values of a model field (domain randomization): (N, ...) float32 rows that reset and
        set_const send to the device. On the CPU device they are the model's own array."""
        if name in self._expanded:
            return self._expanded[name][0]
        self._batch_field(name)
        if name in ("body_mass", "body_inertia", "body_ipos", "body_iquat", "dof_armature"):
            for derived in _DERIVED:  # set_const writes them per world
                if derived not in self._expanded and getattr(self.wm, derived).shape[1] > 0:
                    self._batch_field(derived)
        return self._expanded[name][0]

    def _batch_field(self, name: str) -> None:
        wp = self.wp
        spec = next((f.type for f in _model_fields(self.mjw) if f.name == name), None)
        if spec is None or getattr(spec, "shape", ("",))[0] != "*":
            raise ConfigError("randomization", f"sim.backend=warp cannot set the model field {name} per world")
        one = getattr(self.wm, name)
        rows = np.repeat(one.numpy(), self.num_envs, axis=0)
        arr = wp.array(rows, dtype=one.dtype, device=self.device)
        setattr(self.wm, name, arr)
        self._graph = None  # a captured step holds the old array
        dev = wp.to_torch(arr)
        host = arr.numpy() if self.zero_copy else rows
        self._expanded[name] = (host, dev)

    def _sync_model(self, ids: np.ndarray) -> None:
        if self.zero_copy:
            return
        rows = torch.as_tensor(ids, dtype=torch.long)
        for host, dev in self._expanded.values():
            dev[rows.to(dev.device)] = torch.from_numpy(host[ids]).to(dev.device).view(len(ids), *dev.shape[1:])

    def set_const(self, ids: np.ndarray) -> None:
        """Derived inertia quantities follow envs ids' new masses, CoMs, inertias and armatures (all worlds
        are recomputed; the others' fields are unchanged, so are their results)."""
        self._sync_model(ids)
        self._push()
        self._only(ids, lambda: self.mjw.set_const(self.wm, self.wd))
        self._pull()

    def get_model(self, i: int) -> mujoco.MjModel:
        """Env i's model (its randomized fields), for rendering."""
        m = copy.copy(self.model)
        for name, (host, _) in self._expanded.items():
            getattr(m, name)[:] = np.asarray(host[i]).reshape(getattr(m, name).shape)
        return m


def _model_fields(mjw):
    import dataclasses

    return dataclasses.fields(mjw.Model)
