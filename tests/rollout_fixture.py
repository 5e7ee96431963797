"""A fixed-seed rollout that must survive refactors (tests/test_behaviour_fixture.py says to what precision).

Two configs: the rough teacher (teacher randomization, star scan, pushes, a small curriculum grid) and the
flat default. Random actions, 1 s (teacher) and 2 s (flat) episodes: falls, time-outs and resets all
happen inside 200 steps.
`python tests/rollout_fixture.py` rewrites tests/fixtures/rollout_*.npz from the current code (only when
a change of behaviour is intended, or a pin moved: docs/reliability.md "Moving a pin"); each file records
the versions of the libraries the rollout depends on (VERSIONED). tests/test_behaviour_fixture.py compares
against them.
"""
from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path

import numpy as np
import torch

FIXTURE_DIR = Path(__file__).resolve().parent / "fixtures"
STEPS = 200
CASES = {
    "teacher": ["+experiment=teacher_rough", "num_envs=6", "terrain.num_rows=3", "terrain.num_cols=5",
                "task.episode_length_s=1.0", "randomization.push_interval_s=0.5", "sim.num_threads=1"],
    # the flat default as the fixture was recorded (before docs/benchmarks.md section 26's 100 Hz and sidesteps
    # and section 42's randomization):
    # the fixture guards the code's behaviour; a changed default is not a changed behaviour
    "flat": ["num_envs=6", "task.episode_length_s=2.0", "sim.num_threads=1", "sim=200hz",
             "task.commands.sidestep_fraction=0", "randomization=none"],
}


# The libraries whose release changes a rollout: mujoco (4.0.1, 4.1.0 and 4.2.0 give three teacher
# trajectories, measured 2026-12-24) and torch (its float32 kernels feed the actions and resets); numpy 2.3.5
# and 2.4.6 gave bit-identical rollouts (the same day), it is recorded because it computes the terrain.
VERSIONED = ("mujoco", "torch", "numpy")


def fixture_path(case: str) -> Path:
    return FIXTURE_DIR / f"rollout_{case}.npz"


def installed_versions() -> np.ndarray:
    """["mujoco==4.2.0", ...], as stored in a fixture's `versions` entry."""
    from importlib.metadata import version

    return np.array([f"{name}=={version(name).split('+')[0]}" for name in VERSIONED])


def _digest(t: torch.Tensor) -> str:
    return hashlib.sha256(t.detach().cpu().contiguous().numpy().tobytes()).hexdigest()[:16]


def record(case: str) -> dict:
    """Per-step arrays (reward, done, time-out, qpos) and per-step digests of every observation group."""
    from locomotion.env import LocomotionEnv
    from locomotion.schemas import make_train_cfg

    cfg = make_train_cfg(CASES[case])
    env = LocomotionEnv(cfg)
    gen = torch.Generator().manual_seed(123)
    obs = env.get_observations()
    out: dict[str, list] = {"reward": [], "done": [], "time_out": [], "qpos": []}
    digests = {g: [_digest(obs[g])] for g in obs.keys()}
    for _ in range(STEPS):
        action = 1.5 * torch.randn(env.num_envs, env.num_actions, generator=gen)
        obs, rew, done, extras = env.step(action)
        out["reward"].append(rew.numpy().copy())
        out["done"].append(done.numpy().copy())
        out["time_out"].append(extras["time_outs"].numpy().copy())
        out["qpos"].append(env.sim.qpos.numpy().copy())
        for g in digests:
            digests[g].append(_digest(obs[g]))
    arrays = {k: np.stack(v) for k, v in out.items()}
    arrays.update({f"obs_{g}": np.array(d) for g, d in digests.items()})
    arrays["versions"] = installed_versions()
    return arrays


def main() -> None:
    sys.path[0] = str(Path(__file__).resolve().parents[1])  # not tests/: tests/terrains would shadow terrains
    os.environ.setdefault("MUJOCO_GL", "egl")
    torch.set_num_threads(1)
    FIXTURE_DIR.mkdir(exist_ok=True)
    for case in (sys.argv[1:] or list(CASES)):
        arrays = record(case)
        np.savez_compressed(fixture_path(case), **arrays)
        d = arrays["done"]
        print(f"{case}: {int(d.sum())} episode ends ({int(arrays['time_out'].sum())} time-outs) in {STEPS} steps")


if __name__ == "__main__":
    main()
