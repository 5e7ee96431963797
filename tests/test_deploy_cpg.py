"""The IK actions outside the training env (deploy/actions.py): for the same actions the runner's joint targets
and leg phases are the env's (terms/actions/cpg.py, task_space.py), and with the shipped hexapod_directions the
runner's observations, actions and trajectory follow the env's over the first steps of a closed loop."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
import torch

from locomotion.deploy.policy import OnnxPolicy
from locomotion.deploy.runner import Sim2Sim


def _shipped_env(num_envs: int):
    from locomotion import api, pretrained

    if "hexapod_directions" not in pretrained.names():
        pytest.skip("pretrained/hexapod_directions is not in this checkout")
    policy, cfg = api.load_policy(pretrained.checkpoint("hexapod_directions"))
    cfg.num_envs, cfg.seed = num_envs, 0
    from locomotion.env import LocomotionEnv

    return LocomotionEnv(cfg), policy, OnnxPolicy(pretrained.exported_policy("hexapod_directions"))


class _MetaOnly:
    """A policy as the runner sees it, for a metadata made here (no ONNX model behind it)."""

    def __init__(self, meta):
        self.meta, self.obs_dim, self.action_dim = meta, meta["observation"]["dim"], meta["action"]["dim"]

    def start(self, n):
        pass

    def reset(self, ids):
        pass


def _compare_targets(env, sim, steps: int = 12):
    g = torch.Generator().manual_seed(5)
    clip = float(sim.meta["action"]["clip"])
    for t in range(steps):
        a = 1.5 * torch.randn(env.num_envs, env.num_actions, generator=g)  # some past the clip
        if t == 6:  # robot 0 starts over: its phases and IK warm start back to the homing pose
            env.action_term.reset(torch.tensor([0]))
            sim.actuation.reset(0)
        env.action_term.process(a)
        want = env.action_term.targets().numpy()
        got = sim.actuation.targets(np.clip(a.numpy().astype(float), -clip, clip))
        if sim.actuation.phase is not None:
            np.testing.assert_allclose(sim.actuation.phase, env.action_term.phase.numpy(), atol=1e-5)
        np.testing.assert_allclose(got, want, atol=2e-4, err_msg=f"step {t}")


def test_the_shipped_cpg_policys_targets_and_phases_are_the_envs_for_the_same_actions():
    env, _, onnx = _shipped_env(3)
    assert onnx.meta["action"]["kind"] == "cpg" and onnx.meta["action"]["clip"] == env.action_term.clip
    _compare_targets(env, Sim2Sim(onnx, 3))


@pytest.mark.parametrize(
    ("overrides", "kind", "dim"),
    [
        (["+experiment=hexapod_seed003", "task.actions.kind=cpg_joint", "task.actions.max_frequency_offset_hz=0.8",
          "task.actions.joint_residual_scale_rad=0.2"], "cpg_joint", 6 + 18),
        (["task.actions.kind=task_space_ik"], "task_space_ik", 12),  # Go1: foot boxes from its kinematics
    ],
    ids=["cpg_joint_hexapod", "task_space_ik_go1"],
)
def test_the_other_ik_kinds_give_the_envs_targets(overrides, kind, dim):
    from locomotion.env import LocomotionEnv
    from locomotion.learn.io.export import policy_metadata
    from locomotion.schemas import make_train_cfg

    env = LocomotionEnv(make_train_cfg(["num_envs=2", "randomization=none", *overrides]))
    meta = policy_metadata(env, {})
    assert meta["action"]["kind"] == kind and meta["action"]["dim"] == dim
    _compare_targets(env, Sim2Sim(_MetaOnly(meta), 2))  # type: ignore[arg-type]


def test_hexapod_directions_closed_loop_follows_the_training_env():
    """Same start, same bits: the runner's observation (cpg_phase and the bits among them) and the policy's
    actions track the env's step by step, and the base ends where the env's does."""
    env, policy, onnx = _shipped_env(1)
    env.set_observation_noise(False)
    env.command.set_directions(torch.tensor([0]), torch.tensor([0.0]))
    sim = Sim2Sim(onnx, 1)
    d = sim.datas[0]
    d.qpos[:], d.qvel[:] = env.sim.qpos[0].numpy(), env.sim.qvel[0].numpy()
    mujoco.mj_forward(sim.model, d)
    sim.frame_yaw[:] = env.command.frame_yaw_rad.numpy()
    sim.direction[:] = 0
    from tensordict import TensorDict

    obs = TensorDict(env.obs_manager.compute(env), batch_size=[1])  # the bits set above, seen from the first step
    for t in range(25):
        x = sim.observe(np.zeros((1, 3)))  # what sim.step observes next (this policy keeps no histories)
        np.testing.assert_allclose(x, obs["policy"].numpy(), atol=1e-4, err_msg=f"observation, step {t}")
        with torch.no_grad():
            a = policy(obs)
        np.testing.assert_allclose(onnx(x), a.numpy(), atol=1e-4, err_msg=f"action, step {t}")
        obs, *_ = env.step(a)
        sim.step(np.zeros((1, 3)))
    np.testing.assert_allclose(sim.state["base_pos_w"][0], env.state.base_pos_w[0].numpy(), atol=1e-5)
