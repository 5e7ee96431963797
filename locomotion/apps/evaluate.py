"""`evaluate`: a checkpoint on a fixed grid of commands, training noise off, 20 s episodes.

    evaluate checkpoint=outputs/<run>/model_199.pt [envs_per_command=32]
    evaluate checkpoint=... scenario=stairs_up step_heights_m=[0.12]   # terrain scenarios: scenarios.py

Prints a table (tracking errors, fall rate, |torque|, cost of transport, per-foot air-time
fraction) and writes it as JSON beside the checkpoint.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import torch
from hydra.core.config_store import ConfigStore
from omegaconf import OmegaConf

from locomotion.apps._cli import run
from locomotion.config import EvaluateCfg, validate_evaluate
from locomotion.sensors.height_noise import set_height_noise_scale

ConfigStore.instance().store(name="evaluate_schema", node=EvaluateCfg)

# (name, vx m/s, vy m/s, yaw rate rad/s)
VELOCITY_GRID = [
    ("stand", 0.0, 0.0, 0.0),
    ("forward_0.5", 0.5, 0.0, 0.0),
    ("forward_1.0", 1.0, 0.0, 0.0),
    ("backward_0.5", -0.5, 0.0, 0.0),
    ("backward_1.0", -1.0, 0.0, 0.0),
    ("left_0.5", 0.0, 0.5, 0.0),
    ("right_0.5", 0.0, -0.5, 0.0),
    ("turn_left_1.0", 0.0, 0.0, 1.0),
    ("turn_right_1.0", 0.0, 0.0, -1.0),
    ("arc_0.5_0.5", 0.5, 0.0, 0.5),
]


def _fmt(x: float) -> str:
    t = f"{abs(x):.2f}".rstrip("0")
    return t + "0" if t.endswith(".") else t


def velocity_grid(train_cfg, lin_scale: float | None = None) -> list:
    """VELOCITY_GRID with its speeds scaled into the trained command range: lin_scale (None: the largest
    trained |vx| over the grid's 1 m/s, at most 1, so a small robot trained to 0.3 m/s is asked 0.15 and 0.3);
    yaw rates likewise by the trained |yaw rate| over 1 rad/s. Go1's default recipe gets the grid as written."""
    c = train_cfg.task.commands
    if lin_scale is None:
        lin_scale = min(1.0, max(abs(float(v)) for v in c.lin_vel_x))
    yaw_scale = min(1.0, max(abs(float(v)) for v in c.ang_vel_z))
    grid = []
    for name, vx, vy, wz in VELOCITY_GRID:
        vx, vy, wz = vx * lin_scale, vy * lin_scale, wz * yaw_scale
        words = [w for w in name.split("_") if not w[0].isdigit()]
        values = [v for v in (vx, vy, wz) if v != 0.0]
        grid.append(("_".join(words + [_fmt(v) for v in values]), vx, vy, wz))
    return grid


def load_policy(checkpoint: str | Path, env, train_cfg):
    """The deterministic policy of a `train` (teacher) or `distill` (student) checkpoint. A recurrent
    student keeps its hidden state between calls; `policy.reset()` clears it."""
    from locomotion.learn.runner import Runner, rsl_rl_cfg
    ckpt = torch.load(str(checkpoint), map_location="cpu", weights_only=False)
    if "student_state_dict" in ckpt:
        from locomotion.apps.distill import rsl_rl_distill_cfg
        from locomotion.config import DistillCfg, TrainCfg
        infos = ckpt["infos"]
        dcfg = OmegaConf.merge(OmegaConf.structured(DistillCfg), infos["distill"])
        teacher_cfg = OmegaConf.merge(OmegaConf.structured(TrainCfg), infos["teacher_config"])
        runner = Runner(env, rsl_rl_distill_cfg(dcfg, teacher_cfg, env), log_dir=None)
        runner.load(str(checkpoint), load_cfg={"student": True, "teacher": True, "iteration": False})
    else:
        runner = Runner(env, rsl_rl_cfg(train_cfg), log_dir=None)
        runner.load(str(checkpoint), load_cfg={"actor": True, "critic": False, "optimizer": False,
                                               "iteration": False})
    return runner.get_inference_policy()


def reset_policy(policy) -> None:
    if hasattr(policy, "reset"):
        policy.reset()


def run_config(checkpoint: str | Path):
    """The resolved training config of a checkpoint: stored inside it, else its run dir's config.yaml."""
    from locomotion.config import TrainCfg
    ckpt = torch.load(str(checkpoint), map_location="cpu", weights_only=False)
    stored = (ckpt.get("infos") or {}).get("config")
    cfg = OmegaConf.create(stored) if stored else OmegaConf.load(Path(checkpoint).parent / "config.yaml")
    return OmegaConf.merge(OmegaConf.structured(TrainCfg), cfg)


def load_checkpoint(checkpoint: str | Path):
    """(policy, train_cfg) of a checkpoint: its training config, and its policy loaded on a one-env probe."""
    from locomotion.env import LocomotionEnv
    train_cfg = run_config(checkpoint)
    probe_cfg = train_cfg.copy()
    probe_cfg.num_envs = 1
    return load_policy(checkpoint, LocomotionEnv(probe_cfg), train_cfg), train_cfg


def evaluate_velocity_grid(policy, train_cfg, envs_per_command=32, episode_length_s=20.0, settle_s=1.0,
                           num_threads=0, seed=1, commands=VELOCITY_GRID, height_noise_scale=1.0):
    from locomotion.env import LocomotionEnv
    cfg = train_cfg.copy()
    m = envs_per_command
    cfg.num_envs = m * len(commands)
    cfg.seed = seed
    cfg.sim.num_threads = num_threads
    cfg.task.episode_length_s = episode_length_s + 1.0  # no time-out inside the window
    cfg.task.commands.heading_command = False
    env = LocomotionEnv(cfg)
    env.set_observation_noise(False)
    set_height_noise_scale(env, height_noise_scale)  # a student's scan noise (no-op for a teacher)
    cmd = torch.tensor([c[1:] for c in commands], dtype=torch.float32).repeat_interleave(m, 0)
    env.command.set(cmd)
    obs = env.get_observations()
    reset_policy(policy)
    steps, settle = int(round(episode_length_s / env.step_dt)), int(round(settle_s / env.step_dt))
    n = env.num_envs
    fell = torch.zeros(n, dtype=torch.bool)
    lin_err, yaw_err, speed, power, torque = (torch.zeros(n) for _ in range(5))
    air = torch.zeros(n, env.info.num_legs)
    count = 0
    with torch.inference_mode():
        for t in range(steps):
            obs, _, done, extras = env.step(policy(obs))
            fell |= done & ~extras["time_outs"]
            env.command.set(cmd)  # resets resample commands; keep the grid fixed
            if t < settle:
                continue
            s = env.state
            ok = ~fell  # an env that falls later is masked out again at the end
            lin_err += torch.linalg.norm(s.base_lin_vel_b[:, :2] - cmd[:, :2], dim=1) * ok
            yaw_err += (s.base_ang_vel_b[:, 2] - cmd[:, 2]).abs() * ok
            speed += torch.linalg.norm(s.base_lin_vel_b[:, :2], dim=1) * ok
            power += (s.joint_torque * s.joint_vel).abs().sum(1) * ok
            torque += s.joint_torque.abs().mean(1) * ok
            air += (~s.foot_contact).float() * ok[:, None]
            count += 1
    rows = []
    weight = env.info.total_mass_kg * 9.81
    survived = ~fell  # metrics: only envs that never fell, numerator and denominator alike
    for acc in (lin_err, yaw_err, speed, power, torque):
        acc *= survived
    air *= survived[:, None]
    for i, (name, vx, vy, wz) in enumerate(commands):
        sl = slice(i * m, (i + 1) * m)
        ok = ~fell[sl]
        k = int(ok.sum()) * count  # metrics average over the envs that never fell
        nan = float("nan")
        v = speed[sl].sum().item() / k if k else nan
        rows.append({
            "command": name, "vx": vx, "vy": vy, "yaw_rate": wz,
            "lin_vel_error_m_s": lin_err[sl].sum().item() / k if k else nan,
            "yaw_rate_error_rad_s": yaw_err[sl].sum().item() / k if k else nan,
            "fall_rate": fell[sl].float().mean().item(),
            "mean_abs_torque_Nm": torque[sl].sum().item() / k if k else nan,
            "cost_of_transport": (power[sl].sum().item() / k) / (weight * v) if k and v > 0.05 else nan,
            "air_time_fraction": (air[sl].sum(0) / k).tolist() if k else [nan] * env.info.num_legs,
        })
    moving = [r for r in rows if abs(r["vx"]) <= 1.0 and (r["vx"], r["vy"]) != (0.0, 0.0)]
    summary = {  # NaN if every env of some command fell: then the fall rate is the story
        "lin_vel_error_m_s": float(np.mean([r["lin_vel_error_m_s"] for r in moving])),
        "yaw_rate_error_rad_s": float(np.mean([r["yaw_rate_error_rad_s"] for r in rows])),
        "fall_rate": float(fell.float().mean().item()),
        "envs": n, "episode_length_s": episode_length_s,
    }
    return {"rows": rows, "summary": summary}


def format_table(result) -> str:
    head = "| command | lin err (m/s) | yaw err (rad/s) | falls | mean abs torque (N m) | CoT | air-time fraction per foot |"
    lines = [head, "|---|---|---|---|---|---|---|"]
    for r in result["rows"]:
        air = " ".join(f"{a:.2f}" for a in r["air_time_fraction"])
        cot = "-" if math.isnan(r["cost_of_transport"]) else f"{r['cost_of_transport']:.2f}"
        lines.append(f"| {r['command']} | {r['lin_vel_error_m_s']:.3f} | {r['yaw_rate_error_rad_s']:.3f} | "
                     f"{100 * r['fall_rate']:.1f} % | {r['mean_abs_torque_Nm']:.2f} | {cot} | {air} |")
    s = result["summary"]
    lines.append(f"| **summary** | {s['lin_vel_error_m_s']:.3f} | {s['yaw_rate_error_rad_s']:.3f} | "
                 f"{100 * s['fall_rate']:.1f} % | | | |")
    return "\n".join(lines)


def evaluate_checkpoint(checkpoint, envs_per_command=32, episode_length_s=20.0, settle_s=1.0, num_threads=0,
                        seed=1, output_json=None, scenario="velocity_grid", scenario_cfg=None) -> dict:
    """scenario_cfg: an EvaluateCfg with the terrain scenarios' rows (default: the schema's defaults)."""
    from locomotion.apps import scenarios
    from locomotion.config import EvaluateCfg
    policy, train_cfg = load_checkpoint(checkpoint)
    if scenario == "velocity_grid":
        scale = None if scenario_cfg is None else scenario_cfg.get("command_scale")
        noise = 1.0 if scenario_cfg is None else scenario_cfg.get("height_noise_scale", 1.0)
        result = evaluate_velocity_grid(policy, train_cfg, envs_per_command, episode_length_s, settle_s,
                                        num_threads, seed, commands=velocity_grid(train_cfg, scale),
                                        height_noise_scale=noise)
        table = format_table(result)
    else:
        sc = OmegaConf.merge(OmegaConf.structured(EvaluateCfg(checkpoint=str(checkpoint))), scenario_cfg or {})
        sc.envs_per_command, sc.episode_length_s, sc.num_threads, sc.seed = (
            envs_per_command, episode_length_s, num_threads, seed)
        result = scenarios.evaluate_scenario(policy, train_cfg, scenario, sc)
        table = scenarios.format_table(result)
    result["checkpoint"] = str(checkpoint)
    print(table, flush=True)
    out = Path(output_json or Path(checkpoint).parent / f"eval_{scenario}.json")
    out.write_text(json.dumps(result, indent=2))
    print(f"wrote {out}", flush=True)
    return result


def evaluate(cfg) -> dict:
    torch.set_num_threads(int(cfg.torch_threads))
    return evaluate_checkpoint(cfg.checkpoint, cfg.envs_per_command, cfg.episode_length_s, cfg.settle_s,
                               cfg.num_threads, cfg.seed, cfg.output_json, cfg.scenario, scenario_cfg=cfg)


def main():
    run("evaluate", evaluate, validate_evaluate)


if __name__ == "__main__":
    main()
