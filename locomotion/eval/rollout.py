"""One scenario rollout and what it measured per robot (`Outcome`), and the table row of several rollouts
(one per terrain layout): the pieces every terrain scenario of scenarios.py shares.

An episode that ends before its goal, for any reason, is a failure counted by its cause: a fall (a
termination), a time-out (e.g. `out_of_terrain`) or a simulation fault. After its first end a robot is not
followed further: the env restarts it at a tile origin, which on a stairs tile is the top platform.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from locomotion import math as lm
from locomotion.learn.io.policy import reset_policy
from locomotion.learn.io.replay import reset_done_envs

HEADING_GAIN = 1.0  # commanded yaw rate (rad/s) per rad of heading error
RUNNING, FALL, TIME_OUT, FAULT = 0, 1, 2, 3
CAUSES = {FALL: "fall", TIME_OUT: "time_out", FAULT: "fault"}


@dataclass
class Outcome:
    """Per robot, (N,) each."""

    end_cause: torch.Tensor  # RUNNING (never ended within the rollout), FALL, TIME_OUT or FAULT: the first end
    t_goal_s: torch.Tensor  # when the goal was first met before any end (nan: not met)
    progress_m: torch.Tensor  # distance covered along the commanded heading, up to the first end
    lin_err_m_s: torch.Tensor  # mean |v_xy - command| after the settle time, while walking towards the goal
    has_err: torch.Tensor  # whether lin_err_m_s has any sample

    @property
    def reached(self) -> torch.Tensor:
        return ~torch.isnan(self.t_goal_s)

    def ended_before_goal(self, cause: int) -> torch.Tensor:
        return (self.end_cause == cause) & ~self.reached


def rollout(env, policy, yaw_target, *, speed_m_s, duration_s, settle_s=1.0, goal=None, on_step=None, until_goal=True):
    """Walk forward at speed_m_s while a heading controller holds yaw_target. goal(env) -> (N,) bool marks
    success; until_goal: the tracking error stops at the goal (stairs: the climb is what is measured)."""
    n = env.num_envs
    end_cause = torch.full((n,), RUNNING)
    t_goal = torch.full((n,), math.nan)
    err_sum, err_count = torch.zeros(n), torch.zeros(n)
    start_xy = env.state.base_pos_w[:, :2].clone()
    heading = torch.stack([torch.cos(yaw_target), torch.sin(yaw_target)], 1)
    progress = torch.zeros(n)
    lo, hi = env.cfg.task.commands.ang_vel_z
    cmd = torch.zeros(n, 3)
    cmd[:, 0] = speed_m_s
    obs = env.get_observations()
    reset_policy(policy)
    with torch.inference_mode():
        for k in range(int(round(duration_s / env.step_dt))):
            yaw = lm.yaw_from_quat(env.state.base_quat_w)
            cmd[:, 2] = torch.clamp(HEADING_GAIN * lm.wrap_to_pi(yaw_target - yaw), lo, hi)
            env.command.set(cmd)
            if on_step is not None:
                on_step(env, k)
            obs, _, done, extras = env.step(policy(obs))
            reset_done_envs(policy, done)
            running = end_cause == RUNNING
            cause = torch.where(extras["terminated"], FALL, torch.where(env.faulted, FAULT, TIME_OUT))
            end_cause = torch.where(done & running, cause, end_cause)
            alive = running & ~done  # an env that ended this step shows its restarted state: not read
            progress = torch.where(alive, ((env.state.base_pos_w[:, :2] - start_xy) * heading).sum(1), progress)
            if goal is not None:
                t_goal[goal(env) & alive & torch.isnan(t_goal)] = (k + 1) * env.step_dt
            if (k + 1) * env.step_dt > settle_s:
                walking = alive & (torch.isnan(t_goal) if until_goal else True)
                err = torch.linalg.norm(env.state.base_lin_vel_b[:, :2] - cmd[:, :2], dim=1)
                err_sum += err * walking
                err_count += walking.float()
    return Outcome(end_cause, t_goal, progress, err_sum / err_count.clamp(min=1), err_count > 0)


def _cat(outcomes: list[Outcome], name: str) -> torch.Tensor:
    return torch.cat([getattr(o, name) for o in outcomes])


def row(name: str, outcomes: list[Outcome], *, extra: dict | None = None) -> dict:
    """A table row over rollouts (one per layout): success = goal met before any end; the spread is across
    layouts. The fall rate counts every fall of the rollout, after the goal too (a robot that climbs the stairs
    and falls off the far side fell); `fall_before_goal_rate` only those before it. `walking_rate`: robots
    that neither met the goal nor ended by the rollout's time limit."""
    per_layout = [o.reached.float().mean().item() for o in outcomes]
    cause, reached = _cat(outcomes, "end_cause"), _cat(outcomes, "t_goal_s")
    fell = cause == FALL
    err, has = _cat(outcomes, "lin_err_m_s"), _cat(outcomes, "has_err")
    t = reached[~torch.isnan(reached)]
    mean = sum(per_layout) / len(per_layout)
    spread = math.sqrt(sum((s - mean) ** 2 for s in per_layout) / (len(per_layout) - 1)) if len(per_layout) > 1 else 0.0
    return {
        "row": name,
        "success_rate": mean,
        "success_rate_std_across_layouts": spread,
        "success_rate_per_layout": per_layout,
        "fall_rate": fell.float().mean().item(),
        "fall_before_goal_rate": (fell & torch.isnan(reached)).float().mean().item(),
        "walking_rate": ((cause == RUNNING) & torch.isnan(reached)).float().mean().item(),
        "ended_before_goal": {
            c: int(sum(o.ended_before_goal(i).sum().item() for o in outcomes)) for i, c in CAUSES.items()
        },
        "progress_m": _cat(outcomes, "progress_m").mean().item(),
        "lin_vel_error_m_s": err[has].mean().item() if has.any() else math.nan,
        "time_to_goal_s": t.mean().item() if len(t) else math.nan,
        "envs": len(cause),
        "layouts": len(outcomes),
        **(extra or {}),
    }
