"""`sim2sim`: an exported ONNX policy in plain MuJoCo, judged like `evaluate` judges it in the training env.

  sim2sim policy=outputs/<run>/exported/policy.onnx                 # the velocity grid, a table
  sim2sim pretrained=go1_flat timestep_s=0.002 cone=elliptic        # other physics, same 50 Hz control
  sim2sim pretrained=teacher_rough scenario=stairs_up               # 12 cm stairs, ray-cast heights
  sim2sim policy=... mjcf=vendor/go1.xml joint_map='{FR_hip_joint: FR_hip}'   # another model of the robot
  sim2sim pretrained=go1_flat scenario=robustness                   # nominal, pushes, another Go1 model
  sim2sim pretrained=go1_flat joint_damping_Nms_rad=1.0 joint_friction_loss_Nm=0.3   # the grid, other joints
  sim2sim pretrained=aliengo_goal                                   # a goal policy: its goals (scenario=goal)
  sim2sim pretrained=hexapod_directions                             # direction bits: scenario=directions

Scenarios: velocity_grid (evaluate's grid: lin/yaw tracking errors of the robots that never fell, falls),
stairs_up and stairs_down (evaluate's stairs: spawn, heading controller, success = over the top platform /
back on the ground within the time limit, before any fall); goal and directions (a goal or direction-bits
policy's own task, deploy/tasks.py; without scenario= a policy runs its own task).
"""

from __future__ import annotations

import json
import logging

from pathlib import Path


from locomotion.deploy.policy import OnnxPolicy
from locomotion.deploy.robustness import robustness
from locomotion.deploy import tasks
from locomotion.deploy.scenarios import VARIANT_KEYS, Sim2SimCfg, scenario_sim, stairs, validate, velocity_grid
from locomotion.errors import ConfigError

log = logging.getLogger("sim2sim")


def _num(value: float, spec: str) -> str:
    """A table cell, "-" where there is no value (every robot of the row fell: no tracking error), as evaluate."""
    return "-" if value != value else format(value, spec)


def format_table(result: dict, scenario: str) -> str:
    if scenario == "robustness":
        lines = [
            "| physics | lin err (m/s) | yaw err (rad/s) | falls | falls after the push | robots |",
            "|---|---|---|---|---|---|",
        ]
        for r in result["rows"]:
            push = f"{100 * r['push_fall_rate']:.1f} %" if "push_fall_rate" in r else "-"
            lines.append(
                f"| {r['row']} | {_num(r['lin_vel_error_m_s'], '.3f')} | {_num(r['yaw_rate_error_rad_s'], '.3f')} | "
                f"{100 * r['fall_rate']:.1f} % | {push} | {r['robots']} |"
            )
    elif scenario == "velocity_grid":
        lines = ["| command | lin err (m/s) | yaw err (rad/s) | falls |", "|---|---|---|---|"]
        for r in result["rows"]:
            lines.append(
                f"| {r['command']} | {_num(r['lin_vel_error_m_s'], '.3f')} | {_num(r['yaw_rate_error_rad_s'], '.3f')} | "
                f"{100 * r['fall_rate']:.1f} % |"
            )
        s = result["summary"]
        lines.append(
            f"| **summary** | {_num(s['lin_vel_error_m_s'], '.3f')} | {_num(s['yaw_rate_error_rad_s'], '.3f')} | "
            f"{100 * s['fall_rate']:.1f} % |"
        )
    elif scenario == "directions":
        lines = ["| direction | success | falls | progress (m) | heading drift (deg) |", "|---|---|---|---|---|"]
        for r in result["rows"]:
            lines.append(
                f"| {r['direction']} | {100 * r['success_rate']:.1f} % | {100 * r['fall_rate']:.1f} % | "
                f"{r['progress_m']:.2f} | {r['heading_drift_deg']:.1f} |"
            )
    else:
        time = "mean" if scenario == "goal" else "median"
        lines = [f"| row | success | falls | {time} time to goal (s) | robots |", "|---|---|---|---|---|"]
        for r in result["rows"]:
            lines.append(
                f"| {r['row']} | {100 * r['success_rate']:.1f} % | {100 * r['fall_rate']:.1f} % | "
                f"{_num(r['time_to_goal_s'], '.2f')} | {r['robots']} |"
            )
    p = result["physics"]
    lines.append(
        f"\nphysics: dt {p['timestep_s'] * 1000:g} ms x {p['decimation']}, {p['cone']} cones, "
        f"{p['integrator']}, {p['solver_iterations']}/{p['ls_iterations']} iterations, "
        f"friction {p['ground_friction'][0]:g}"
    )
    return "\n".join(lines)


PHYSICS_KEYS = ("timestep_s", "decimation", "solver_iterations", "ls_iterations", "cone", "integrator", "friction")


def physics_tag(cfg: Sim2SimCfg) -> str:
    """The physics a run changed from the policy's own, for its file name (each variant its own file):
    `_timestep_s=0.002_cone=elliptic`; "" for the training physics."""
    parts = []
    for k in (*PHYSICS_KEYS, "mjcf", *VARIANT_KEYS):
        v = getattr(cfg, k)
        if v is not None:
            v = Path(v).stem if k == "mjcf" else "-".join(f"{x:g}" for x in v) if isinstance(v, list) else v
            parts.append(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}")
    return "".join(f"_{p}" for p in parts)


def policy_path(cfg: Sim2SimCfg) -> Path:
    if cfg.pretrained:
        from locomotion.pretrained import exported_policy

        return exported_policy(cfg.pretrained)
    if not cfg.policy:
        raise ConfigError("policy", "give policy=<exported .onnx> or pretrained=<name>")
    p = Path(cfg.policy)
    if p.is_dir():
        found = sorted(p.glob("exported/*.onnx")) or sorted(p.glob("*.onnx"))
        if not found:
            raise ConfigError("policy", f"{p} holds no .onnx (nor exported/*.onnx)")
        return found[0]
    return p


def check_names(cfg: Sim2SimCfg) -> None:
    """evaluate's names: robots_per_command read as envs_per_command (with a note), and an episode_length_s
    that stairs_up would ignore refused."""
    if cfg.robots_per_command is not None:  # the old name, kept for the commands written with it
        log.warning(f"robots_per_command is deprecated: envs_per_command={cfg.robots_per_command} (evaluate's name)")
        cfg.envs_per_command, cfg.robots_per_command = cfg.robots_per_command, None
    if (
        cfg.scenario == "stairs_up"
        and cfg.stairs_time_limit_s is None
        and cfg.episode_length_s != Sim2SimCfg.episode_length_s
    ):
        raise ConfigError(
            "episode_length_s",
            f"stairs_up climbs for stairs_time_limit_s (null: 10 s), not episode_length_s: "
            f"give stairs_time_limit_s={cfg.episode_length_s:g} instead",
        )


def run(cfg: Sim2SimCfg) -> dict:
    check_names(cfg)
    validate(cfg)
    path = policy_path(cfg)
    policy = OnnxPolicy(path, threads=cfg.threads)
    cfg.scenario = tasks.scenario_for(policy.meta, cfg.scenario)
    if cfg.scenario in ("goal", "directions"):
        result = getattr(tasks, cfg.scenario)(policy, cfg, lambda n: scenario_sim(policy, n, cfg))
    elif cfg.scenario == "velocity_grid":
        result = velocity_grid(policy, cfg)
    elif cfg.scenario == "robustness":
        result = robustness(policy, cfg)
    else:
        result = stairs(policy, cfg, up=cfg.scenario == "stairs_up")
    here = Path.cwd()  # the policy as the user would name it here, not this machine's absolute path
    result["policy"] = str(path.relative_to(here) if path.is_absolute() and path.is_relative_to(here) else path)
    log.info(format_table(result, cfg.scenario))
    from locomotion.pretrained import output_dir

    out = (
        Path(cfg.output_json)
        if cfg.output_json
        else output_dir(path) / f"sim2sim_{cfg.scenario}{physics_tag(cfg)}.json"
    )
    out.write_text(json.dumps(result, indent=2))
    log.info(f"wrote {out}")
    return result


def main() -> None:
    from locomotion.deploy.cli import run_cli

    run_cli(Sim2SimCfg, run)


if __name__ == "__main__":
    main()
