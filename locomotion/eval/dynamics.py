"""`evaluate scenario=dynamics`: the velocity grid on flat ground under fixed physics, one row per setting
`<parameter>=<value>` (or `nominal`): that parameter of terms/randomization.py held at the value for every
robot, the others nominal, no pushes. Rows at the training range's ends and outside it show what a policy
adapts to (RMA, issue #25); a policy that reads the env parameters (RMA's phase 1) reads these values.
"""

from __future__ import annotations

import dataclasses

from locomotion.eval.velocity_grid import grid_from_cfg
from locomotion.eval.config import parse_dynamics_row
from locomotion.terms.randomization import RandomizationCfg


def row_randomization(text: str) -> RandomizationCfg | None:
    parsed = parse_dynamics_row(text)
    if parsed is None:
        return None
    name, v = parsed
    value = int(v) if name == "action_latency_steps" else v
    return dataclasses.replace(RandomizationCfg(name=text), **{name: [value, value]})


def evaluate_dynamics(policy, train_cfg, cfg) -> dict:
    rows = []
    for text in cfg.dynamics:
        r = grid_from_cfg(policy, train_cfg, cfg, randomization=row_randomization(text) or RandomizationCfg())
        rows.append({"row": text, **r["summary"], "commands": r["rows"]})
    summary = {
        k: sum(r[k] for r in rows) / len(rows) for k in ("lin_vel_error_m_s", "yaw_rate_error_rad_s", "fall_rate")
    }
    return {"scenario": "dynamics", "rows": rows, "summary": summary}


def format_table(result) -> str:
    lines = [
        "scenario: dynamics (velocity grid on flat ground, one parameter held per row, the others nominal)",
        "| physics | lin err (m/s) | yaw err (rad/s) | falls | envs |",
        "|---|---|---|---|---|",
    ]
    for r in result["rows"]:
        lines.append(
            f"| {r['row']} | {r['lin_vel_error_m_s']:.3f} | {r['yaw_rate_error_rad_s']:.3f} | "
            f"{100 * r['fall_rate']:.1f} % | {r['envs']} |"
        )
    return "\n".join(lines)
