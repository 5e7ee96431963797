"""`evaluate scenario=robustness`: one table of whether a velocity policy survives leaving the physics it was
tuned in. Every row is the velocity grid on flat ground (velocity_grid.py), training observation noise off:

  nominal              the robot as described
  randomized           `robustness_randomization`'s ranges (default conf/randomization/robust.yaml, the
                       default recipe's), pushes off; the same set for every policy, whatever it trained with
  randomized x<k>      those ranges widened k times about their centres (`robustness_widen`, default 1.5)
  push <v> m/s         nominal physics, each robot pushed once at v m/s in a random direction at a random
                       time while walking; a fall within 3 s of the push counts against it
  model variant        `model_variant` (default conf/randomization/go1_model_variant.yaml): another model of
                       the robot (joint damping, friction loss, armature, link masses and inertias)
"""

from __future__ import annotations

import dataclasses
import math

from omegaconf import OmegaConf

from locomotion.envcfg import CONF_DIR, to_typed
from locomotion.errors import ConfigError
from locomotion.eval.velocity_grid import grid_from_cfg
from locomotion.terms.randomization import MODEL_FIELDS, RandomizationCfg

# [lo, hi] entries that widen about their centre, and the lowest value each may take
WIDENED = {
    "friction": 0.0,
    "motor_strength": 0.0,
    "added_base_mass_kg": -math.inf,
    "com_offset_m": -math.inf,
    "kp_scale": 0.0,
    "kd_scale": 0.0,
    "imu_gyro_bias_rad_s": -math.inf,
    "imu_gravity_bias": -math.inf,
    **dict.fromkeys(MODEL_FIELDS, 0.0),
}
SCALES = ("link_mass_scale", "link_inertia_scale", "joint_armature_scale")  # must stay > 0


def randomization_preset(name: str, key: str = "robustness_randomization") -> RandomizationCfg:
    """conf/randomization/<name>.yaml as the typed schema; an unknown name is a ConfigError naming key."""
    path = CONF_DIR / "randomization" / f"{name}.yaml"
    if not path.is_file():
        known = sorted(p.stem for p in path.parent.glob("*.yaml"))
        raise ConfigError(key, f"no randomization preset {name!r}; available: {', '.join(known)}")
    return to_typed(OmegaConf.merge(OmegaConf.structured(RandomizationCfg), OmegaConf.load(path)))


def widened(rz: RandomizationCfg, factor: float) -> RandomizationCfg:
    """Every range factor times as wide about its centre, clamped at its lowest allowed value."""
    out = {}
    for k, lowest in WIDENED.items():
        r = getattr(rz, k)
        if r is None:
            continue
        c, h = (r[0] + r[1]) / 2, factor * (r[1] - r[0]) / 2
        lo = max(c - h, lowest)
        out[k] = [max(lo, 0.05) if k in SCALES else lo, c + h]
    return dataclasses.replace(rz, name=f"{rz.name} x{factor:g}", **out)


def without_pushes(rz: RandomizationCfg) -> RandomizationCfg:
    return dataclasses.replace(rz, push_interval_s=None)


def evaluate_robustness(policy, train_cfg, cfg) -> dict:
    def grid(randomization=None, push_m_s=None) -> dict:
        rz = randomization or RandomizationCfg(name="nominal")
        return grid_from_cfg(policy, train_cfg, cfg, randomization=rz, push_m_s=push_m_s)

    rz = without_pushes(randomization_preset(cfg.robustness_randomization))
    variant = without_pushes(randomization_preset(cfg.model_variant, "model_variant"))
    runs = [("nominal", grid())]
    runs.append((f"randomized ({rz.name})", grid(rz)))
    runs.append((f"randomized ({rz.name} x{cfg.robustness_widen:g})", grid(widened(rz, cfg.robustness_widen))))
    runs += [(f"push {p:g} m/s", grid(push_m_s=p)) for p in cfg.push_velocities_m_s]
    runs.append((f"model variant ({variant.name})", grid(variant)))
    rows = [{"row": name, **r["summary"], "commands": r["rows"]} for name, r in runs]
    return {
        "scenario": "robustness",
        "rows": rows,
        "summary": {
            r["row"]: {k: r[k] for k in ("lin_vel_error_m_s", "yaw_rate_error_rad_s", "fall_rate")} for r in rows
        },
        "settings": {
            "robustness_randomization": cfg.robustness_randomization,
            "robustness_widen": cfg.robustness_widen,
            "model_variant": cfg.model_variant,
            "push_velocities_m_s": list(cfg.push_velocities_m_s),
        },
    }


def format_table(result) -> str:
    lines = [
        "scenario: robustness (velocity grid on flat ground; pushes: one per robot, random direction and time,"
        " falls within 3 s of it)",
        "| physics | lin err (m/s) | yaw err (rad/s) | lin / yaw err, every robot until its end | falls "
        "| falls after the push | envs |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in result["rows"]:
        push = f"{100 * r['push_fall_rate']:.1f} %" if "push_fall_rate" in r else "-"
        lines.append(
            f"| {r['row']} | {r['lin_vel_error_m_s']:.3f} | {r['yaw_rate_error_rad_s']:.3f} | "
            f"{r['lin_vel_error_all_m_s']:.3f} / {r['yaw_rate_error_all_rad_s']:.3f} | "
            f"{100 * r['fall_rate']:.1f} % | {push} | {r['envs']} |"
        )
    return "\n".join(lines)
