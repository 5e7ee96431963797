"""sim2sim's robustness table outside the training env: nominal, pushed and model-variant velocity grids
(deploy/scenarios.py runs each grid; runner.apply_model_variant writes the variant into the plain MuJoCo model).

The model variant (any scenario, and robustness's last row): joint_damping_Nms_rad, joint_friction_loss_Nm
replace the MJCF's on the policy's joints, joint_armature_scale scales theirs; link_mass_scale /
link_inertia_scale [lo, hi] scale each robot body (the base too) by its own draw (seed), one model for all.
"""

from __future__ import annotations

import dataclasses

from locomotion.deploy.policy import OnnxPolicy
from locomotion.deploy.scenarios import VARIANT_KEYS, Sim2SimCfg, velocity_grid


ROBUSTNESS_VARIANT = {  # evaluate's conf/randomization/go1_model_variant.yaml, as sim2sim keys
    "joint_damping_Nms_rad": 1.0,
    "joint_friction_loss_Nm": 0.3,
    "joint_armature_scale": 2.0,
    "link_mass_scale": [0.85, 1.15],
    "link_inertia_scale": [0.85, 1.15],
}


def robustness(policy: OnnxPolicy, cfg: Sim2SimCfg) -> dict:
    """Rows: nominal, a push row per push_velocities_m_s, the model variant (cfg's keys where set, else
    ROBUSTNESS_VARIANT's)."""
    runs = [("nominal", velocity_grid(policy, cfg, variant=False))]
    runs += [
        (f"push {p:g} m/s", velocity_grid(policy, cfg, push_m_s=p, variant=False)) for p in cfg.push_velocities_m_s
    ]
    given = {k: getattr(cfg, k) for k in VARIANT_KEYS if getattr(cfg, k) is not None}
    variant = dataclasses.replace(cfg, **{**ROBUSTNESS_VARIANT, **given})
    runs.append(("model variant", velocity_grid(policy, variant)))
    rows = [{"row": name, **r["summary"]} for name, r in runs]
    return {"rows": rows, "physics": runs[0][1]["physics"]}
