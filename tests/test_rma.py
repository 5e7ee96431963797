"""RMA (learn/distill/rma.py, learn/distill/adapt.py): the phase-1 actor reads the env parameters through its encoder, phase 2
fits phi to the frozen encoder's z without touching the policy, phi runs every k steps while acting, and the
exports (TorchScript, ONNX, the deploy runner's state) act as the checkpoint does."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from tensordict import TensorDict

TINY = ["num_envs=8", "max_time_min=null", "torch_threads=1"]


@pytest.fixture(scope="module")
def phase1(tmp_path_factory):
    from locomotion.learn.ppo.ppo import train
    from locomotion.schemas import make_train_cfg

    run = tmp_path_factory.mktemp("rma") / "phase1"
    cfg = make_train_cfg(
        ["+experiment=rma_flat", *TINY, "algo.num_steps_per_env=4", "max_iterations=1", "sim.num_threads=1"]
    )
    train(cfg, run)
    return run / "model_0.pt"


def _adapt_cfg(teacher, *extra):
    from locomotion.schemas import compose

    return compose(
        "adapt", [f"teacher={teacher}", *TINY, "num_threads=1", "algo.num_steps_per_env=8", "max_iterations=6", *extra]
    )


@pytest.fixture(scope="module")
def phase2(phase1, tmp_path_factory):
    from locomotion.learn.distill.adapt import adapt, validate_adapt

    cfg = _adapt_cfg(phase1, "adaptation.every_k_steps=3", "save_interval=3")
    validate_adapt(cfg)
    run = tmp_path_factory.mktemp("rma") / "phase2"
    run.mkdir()
    adapt(cfg, run)
    return run


def test_the_phase1_actor_acts_on_the_encoding_of_the_env_parameters(phase1):
    from locomotion.learn.io.policy import load_checkpoint

    policy, _ = load_checkpoint(phase1)
    obs = TensorDict({"policy": torch.randn(4, policy.obs_dim), "env_params": torch.rand(4, 8) * 2}, batch_size=[4])
    base = policy(obs)
    other = obs.clone()
    other["env_params"] = obs["env_params"] + 1.0
    assert not torch.allclose(policy(other), base)  # mu reaches the action ...
    assert torch.allclose(policy(other), policy.act_on_z(obs, policy.encode(other)))  # ... only through z = e(mu)


def test_phase2_fits_phi_to_z_and_leaves_the_policy_as_phase1_trained_it(phase1, phase2):
    import csv

    ckpt1 = torch.load(phase1, weights_only=False)
    ckpt2 = torch.load(phase2 / "model_5.pt", weights_only=False)
    actor, student = ckpt1["actor_state_dict"], ckpt2["student_state_dict"]
    policy_keys = [k for k in student if not k.startswith(("latent_net.", "latent_normalizer."))]
    assert policy_keys and all(torch.equal(student[k], actor[k]) for k in policy_keys)
    rows = list(csv.DictReader(open(phase2 / "metrics.csv")))
    latent = [float(r["latent"]) for r in rows]
    assert len(latent) == 6 and latent[-1] < 0.5 * latent[0], latent


def test_phi_runs_every_k_steps_and_at_the_first_step_of_an_episode():
    from locomotion.learn.distill.rma import AdaptedActor

    obs = TensorDict({"policy": torch.randn(3, 5), "adaptation": torch.randn(3, 7)}, batch_size=[3])
    groups = {"student": ["policy", "adaptation"]}
    model = AdaptedActor(obs, groups, "student", 2, every_k_steps=3, latent_dim=4, hidden_dims=[8])
    estimates = []
    for t in range(7):
        obs["adaptation"] = torch.randn(3, 7)
        model(obs)
        estimates.append(model.z_held.clone())  # pyright: ignore[reportOptionalMemberAccess]
        if t == 3:
            model.reset(torch.tensor([False, True, False]))
    changed = [not torch.equal(estimates[t], estimates[t - 1]) for t in range(1, 7)]
    assert changed == [False, False, True, True, False, True]  # steps 3 (k) and 6 (2k); env 1 again at 4
    assert torch.equal(estimates[4][[0, 2]], estimates[3][[0, 2]]) and not torch.equal(estimates[4][1], estimates[3][1])


def test_the_rma_export_and_the_deploy_runner_act_as_the_checkpoint_over_steps(phase2):
    from locomotion.deploy.policy import OnnxPolicy
    from locomotion.learn.io.policy import load_checkpoint

    policy, _ = load_checkpoint(phase2 / "model_5.pt")
    policy.reset()
    script = torch.jit.load(str(phase2 / "exported" / "policy.pt"))
    onnx = OnnxPolicy(phase2 / "exported" / "policy.onnx")
    assert onnx.meta["policy"]["kind"] == "rma" and onnx.meta["policy"]["state"][1]["initial"] == 3.0
    onnx.start(2)
    z, age = torch.zeros(2, 8), torch.full((2, 1), 3.0)
    gen = torch.Generator().manual_seed(0)
    dims = [policy.obs_dim, policy.latent_input_dim]
    for _ in range(5):
        obs = TensorDict(
            {"policy": torch.randn(2, dims[0], generator=gen), "adaptation": torch.randn(2, dims[1], generator=gen)},
            batch_size=[2],
        )
        flat = torch.cat([obs["policy"], obs["adaptation"]], 1)
        with torch.no_grad():
            expect = policy(obs)
            actions, z, age = script(flat, z, age)
        np.testing.assert_allclose(actions.numpy(), expect.numpy(), atol=1e-5)
        np.testing.assert_allclose(onnx(flat.numpy()), expect.numpy(), atol=1e-4)


def test_rma_settings_are_refused_in_one_line(phase1, tiny_run):
    from locomotion.errors import ConfigError
    from locomotion.learn.distill.adapt import validate_adapt
    from locomotion.learn.ppo.ppo import validate_train
    from locomotion.schemas import make_train_cfg

    with pytest.raises(ConfigError, match=r"^teacher: .* without algo\.env_encoder"):
        validate_adapt(_adapt_cfg(tiny_run / "model_0.pt"))
    with pytest.raises(ConfigError, match=r"^algo\.env_encoder\.group: 'mu' must be an observation group"):
        validate_train(make_train_cfg(["+experiment=rma_flat", "algo.env_encoder.group=mu"]))
    with pytest.raises(ConfigError, match=r"^algo\.symmetry\.enabled: not with algo\.env_encoder"):
        validate_train(make_train_cfg(["+experiment=rma_flat", "algo.symmetry.enabled=true"]))
    with pytest.raises(ConfigError, match=r"^adaptation\.every_k_steps"):
        validate_adapt(_adapt_cfg(phase1, "adaptation.every_k_steps=0"))


def test_the_dynamics_scenario_holds_one_parameter_per_row_and_refuses_bad_rows(phase1):
    from locomotion.errors import ConfigError
    from locomotion.eval import evaluate_checkpoint
    from locomotion.eval.config import parse_dynamics_row as parse_row
    from locomotion.eval.dynamics import row_randomization
    from locomotion.eval.envs import eval_env
    from locomotion.learn.io.policy import run_config
    from locomotion.terms.exteroception import randomized_params

    env = eval_env(
        run_config(phase1), num_envs=3, duration_s=1.0, seed=0, threads=1,
        randomization=row_randomization("motor_strength=0.6"),
    )
    mu = randomized_params(env)
    assert torch.allclose(mu[:, 1], torch.full((3,), 0.6)) and torch.allclose(mu[:, 2], torch.zeros(3))
    limits = env.sim.expand("actuator_forcerange")
    nominal = env.model.actuator_forcerange[env.info.actuator_ids]
    assert np.allclose(limits[:, env.info.actuator_ids], 0.6 * nominal[None])  # the torque limits, scaled
    for bad in ("mass=3", "friction", "friction=x", "friction=-1"):
        with pytest.raises(ConfigError, match=r"^dynamics: "):
            parse_row(bad)
    result = evaluate_checkpoint(
        phase1, scenario="dynamics", dynamics=["nominal", "friction=0.1"], envs_per_command=1,
        episode_length_s=2.0, num_threads=1, output_json="/dev/null",
    )
    assert [r["row"] for r in result["rows"]] == ["nominal", "friction=0.1"]


def test_model_params_read_the_latency_and_joint_friction_each_world_was_given(phase1):
    """rma_wide's mu beyond randomized_params: the dynamics rows that hold latency and joint friction reach the
    model (and the actuator), and model_params reads them back; a latency that is not a whole number is refused."""
    from locomotion.errors import ConfigError
    from locomotion.eval.config import parse_dynamics_row as parse_row
    from locomotion.eval.dynamics import row_randomization
    from locomotion.eval.envs import eval_env
    from locomotion.learn.io.policy import run_config
    from locomotion.terms.exteroception import model_params

    cfg = run_config(phase1)
    nominal = model_params(eval_env(cfg, num_envs=2, duration_s=1.0, seed=0, threads=1))
    assert torch.allclose(nominal, torch.tensor([[0.0, 0.1, 0.0]] * 2))  # go1.xml: friction loss 0.1, damping 0
    env = eval_env(
        cfg, num_envs=2, duration_s=1.0, seed=0, threads=1, randomization=row_randomization("action_latency_steps=3")
    )
    physics_dt_s = env.step_dt / env.decimation
    assert torch.allclose(model_params(env)[:, 0], torch.full((2,), 3 * physics_dt_s))
    env = eval_env(
        cfg,
        num_envs=2,
        duration_s=1.0,
        seed=0,
        threads=1,
        randomization=row_randomization("joint_friction_loss_Nm=0.4"),
    )
    dofs = list(env.info.qvel_adr)
    assert np.allclose(env.sim.expand("dof_frictionloss")[:, dofs], 0.4)
    assert torch.allclose(model_params(env)[:, 1], torch.full((2,), 0.4))
    with pytest.raises(ConfigError, match=r"^dynamics: .*whole number"):
        parse_row("action_latency_steps=1.5")


def test_the_widened_rma_presets_give_phase1_its_mu_and_the_baseline_none():
    from locomotion.learn.ppo.ppo import validate_train
    from locomotion.schemas import make_train_cfg

    phase1 = make_train_cfg(["+experiment=rma_wide"])
    validate_train(phase1)
    assert list(phase1.task.observations.env_params.terms) == ["randomized_params", "payload_params", "model_params"]
    assert phase1.randomization.payload_mass_kg == [0.0, 8.0] and phase1.randomization.action_latency_steps == [0, 4]
    baseline = make_train_cfg(["+experiment=rma_wide_baseline"])
    validate_train(baseline)
    assert "env_params" not in baseline.task.observations and not baseline.algo.get("env_encoder")
    assert baseline.randomization == phase1.randomization and baseline.max_iterations == phase1.max_iterations


def test_a_blind_dagger_student_learns_from_the_phase1_teacher_through_its_encoder(phase1, tmp_path):
    from locomotion.learn.distill.distill import build, distill, validate_distill
    from locomotion.learn.io.policy import load_checkpoint
    from locomotion.learn.ppo.ppo import checkpoint_train_cfg
    from locomotion.envcfg import to_typed
    from locomotion.errors import ConfigError
    from locomotion.schemas import compose
    from omegaconf import open_dict

    args = [f"teacher={phase1}", "student_obs=proprio", "num_envs=8", "num_threads=1", "torch_threads=1",
            "algo.num_steps_per_env=8", "algo.num_learning_epochs=1", "algo.gradient_length=4", "max_time_min=null",
            "max_iterations=2", "save_interval=1", "export=false"]
    cfg = compose("distill", args)
    validate_distill(cfg)
    bad = cfg.copy()
    with open_dict(bad):
        bad.observations["env_params"] = cfg.observations.reconstruction
    with pytest.raises(ConfigError, match=r"^observations\.env_params: comes from the teacher's run"):
        validate_distill(bad)
    run = tmp_path / "student"
    run.mkdir()
    distill(cfg, run)
    rows = (run / "metrics.csv").read_text().splitlines()
    assert len(rows) == 3 and "privileged" in rows[0]

    # the teacher acting in distillation is phase 1's policy with its encoder: the same actions from the same obs
    policy, _ = load_checkpoint(phase1)
    env, runner = build(to_typed(cfg), to_typed(checkpoint_train_cfg(str(phase1), "teacher")))
    runner.load(str(phase1), load_cfg={"teacher": True, "iteration": False})
    obs = env.get_observations()
    assert "env_params" in obs.keys() and obs["policy"].shape[1] > obs["teacher"].shape[1]  # + the history
    expect = policy(TensorDict({"policy": obs["teacher"], "env_params": obs["env_params"]}, batch_size=[8]))
    with torch.no_grad():
        got = runner.alg.teacher(obs)
    torch.testing.assert_close(got, expect)


def test_the_rma_policy_evaluates_over_several_dynamics_rows(phase2):
    from locomotion.eval import evaluate_checkpoint

    result = evaluate_checkpoint(
        phase2 / "model_5.pt", scenario="dynamics", dynamics=["nominal", "friction=0.1"], envs_per_command=1,
        episode_length_s=1.0, num_threads=1, output_json="/dev/null",
    )  # the policy's held z is reset between rows (it was made in inference mode)
    assert [r["row"] for r in result["rows"]] == ["nominal", "friction=0.1"]
