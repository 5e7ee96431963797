"""A payload on the base (seed 004 section 6.2): the combined body's inertial properties, their effect on the
simulated robot, and the noisy estimate the policy can observe."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from locomotion.terms.randomization import combine_payload


def test_the_combined_body_follows_the_parallel_axis_theorem():
    mass, com = np.array([10.0]), np.zeros((1, 3))
    total, c, w, q = combine_payload(mass, com, np.diag([0.1, 0.2, 0.3]), m_p=np.array([5.0]),
                                     r_p=np.array([[0.3, 0.0, 0.0]]), inertia_p=np.array([[0.01, 0.02, 0.03]]))
    assert total[0] == 15.0
    np.testing.assert_allclose(c[0], [0.1, 0.0, 0.0])
    # about the new CoM: x unchanged (+ the payload's own), y and z gain 10 * 0.1^2 + 5 * 0.2^2 = 0.3
    np.testing.assert_allclose(np.sort(w[0]), np.sort([0.11, 0.52, 0.63]), atol=1e-12)
    r = np.zeros(9)
    import mujoco

    mujoco.mju_quat2Mat(r, q[0])
    r = r.reshape(3, 3)
    np.testing.assert_allclose(r @ np.diag(w[0]) @ r.T, np.diag([0.11, 0.52, 0.63]), atol=1e-12)  # same tensor


def _env(payload, extra=()):
    from locomotion.env import LocomotionEnv
    from locomotion.schemas import make_train_cfg

    over = ["num_envs=2", "sim.num_threads=1", "randomization=none", *extra]
    if payload is not None:
        over += [f"randomization.payload_mass_kg=[{payload},{payload}]", "randomization.payload_x_m=[0.05,0.05]",
                 "randomization.payload_y_m=[0.0,0.0]"]
    return LocomotionEnv(make_train_cfg(over))


def test_a_payload_adds_its_mass_to_the_simulated_robot_and_it_sags_under_it():
    bare, loaded = _env(None), _env(5.0)
    base = bare.info.base_body_id
    m0, m1 = bare.sim.batch.get_model(0), loaded.sim.batch.get_model(1)
    assert m1.body_subtreemass[base] == pytest.approx(m0.body_subtreemass[base] + 5.0)
    # the trunk's CoM moves towards the payload at (0.05, 0, 0.06): by m_p / (m + m_p) of the way
    frac = 5.0 / (m0.body_mass[base] + 5.0)
    np.testing.assert_allclose(m1.body_ipos[base], m0.body_ipos[base] + frac * (np.array([0.05, 0, 0.06]) - m0.body_ipos[base]),
                               atol=1e-9)
    for env in (bare, loaded):
        for _ in range(50):  # 1 s of zero action: the homing pose held by the PD
            env.step(torch.zeros(2, 12))
    sag = bare.state.base_pos_w[:, 2].mean() - loaded.state.base_pos_w[:, 2].mean()
    assert 0.003 < sag < 0.05, sag  # PD joints give under 5 kg more


def test_the_payload_estimate_is_the_truth_within_its_noise_and_fixed_within_an_episode():
    env = _env(5.0, ["+task.observations.policy.terms.payload_estimate.params.noise_fraction=0.3"])
    s = env.obs_manager.term_slices("policy")["payload_estimate"]
    assert env.randomization is not None
    true = env.randomization.payload[:, :4]
    est = env.get_observations()["policy"][:, s]
    assert torch.all((est / true - 1).abs() <= 0.3 + 1e-6) and not torch.allclose(est, true)
    obs, *_ = env.step(torch.zeros(2, 12))
    torch.testing.assert_close(obs["policy"][:, s], est)  # same error next step
    clean = _env(5.0, ["+task.observations.policy.terms.payload_estimate.params.noise_fraction=0.0"])
    s = clean.obs_manager.term_slices("policy")["payload_estimate"]
    assert clean.randomization is not None
    torch.testing.assert_close(clean.get_observations()["policy"][:, s], clean.randomization.payload[:, :4])


def test_evaluate_puts_its_payload_on_every_robot_of_a_scenario_row():
    from locomotion.envcfg import to_typed
    from locomotion.eval.scenarios import _make_env
    from locomotion.schemas import make_train_cfg

    train_cfg = to_typed(make_train_cfg(["randomization=teacher"]))
    plain = _make_env(train_cfg, 2, None, duration_s=1.0, seed=0, threads=1)
    loaded = _make_env(train_cfg, 2, None, duration_s=1.0, seed=0, threads=1, payload_mass_kg=2.5,
                       randomization=train_cfg.randomization)
    base = plain.info.base_body_id
    m0 = plain.sim.batch.get_model(0).body_subtreemass[base]
    assert plain.randomization is None  # the nominal pass: nothing drawn
    assert loaded.randomization is not None and torch.allclose(loaded.randomization.payload[:, 0], torch.full((2,), 2.5))
    for i in range(2):  # the training pass keeps its own added mass (-1..2 kg) beside the 2.5 kg
        added = float(loaded.randomization.params[i, 2])
        assert loaded.sim.batch.get_model(i).body_subtreemass[base] == pytest.approx(m0 + added + 2.5)
