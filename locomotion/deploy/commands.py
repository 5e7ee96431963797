"""Velocity commands a deployed policy is given: the fixed evaluation grid (shared with `evaluate`) and
the keyboard teleop of `play`. Commands are (vx m/s, vy m/s, yaw rate rad/s) in the base frame."""

from __future__ import annotations

from dataclasses import dataclass, field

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


def scaled_grid(lin_vel_x_range, ang_vel_z_range, lin_scale: float | None = None) -> list:
    """VELOCITY_GRID with its speeds scaled into the trained command range: lin_scale (None: the largest
    trained |vx| over the grid's 1 m/s, at most 1, so a small robot trained to 0.3 m/s is asked 0.15 and 0.3);
    yaw rates likewise by the trained |yaw rate| over 1 rad/s. Go1's default recipe gets the grid as written."""
    if lin_scale is None:
        lin_scale = min(1.0, max(abs(float(v)) for v in lin_vel_x_range))
    yaw_scale = min(1.0, max(abs(float(v)) for v in ang_vel_z_range))
    grid = []
    for name, vx, vy, wz in VELOCITY_GRID:
        vx, vy, wz = vx * lin_scale, vy * lin_scale, wz * yaw_scale
        words = [w for w in name.split("_") if not w[0].isdigit()]
        values = [v for v in (vx, vy, wz) if v != 0.0]
        grid.append(("_".join(words + [_fmt(v) for v in values]), vx, vy, wz))
    return grid


# key -> (command index, step); GLFW key codes (what mujoco.viewer's key_callback receives)
KEY_UP, KEY_DOWN, KEY_LEFT, KEY_RIGHT, KEY_SPACE = 265, 264, 263, 262, 32
TELEOP_KEYS = {
    KEY_UP: (0, +1),
    ord("W"): (0, +1),
    KEY_DOWN: (0, -1),
    ord("S"): (0, -1),
    KEY_LEFT: (1, +1),
    ord("A"): (1, +1),
    KEY_RIGHT: (1, -1),
    ord("D"): (1, -1),
    ord("Q"): (2, +1),
    ord("E"): (2, -1),
}
KEY_RESET, KEY_NEXT_ROBOT, KEY_GOAL = ord("R"), ord("N"), ord("G")
DIRECTION_KEYS = {ord("W"): 0, KEY_UP: 0, ord("S"): 1, KEY_DOWN: 1, ord("A"): 2, KEY_LEFT: 2, ord("D"): 3, KEY_RIGHT: 3}


@dataclass
class Teleop:
    """Key presses -> a velocity command within the trained ranges. Each arrow/WASD press steps vx or vy by
    lin_step_m_s, Q/E the yaw rate by yaw_step_rad_s; space stops; R asks for a reset, N for the next robot
    in view, G for a new goal 3 m ahead (a goal policy). For a direction-bits policy the movement keys choose
    the direction. Unknown keys are ignored."""

    lin_vel_x_m_s: tuple = (-1.0, 1.0)
    lin_vel_y_m_s: tuple = (-0.5, 0.5)
    ang_vel_z_rad_s: tuple = (-1.0, 1.0)
    lin_step_m_s: float = 0.1
    yaw_step_rad_s: float = 0.2
    command: list = field(default_factory=lambda: [0.0, 0.0, 0.0])
    reset_requested: bool = False
    next_robot_requested: bool = False
    goal_requested: bool = False
    direction: int = 0  # a direction-bits policy: W/S/A/D (or arrows) choose forward, backward, left, right
    direction_keys: bool = False  # True: the movement keys choose a direction instead of stepping velocities

    def press(self, key: int) -> None:
        k = key - 32 if ord("a") <= key <= ord("z") else key  # lower case letters as upper
        if k == KEY_RESET:
            self.reset_requested = True
        elif k == KEY_GOAL:
            self.goal_requested = True
        elif self.direction_keys and k in DIRECTION_KEYS:
            self.direction = DIRECTION_KEYS[k]
        elif k == KEY_NEXT_ROBOT:
            self.next_robot_requested = True
        elif k == KEY_SPACE:
            self.command = [0.0, 0.0, 0.0]
        else:
            if k not in TELEOP_KEYS:
                return
            i, sign = TELEOP_KEYS[k]
            step = self.yaw_step_rad_s if i == 2 else self.lin_step_m_s
            lo, hi = (self.lin_vel_x_m_s, self.lin_vel_y_m_s, self.ang_vel_z_rad_s)[i]
            self.command[i] = round(min(max(self.command[i] + sign * step, float(lo)), float(hi)), 6)

    def take_reset(self) -> bool:
        r, self.reset_requested = self.reset_requested, False
        return r

    def take_next_robot(self) -> bool:
        r, self.next_robot_requested = self.next_robot_requested, False
        return r

    def take_goal(self) -> bool:
        r, self.goal_requested = self.goal_requested, False
        return r
