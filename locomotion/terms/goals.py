"""Goal reaching (seed 002): a goal on the ground a few metres from the robot, in the world frame.

A goal is drawn when an episode starts, at a distance in `distance_m` and a bearing in `bearing_rad` from the
robot's position and heading (taken at the first update of the episode). It is reached when the base is within
`reach_radius_m` of it (horizontally); then a new goal is drawn from where the robot stands, or, with
`end_on_reach`, the `goal_reached` termination ends the episode (a time-out: nothing bad happened).

The goal also writes the velocity command (task.commands' vel): `speed_m_s` towards the goal in the base frame
(slower within `slow_radius_m`) and a yaw rate turning the base towards it, so the velocity-tracking terms can
shape a goal policy, and the curriculum and logs read a command as for any task.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import torch

from locomotion import math as lm
from locomotion.errors import ConfigError, check_positive, check_range


@dataclass
class GoalCfg:
    distance_m: list[float] = field(default_factory=lambda: [1.5, 5.0])  # from the robot, at the episode start
    bearing_rad: list[float] = field(default_factory=lambda: [-math.pi, math.pi])  # from its heading
    reach_radius_m: float = 0.3
    end_on_reach: bool = False  # True: the goal_reached termination ends the episode; False: a new goal
    speed_m_s: float = 0.8  # the velocity command towards the goal
    slow_radius_m: float = 0.5  # within this, the command slows linearly to 0 at the goal
    yaw_gain: float = 1.0  # yaw-rate command per rad of bearing error
    max_yaw_rate_rad_s: float = 1.0


def validate(g: GoalCfg | None, key: str = "task.goal") -> None:
    if g is None:
        return
    check_range(f"{key}.distance_m", g.distance_m, lo_bound=0.0)
    check_range(f"{key}.bearing_rad", g.bearing_rad, lo_bound=-math.pi - 1e-6, hi_bound=math.pi + 1e-6)
    for k in ("reach_radius_m", "speed_m_s", "slow_radius_m", "max_yaw_rate_rad_s"):
        check_positive(f"{key}.{k}", getattr(g, k))
    check_positive(f"{key}.yaw_gain", g.yaw_gain, allow_zero=True)
    if g.distance_m[0] <= g.reach_radius_m:
        raise ConfigError(
            f"{key}.distance_m",
            f"the nearest goal ({g.distance_m[0]} m) must lie outside reach_radius_m ({g.reach_radius_m})",
        )


# what tells a policy where its goal is: the goal itself, or the velocity command the goal writes (a velocity
# policy, e.g. the rough teacher, fine-tuned on goals: +task.goal={} init_from=<its checkpoint>)
GOAL_OBSERVATIONS = ("goal_position_b", "goal_distance", "velocity_command")


def check_observed(goal: GoalCfg | None, groups: dict, key: str = "task.observations.policy.terms") -> None:
    """A goal task whose policy does not observe the goal cannot be learned: refused before it trains."""
    if goal is None or "policy" not in groups:
        return
    funcs = {(t.func or name) for name, t in groups["policy"].terms.items()}
    if not funcs & set(GOAL_OBSERVATIONS):
        raise ConfigError(key, f"task.goal is set but the policy observes none of {', '.join(GOAL_OBSERVATIONS)}")


class GoalCommand:
    """Per env: the goal (world xy), whether it was reached this step, and goals reached this episode."""

    def __init__(self, cfg: GoalCfg, num_envs: int, gen: torch.Generator):
        self.cfg, self.gen = cfg, gen
        self.goal_w = torch.zeros(num_envs, 2)
        self.reached = torch.zeros(num_envs, dtype=torch.bool)  # this step
        self.reached_count = torch.zeros(num_envs, dtype=torch.long)  # this episode
        self.first_reach_s = torch.full((num_envs,), math.nan)
        self.time_s = torch.zeros(num_envs)
        self._new = torch.ones(num_envs, dtype=torch.bool)  # draw a goal at the next update

    def start(self, ids: torch.Tensor) -> None:
        self._new[ids] = True
        self.reached[ids] = False
        self.reached_count[ids] = 0
        self.first_reach_s[ids] = math.nan
        self.time_s[ids] = 0.0

    def place(self, goal_w: torch.Tensor) -> None:
        """Fix every env's goal (evaluation, play): no draw at the next update."""
        self.goal_w[:] = goal_w
        self._new[:] = False

    def _draw(self, ids: torch.Tensor, pos_w: torch.Tensor, yaw: torch.Tensor) -> None:
        n, c = len(ids), self.cfg
        r = lm.uniform(c.distance_m, n, self.gen)
        b = yaw[ids] + lm.uniform(c.bearing_rad, n, self.gen)
        self.goal_w[ids] = pos_w[ids, :2] + r[:, None] * torch.stack([torch.cos(b), torch.sin(b)], 1)
        self._new[ids] = False

    def to_goal_b(self, pos_w: torch.Tensor, quat_w: torch.Tensor) -> torch.Tensor:
        """(N, 2) the goal in the base's yaw frame (m): x ahead, y to the left."""
        d = self.goal_w - pos_w[:, :2]
        yaw = lm.yaw_from_quat(quat_w)
        c, s = torch.cos(yaw), torch.sin(yaw)
        return torch.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], 1)

    def update(self, dt: float, *, pos_w: torch.Tensor, quat_w: torch.Tensor, vel_command: torch.Tensor) -> None:
        """Draw pending goals, mark reached ones (and redraw them unless end_on_reach), write the velocity command."""
        yaw = lm.yaw_from_quat(quat_w)
        self.time_s += dt
        if self._new.any():
            self._draw(torch.nonzero(self._new).flatten(), pos_w, yaw)
        dist = torch.linalg.norm(self.goal_w - pos_w[:, :2], dim=1)
        self.reached = dist < self.cfg.reach_radius_m
        first = self.reached & (self.reached_count == 0)
        self.first_reach_s[first] = self.time_s[first]
        self.reached_count += self.reached.long()
        if self.reached.any() and not self.cfg.end_on_reach:
            self._draw(torch.nonzero(self.reached).flatten(), pos_w, yaw)
        g_b = self.to_goal_b(pos_w, quat_w)
        dist_b = torch.linalg.norm(g_b, dim=1, keepdim=True).clamp(min=1e-6)
        speed = self.cfg.speed_m_s * torch.clamp(dist_b / self.cfg.slow_radius_m, max=1.0)
        vel_command[:, :2] = speed * g_b / dist_b
        bearing = torch.atan2(g_b[:, 1], g_b[:, 0])
        m = self.cfg.max_yaw_rate_rad_s
        vel_command[:, 2] = torch.clamp(self.cfg.yaw_gain * bearing, -m, m)

    def metrics(self, ids: torch.Tensor) -> dict:
        """For the episodes ending now: the fraction that reached a goal, and goals per episode."""
        if not len(ids):
            return {}
        return {
            "Episode/goal_success": (self.reached_count[ids] > 0).float().mean().item(),
            "Episode/goals_reached": self.reached_count[ids].float().mean().item(),
        }
