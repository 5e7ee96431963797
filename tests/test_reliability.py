"""Faults, determinism and property-based checks (issue: reliability)."""
import csv
import math

import numpy as np
import pytest
import torch
from hypothesis import given, settings, strategies as st

from locomotion.env import LocomotionEnv
from locomotion.envcfg import make_env_cfg
from locomotion.schemas import make_train_cfg


def _tiny_train(tmp_path, name, overrides, inject=None, iterations=3):
    from locomotion.learn.ppo.ppo import rsl_rl_cfg
    from locomotion.learn.ppo.runner import Runner
    cfg = make_train_cfg(["num_envs=16", "algo.num_steps_per_env=8", "torch_threads=1", *overrides])
    torch.manual_seed(cfg.seed)
    env = LocomotionEnv(cfg)
    if inject is not None:
        step = env.step
        counter = {"n": 0}

        def faulty_step(a):
            counter["n"] += 1
            inject(env, counter["n"])
            return step(a)
        env.step = faulty_step
    runner = Runner(env, rsl_rl_cfg(cfg), log_dir=str(tmp_path / name))
    runner.learn_until(iterations)
    rows = list(csv.DictReader(open(tmp_path / name / "metrics.csv")))
    return env, rows


def test_training_survives_injected_instabilities(tmp_path):
    def inject(env, n):
        if n % 3 == 0:  # every third step: NaN velocities in env 1, an exploding joint in env 7
            env.sim.qvel[1, :] = float("nan")
            env.sim.qvel[7, 8] = 1e9
    env, rows = _tiny_train(tmp_path, "faults", [], inject=inject)
    assert len(rows) == 3
    for r in rows:
        for k in ("value", "surrogate", "entropy"):
            assert math.isfinite(float(r[k])), (k, r[k])
    assert sum(env.fault_counts.values()) >= 2 * 8  # 24 steps -> 8 injections, 2 envs each
    assert torch.isfinite(env.sim.qpos).all() and torch.isfinite(env.sim.qvel).all()


@pytest.mark.parametrize("key", ["sim.num_threads", "torch_threads"])
def test_same_seed_same_losses_at_1_and_2_threads(tmp_path, key):
    def run(name, n):
        torch.set_num_threads(n if key == "torch_threads" else 1)
        try:
            return _tiny_train(tmp_path, name, [f"{key}={n}"])[1]
        finally:
            torch.set_num_threads(1)
    ra, rb = run("a", 1), run("b", 2)
    assert len(ra) == len(rb) == 3
    for x, y in zip(ra, rb, strict=True):
        for k in ("value", "surrogate", "entropy", "mean_return"):
            assert x[k] == y[k], (k, x[k], y[k])


def test_different_seed_changes_the_losses(tmp_path):
    _, ra = _tiny_train(tmp_path, "s0", ["seed=0"], iterations=1)
    _, rb = _tiny_train(tmp_path, "s1", ["seed=1"], iterations=1)
    assert ra[0]["value"] != rb[0]["value"]  # the determinism test above is not vacuous


range_pair = st.tuples(st.floats(-2.0, 2.0), st.floats(0.0, 2.0)).map(lambda t: [t[0], t[0] + t[1]])


@settings(max_examples=15, deadline=None)
@given(vx=range_pair, vy=range_pair, wz=range_pair, heading=st.booleans(), standing=st.floats(0.0, 1.0))
def test_any_valid_command_range_gives_finite_in_range_commands(vx, vy, wz, heading, standing):
    cfg = make_env_cfg(num_envs=8, **{"sim.num_threads": 1, "task.commands.lin_vel_x": vx,
                                       "task.commands.lin_vel_y": vy, "task.commands.ang_vel_z": wz,
                                       "task.commands.heading_command": heading,
                                       "task.commands.standing_fraction": standing})
    env = LocomotionEnv(cfg)
    for _ in range(3):
        obs, rew, done, _ = env.step(torch.zeros(8, 12))
        assert all(torch.isfinite(v).all() for v in obs.values()) and torch.isfinite(rew).all()
    v = env.command.vel
    moving = ~env.command.standing
    assert torch.all(v[~moving] == 0)  # standing envs are commanded nothing at all
    eps = 1e-5

    def inside(x, lo_hi):
        return (x >= lo_hi[0] - eps) & (x <= lo_hi[1] + eps)

    xy_zeroed = (v[:, 0] == 0) & (v[:, 1] == 0)  # the small-command rule zeroes vx and vy together
    assert torch.all((inside(v[:, 0], vx) & inside(v[:, 1], vy) | xy_zeroed)[moving])
    assert torch.all(inside(v[moving, 2], wz))  # sampled, or steered to a heading and clamped into the range
