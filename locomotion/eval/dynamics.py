"""`evaluate scenario=dynamics`: the velocity grid on flat ground under fixed physics, one row per setting
`<parameter>=<value>` (or `nominal`): that parameter of terms/randomization.py held at the value for every
robot, the others nominal, no pushes. Rows at the training range's ends and outside it show what a policy
adapts to (RMA, issue #25); a policy that reads the env parameters (RMA's phase 1) reads these values.
"""

from __future__ import annotations

import dataclasses

from locomotion.errors import ConfigError
from locomotion.eval import velocity_grid as vg
from locomotion.terms.randomization import RandomizationCfg

# settable per row, as [value, value] ranges of RandomizationCfg; payload_mass_kg puts a payload on the base
PARAMETERS = ("friction", "motor_strength", "added_base_mass_kg", "kp_scale", "kd_scale", "payload_mass_kg")


def parse_row(text: str, key: str = "dynamics") -> tuple[str, float] | None:
    """`nominal` -> None; `motor_strength=0.6` -> ("motor_strength", 0.6); anything else: a ConfigError."""
    if text == "nominal":
        return None
    name, eq, value = text.partition("=")
    if not eq or name not in PARAMETERS:
        raise ConfigError(
            key, f"{text!r}: expected nominal or <parameter>=<value>, parameters: {', '.join(PARAMETERS)}"
        )
    try:
        v = float(value)
    except ValueError:
        raise ConfigError(key, f"{text!r}: {value!r} is not a number") from None
    if v < 0 and name != "added_base_mass_kg":
        raise ConfigError(key, f"{text!r}: {name} must be >= 0")
    return name, v


def row_randomization(text: str) -> RandomizationCfg | None:
    parsed = parse_row(text)
    if parsed is None:
        return None
    name, v = parsed
    return dataclasses.replace(RandomizationCfg(name=text), **{name: [v, v]})


def evaluate_dynamics(policy, train_cfg, cfg) -> dict:
    rows = []
    for text in cfg.dynamics:
        r = vg.evaluate_velocity_grid(
            policy,
            train_cfg,
            envs_per_command=cfg.envs_per_command,
            episode_length_s=cfg.episode_length_s,
            settle_s=cfg.settle_s,
            num_threads=cfg.num_threads,
            seed=cfg.seed,
            commands=vg.velocity_grid(train_cfg, cfg.command_scale),
            randomization=row_randomization(text) or RandomizationCfg(),
        )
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
