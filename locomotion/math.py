"""Batched rotation helpers. Quaternions are MuJoCo order (w, x, y, z)."""

import torch


def quat_rotate_inverse(q_wxyz: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    """Rotate world-frame vectors v (N, 3) into the frame of q (N, 4): R(q)^T v."""
    w, xyz = q_wxyz[:, :1], q_wxyz[:, 1:]
    t = 2.0 * torch.linalg.cross(xyz, v, dim=-1)
    return v - w * t + torch.linalg.cross(xyz, t, dim=-1)


def yaw_from_quat(q_wxyz: torch.Tensor) -> torch.Tensor:
    w, x, y, z = q_wxyz.unbind(-1)
    return torch.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def roll_pitch_from_quat(q_wxyz: torch.Tensor) -> torch.Tensor:
    """(N, 2) roll and pitch (rad), ZYX Euler convention."""
    w, x, y, z = q_wxyz.unbind(-1)
    roll = torch.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    pitch = torch.asin(torch.clamp(2.0 * (w * y - z * x), -1.0, 1.0))
    return torch.stack([roll, pitch], dim=-1)


def quat_from_yaw(yaw: torch.Tensor) -> torch.Tensor:
    half = 0.5 * yaw
    zeros = torch.zeros_like(yaw)
    return torch.stack([torch.cos(half), zeros, zeros, torch.sin(half)], dim=-1)


def wrap_to_pi(angle: torch.Tensor) -> torch.Tensor:
    return torch.remainder(angle + torch.pi, 2 * torch.pi) - torch.pi


def yaw_in_frame(q_wxyz: torch.Tensor, frame_yaw_rad: torch.Tensor) -> torch.Tensor:
    """The yaw of q against a frame turned frame_yaw_rad about z, in [-pi, pi) (rad)."""
    return wrap_to_pi(yaw_from_quat(q_wxyz) - frame_yaw_rad)


def uniform(lo_hi, shape, gen: torch.Generator) -> torch.Tensor:
    """Samples uniform in [lo, hi] (lo_hi a pair) of the given shape (an int or a tuple), from gen."""
    lo, hi = float(lo_hi[0]), float(lo_hi[1])
    return lo + (hi - lo) * torch.rand(shape, generator=gen)
