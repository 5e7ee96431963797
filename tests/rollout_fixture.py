"""A fixed-seed rollout whose every number must survive refactors bit for bit.

Two configs: the rough teacher (teacher randomization, star scan, pushes, a small curriculum grid) and the
flat default. Random actions, 2 s episodes: falls, time-outs and resets all happen inside 200 steps.
`python tests/rollout_fixture.py` rewrites tests/fixtures/rollout_*.npz from the current code (only when
a change of behaviour is intended; the teacher's file is this CPU kind's, see PER_CPU_KIND);
tests/test_behaviour_fixture.py compares against them.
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
                "task.episode_length_s=2.0", "randomization.push_interval_s=0.5", "sim.num_threads=1"],
    # the flat default as the fixture was recorded (before docs/benchmarks.md section 26's 100 Hz and sidesteps):
    # the fixture guards the code's behaviour; a changed default is not a changed behaviour
    "flat": ["num_envs=6", "task.episode_length_s=2.0", "sim.num_threads=1", "sim=200hz",
             "task.commands.sidestep_fraction=0"],
}


# Cases whose trajectories depend on the CPU kind: on the rough grid the contacts turn last-bit differences
# between SIMD code paths (numpy's and torch's AVX512 against AVX2 kernels) into different trajectories within a
# step (measured: 3.6e-15 in one robot's qpos, 7 mm in another's after the first step), so they keep one fixture
# per torch CPU capability. The flat case is bit-identical across the CPUs tried.
PER_CPU_KIND = {"teacher"}


def fixture_path(case: str) -> Path:
    if case in PER_CPU_KIND:
        return FIXTURE_DIR / f"rollout_{case}_{torch.backends.cpu.get_cpu_capability()}.npz"
    return FIXTURE_DIR / f"rollout_{case}.npz"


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
