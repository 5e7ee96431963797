"""Left-right symmetry for rsl-rl's augmentation and mirror loss (`algo.symmetry`, Mittal et al. 2024).

The mirror is the reflection about the world's x-z plane through the base (y -> -y): base-frame vectors
become S v_b with S = diag(1, -1, 1) (gravity, linear velocity), pseudovectors -S w (angular velocity),
left and right legs swap. Every observation group and the action are signed permutations of their columns,
mirror(x) = x[..., perm] * sign, built once per env from the compiled model:

- partners come from the names (one left/right marker swapped: FL/FR, LF/RF, L1/R1, left_/right_), and
  must be the mirror image of each other in the model at qpos0 (anchors and feet within TOLERANCE_M);
- a joint's sign is -a_partner . (S a), with a its axis in the base frame: a hinge about y keeps its sign,
  one about x or z (hip abduction, a hexapod's coxa) flips it.

A term without a rule (MIRROR_RULES, or a staticmethod `mirror(robot_mirror, term, width) -> (perm, sign)` on
the term) is refused in one line.

Long: the settings (SymmetryCfg, resolve) stay beside the mirror they check, so that what `enabled: auto` turns off
is exactly what `enabled: true` refuses.
"""

from __future__ import annotations

import inspect
import re
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np
import torch
from tensordict import TensorDict

from locomotion.errors import NON_NEGATIVE, ConfigError, bounded
from locomotion.robot import build_scene
from locomotion.terms import exteroception as ext
from locomotion.terms import observations as obs
from locomotion.terms.observation_manager import History
from locomotion.terms import registry
from locomotion.terms.randomization import PARAM_NAMES

AUGMENT_FUNC = "locomotion.learn.ppo.symmetry:augment"  # what rsl-rl resolves and calls
TOLERANCE_M = 0.01  # a partner's anchor or foot may sit this far from the mirror image (mesh rounding)
MIRRORED_ACTIONS = ("joint_position", "torque")  # per-joint actions; foot boxes need not be symmetric
FLIP_Y = np.array([1.0, -1.0, 1.0])
_WORDS = (("left", "right"), ("Left", "Right"), ("LEFT", "RIGHT"))
WORD_SWAPS = [*_WORDS, *((b, a) for a, b in _WORDS)]  # left/right words, either way


@dataclass
class SymmetryCfg:
    """algo.symmetry: rsl-rl's symmetry_cfg, with our mirror as data_augmentation_func."""

    enabled: Any = False  # true, false, or auto: on where the robot, every term and the action mirror (resolve)
    use_data_augmentation: bool = True  # mirrored samples appended to every mini-batch (it doubles)
    use_mirror_loss: bool = False  # MSE between pi(mirror(o)) and mirror(pi(o)), weighted below
    mirror_loss_coeff: float = bounded(0.0, NON_NEGATIVE)


def resolve(cfg) -> tuple[bool, str]:
    """(on, why) for algo.symmetry.enabled. true: on, refusing in one line what cannot be mirrored; false: off;
    auto: on where it can be, else off with the reason (another action space, a user term, an asymmetric robot,
    SAC or RMA), so that changing one of those does not stop the default recipe."""
    value = cfg.algo.symmetry.enabled
    if not (value is True or value is False or value == "auto"):
        raise ConfigError("algo.symmetry.enabled", f"expected true, false or auto, got {value!r}")
    if value is False:
        return False, "off"
    if value == "auto":
        if cfg.algo.name == "sac" or cfg.algo.env_encoder is not None:
            return False, f"off (auto: not with {'algo=sac' if cfg.algo.name == 'sac' else 'algo.env_encoder'})"
        try:
            check_config(cfg)
        except ConfigError as e:
            return False, f"off (auto: {e})"
    else:
        check_config(cfg)  # true: what cannot be mirrored is refused
    return True, "on (auto)" if value == "auto" else "on"


def rsl_rl_symmetry_cfg(cfg) -> dict | None:
    """algorithm.symmetry_cfg for rsl-rl (None when off); enabled=true refuses what cannot be mirrored, in one line."""
    if not resolve(cfg)[0]:
        return None
    s = cfg.algo.symmetry
    return {
        "use_data_augmentation": bool(s.use_data_augmentation),
        "use_mirror_loss": bool(s.use_mirror_loss),
        "mirror_loss_coeff": float(s.mirror_loss_coeff),
        "data_augmentation_func": AUGMENT_FUNC,
    }


def check_config(cfg) -> None:
    """Before any env: every observation term has a rule, the action kind mirrors, the robot is symmetric."""
    _check_actions(cfg.task.actions.kind)
    for gname, g in cfg.task.observations.items():
        for tname, t in g.terms.items():
            key = f"task.observations.{gname}.terms.{tname}"
            _rule(registry.resolve(obs.TERMS, t.func or tname, key), key)
    model, info = build_scene(cfg.robot, cfg.sim)
    RobotMirror.build(model, info, cfg.robot)


def _check_actions(kind: str) -> None:
    if kind not in MIRRORED_ACTIONS:
        msg = f"actions {kind!r} have no mirror; symmetry takes {', '.join(MIRRORED_ACTIONS)}"
        raise ConfigError("algo.symmetry.enabled", msg)


def _rule(func, key: str):
    rule = MIRROR_RULES.get(func) or getattr(func, "mirror", None)
    if rule is None:
        raise ConfigError(key, "has no mirror rule for algo.symmetry (give the term a `mirror` attribute)")
    return rule


# ---------------------------------------------------------------- partners and signs from the model
def _swapped_names(name: str) -> list[str]:
    """name with one left/right marker swapped: a left/right word, or one L/R letter of a token of at most
    3 characters (FR -> FL, RL -> RR: only one letter, as R also means rear)."""
    out = [name.replace(a, b) for a, b in WORD_SWAPS if a in name]
    tokens = re.split(r"([^A-Za-z0-9]+)", name)
    swap = {"L": "R", "R": "L", "l": "r", "r": "l"}
    for i, tok in enumerate(tokens):
        if len(tok) > 3:
            continue
        for k, ch in enumerate(tok):
            if ch in swap:
                out.append("".join([*tokens[:i], tok[:k] + swap[ch] + tok[k + 1 :], *tokens[i + 1 :]]))
    return out


def partners(key: str, names: list[str], points_b: np.ndarray) -> np.ndarray:
    """(n,) index of each name's mirror partner: a swapped name whose point (base frame, m) is the mirror
    image of its own; a name without a left/right marker is its own partner, on the plane."""
    index = {n: i for i, n in enumerate(names)}
    perm = []
    for i, name in enumerate(names):
        cands = [index[c] for c in _swapped_names(name) if c in index] or [i]
        errs = [float(np.linalg.norm(points_b[c] - FLIP_Y * points_b[i])) for c in cands]
        j = cands[int(np.argmin(errs))]
        if min(errs) > TOLERANCE_M:
            raise ConfigError(
                key,
                f"{name!r} has no left-right mirror partner ({names[j]!r} is {min(errs):.3f} m off its mirror "
                "image); name legs FL/FR, LF/RF, L1/R1 or left_/right_",
            )
        perm.append(j)
    perm = np.array(perm)
    if not np.array_equal(perm[perm], np.arange(len(names))):
        raise ConfigError(key, f"left-right partners are not pairs: {[names[j] for j in perm]}")
    return perm


@dataclass
class RobotMirror:
    """The robot's mirror: joints (perm, sign), feet and penalized bodies (perm), as long tensors."""

    joint_perm: torch.Tensor
    joint_sign: torch.Tensor
    foot_perm: torch.Tensor
    penalized_perm: torch.Tensor

    @staticmethod
    def build(model: mujoco.MjModel, info, robot_cfg) -> RobotMirror:
        data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, data)
        rot_b, pos_b = data.xmat[info.base_body_id].reshape(3, 3), data.xpos[info.base_body_id]
        to_base = lambda p_w: (p_w - pos_b) @ rot_b  # world points (n, 3) -> base frame
        jids = [model.joint(n).id for n in info.joint_names]
        perm = partners("robot.joint_names", list(info.joint_names), to_base(data.xanchor[jids]))
        axis_b = data.xaxis[jids] @ rot_b
        sign = -np.sum(axis_b[perm] * (FLIP_Y * axis_b), axis=1)
        bad = np.flatnonzero(np.abs(np.abs(sign) - 1.0) > 0.05)
        if len(bad):
            a, b = info.joint_names[int(bad[0])], info.joint_names[perm[int(bad[0])]]
            raise ConfigError("robot.joint_names", f"{a!r}'s axis is not the mirror of {b!r}'s")
        sign = np.sign(sign)
        if np.abs((d := np.asarray(info.default_joint_pos))[perm] * sign - d).max() > 1e-3:
            raise ConfigError("robot.default_joint_pos", "the homing pose is not left-right symmetric")
        feet = partners("robot.foot_bodies", list(robot_cfg.foot_bodies), to_base(data.xpos[info.foot_body_ids]))
        pen_names = list(robot_cfg.penalized_contact_bodies)
        pen_ids = [model.body(n).id for n in pen_names]
        pen = partners("robot.penalized_contact_bodies", pen_names, to_base(data.xpos[pen_ids]))
        t = lambda a: torch.as_tensor(a, dtype=torch.long)
        return RobotMirror(t(perm), torch.as_tensor(sign, dtype=torch.float32), t(feet), t(pen))


# ---------------------------------------------------------------- observation rules: (perm, sign) of a term
def _fixed(*signs: float):
    return lambda m, term, k: (torch.arange(k), torch.tensor(signs, dtype=torch.float32))


def _frames(perm: torch.Tensor, sign: torch.Tensor, k: int):
    """perm and sign applied to each of the k // len(perm) frames of a history (or a repeated block)."""
    n = len(perm)
    if k % n:
        raise ValueError(f"a term of width {k} is not frames of {n} columns")
    offsets = torch.arange(k // n).repeat_interleave(n) * n
    return perm.repeat(k // n) + offsets, sign.repeat(k // n)


def _blocks(outer: torch.Tensor, inner: torch.Tensor, inner_sign: torch.Tensor):
    """Blocks (one per foot) permuted by outer, the columns in each by inner: x.view(L, B)."""
    b = len(inner)
    return (outer[:, None] * b + inner[None]).flatten(), inner_sign.repeat(len(outer))


def _joints(m: RobotMirror, term, k: int):
    return _frames(m.joint_perm, m.joint_sign, k)


def _bodies(attr: str):
    """Per-body columns (feet, penalized bodies), permuted by the RobotMirror's attr."""
    return lambda m, term, k: _frames(getattr(m, attr), torch.ones(len(getattr(m, attr))), k)


def _feet_world_vec(m: RobotMirror, term, k: int):
    return _blocks(m.foot_perm, torch.arange(3), torch.tensor([1.0, -1.0, 1.0]))


def point_perm(offsets_m: torch.Tensor) -> torch.Tensor:
    """(P,) index of each sample point's mirror image (x, -y) in a scan pattern (P, 2)."""
    mirrored = offsets_m * torch.tensor([1.0, -1.0])
    dist, perm = (mirrored[:, None] - offsets_m[None]).norm(dim=-1).min(dim=1)
    if float(dist.max()) > 1e-4:
        raise ValueError("the scan pattern is not left-right symmetric")
    return perm


def _star_scan(m: RobotMirror, term, k: int):
    scanner = term.scanner if hasattr(term, "scanner") else term.clean.scanner
    p = point_perm(scanner.offsets)
    return _blocks(m.foot_perm, p, torch.ones(len(p)))


def _grid_scan(m: RobotMirror, term, k: int):
    return point_perm(term.scanner.offsets), torch.ones(k)


def _randomized_params(m: RobotMirror, term, k: int):
    sign = torch.ones(k)
    sign[PARAM_NAMES.index("com_offset_y_m")] = -1.0
    return torch.arange(k), sign


MIRROR_RULES = {
    obs.base_lin_vel: _fixed(1, -1, 1),
    obs.base_ang_vel: _fixed(-1, 1, -1),  # a pseudovector
    obs.projected_gravity: _fixed(1, -1, 1),
    obs.roll_pitch: _fixed(-1, 1),
    obs.base_height: _fixed(1),
    obs.velocity_command: _fixed(1, -1, -1),  # vx, vy, yaw rate
    obs.base_height_command: _fixed(1),
    obs.joint_pos: _joints,
    obs.joint_pos_rel: _joints,  # the homing pose is symmetric (RobotMirror.build checks)
    obs.joint_vel: _joints,
    obs.last_action: _joints,  # per-joint actions only (MIRRORED_ACTIONS)
    obs.cpg_phase: _bodies("foot_perm"),  # sin of each leg, then cos
    obs.foot_contact: _bodies("foot_perm"),
    obs.foot_air_time: _bodies("foot_perm"),
    obs.foot_contact_forces: _feet_world_vec,
    ext.foot_normals: _feet_world_vec,
    ext.leg_contact: _bodies("penalized_perm"),
    ext.height_scan_feet: _star_scan,
    ext.height_scan_feet_noisy: _star_scan,
    ext.height_scan_base: _grid_scan,
    ext.randomized_params: _randomized_params,
    ext.payload_params: _fixed(1, 1, 1, 1, 1, -1, 1),  # mass, diagonal inertia (unchanged), position (y flips)
    ext.model_params: _fixed(1, 1, 1),  # latency, mean joint friction loss and damping: scalars
    ext.payload_estimate: _fixed(1, 1, 1, 1),  # mass and diagonal inertia
}


# ---------------------------------------------------------------- the env's mirror and rsl-rl's function
@dataclass
class Mirror:
    """Each observation group's and the action's (perm, sign); mirror(x) = x[..., perm] * sign."""

    groups: dict[str, tuple[torch.Tensor, torch.Tensor]]
    action: tuple[torch.Tensor, torch.Tensor]

    @staticmethod
    def build(env) -> Mirror:
        _check_actions(env.cfg.task.actions.kind)
        robot = RobotMirror.build(env.model, env.info, env.cfg.robot)
        groups = {}
        for gname, (terms, *_) in env.obs_manager.groups.items():
            perms, signs, start = [], [], 0
            for tname, func, _, k in terms:
                key = f"task.observations.{gname}.terms.{tname}"
                term, frames = (func.term, func.length) if isinstance(func, History) else (func, 1)
                perm, sign = _rule(term if inspect.isroutine(term) else type(term), key)(robot, term, k // frames)
                if frames > 1:  # a history: the term's rule on each of its frames
                    perm, sign = _frames(perm, sign, k)
                if perm.shape != (k,) or sign.shape != (k,):
                    raise ConfigError(key, f"its mirror rule gives {tuple(perm.shape)} columns, the term has {k}")
                perms.append(perm + start)
                signs.append(sign)
                start += k
            groups[gname] = (torch.cat(perms), torch.cat(signs))
        return Mirror(groups, (robot.joint_perm, robot.joint_sign))

    def observations(self, obs_td: TensorDict) -> TensorDict:
        out = {g: _apply(obs_td[g], *perm_sign) for g, perm_sign in self.groups.items()}
        return TensorDict(out, batch_size=obs_td.batch_size, device=obs_td.device)

    def actions(self, actions: torch.Tensor) -> torch.Tensor:
        return _apply(actions, *self.action)


def _apply(x: torch.Tensor, perm: torch.Tensor, sign: torch.Tensor) -> torch.Tensor:
    return x[..., perm.to(x.device)] * sign.to(x.device, x.dtype)


def mirror_of(env) -> Mirror:
    """The env's Mirror, built on first use and kept on the env."""
    if getattr(env, "_symmetry_mirror", None) is None:
        env._symmetry_mirror = Mirror.build(env)
    return env._symmetry_mirror


def augment(
    env, obs: TensorDict | None = None, actions: torch.Tensor | None = None
) -> tuple[TensorDict | None, torch.Tensor | None]:
    """rsl-rl's data_augmentation_func: (obs, actions), each [originals; mirrored] (2 B), or None if None."""
    m = mirror_of(env)
    obs_out = None if obs is None else TensorDict.cat([obs, m.observations(obs)], dim=0)
    act_out = None if actions is None else torch.cat([actions, m.actions(actions)], dim=0)
    return obs_out, act_out
