"""Seed 004's student and export: the DAgger student of an encoder teacher (+experiment=teacher_seed004,
`distill student_obs=seed004`) learns the teacher's actions on its own states, and the encoder actor exports
as `encoders_mlp` (learn/io/export_encoders.py) with the torch actor's actions; deploy/ loads that export
(deploy/policy_schema.json) and refuses, in one line, the privileged terms only the training env can build."""

import json
from pathlib import Path

import numpy as np
import onnxruntime as ort
import pytest
import torch
from tensordict import TensorDict

from locomotion.env import LocomotionEnv
from locomotion.envcfg import to_plain_dict, to_typed
from locomotion.errors import ConfigError
from locomotion.learn.io.export import export_policy, policy_metadata
from locomotion.learn.ppo.encoders import EncodersActor
from locomotion.learn.ppo.ppo import rsl_rl_cfg
from locomotion.schemas import make_train_cfg

GROUP_DIMS = {"policy": 136, "privileged": 41, "heights": 208}  # Tables 4.1-4.3
PRIVILEGED = ["foot_contact", "foot_contact_forces", "foot_normals", "ground_friction", "leg_contact", "foot_air_time"]
TINY_STUDENT = ["student.rnn_hidden_dim=32", "student.hidden_dims=[32]", "student.decoder_hidden_dims=[32]"]
FAST = ["num_threads=1", "torch_threads=1", "algo.num_steps_per_env=8", "algo.gradient_length=4"]


def random_obs(batch: int, generator: torch.Generator) -> TensorDict:
    """Observations of every group the teacher's actor reads, off zero mean and unit scale."""
    groups = {g: 3.0 * torch.randn(batch, d, generator=generator) + 1.0 for g, d in GROUP_DIMS.items()}
    return TensorDict(groups, batch_size=[batch])


def flat(obs: TensorDict, meta: dict) -> np.ndarray:
    """The exported input: each group's columns in policy.json's order."""
    order = list(dict.fromkeys(t["group"] for t in meta["observation"]["terms"]))
    return torch.cat([obs[g] for g in order], dim=1).numpy()


def onnx_actions(path, x: np.ndarray) -> np.ndarray:
    return np.asarray(ort.InferenceSession(str(path)).run(["actions"], {"obs": x})[0])


def test_the_exported_encoder_actor_gives_the_torch_actors_actions(tmp_path):
    cfg = make_train_cfg(["+experiment=teacher_seed004", "num_envs=2", "sim.num_threads=1", "terrain=flat"])
    typed = to_typed(cfg)
    env = LocomotionEnv(typed)
    rl = rsl_rl_cfg(typed)
    gen = torch.Generator().manual_seed(0)
    actor = EncodersActor(
        random_obs(2, gen), rl["obs_groups"], "actor", 16, **{k: v for k, v in rl["actor"].items() if k != "class_name"}
    )
    actor.train()
    for _ in range(3):  # normalizers away from identity, so a misplaced column shows
        actor.update_normalization(random_obs(256, gen))
    actor.eval()
    paths = export_policy(actor, tmp_path, policy_metadata(env, to_plain_dict(cfg), model=actor))
    meta = json.loads(Path(paths["json"]).read_text())
    assert meta["policy"] == {"kind": "encoders_mlp", "inputs": ["obs"], "outputs": ["actions"], "state": []}
    assert meta["observation"]["dim"] == sum(GROUP_DIMS.values()) and meta["action"]["dim"] == 16
    assert list(dict.fromkeys(t["group"] for t in meta["observation"]["terms"])) == list(GROUP_DIMS)
    obs = random_obs(64, gen)
    with torch.no_grad():
        expected = actor(obs).numpy()
    actions = onnx_actions(paths["onnx"], flat(obs, meta))
    np.testing.assert_allclose(actions, expected, rtol=0, atol=1e-5)
    scripted = torch.jit.load(paths["pt"])(torch.from_numpy(flat(obs, meta)))
    np.testing.assert_allclose(scripted.detach().numpy(), expected, rtol=0, atol=1e-5)
    moved = obs.clone()
    moved["privileged"] = moved["privileged"] + 1.0  # the exported policy reads the privileged columns
    assert not np.allclose(onnx_actions(paths["onnx"], flat(moved, meta)), actions, atol=1e-3)


@pytest.fixture(scope="module")
def teacher(tmp_path_factory):
    """A seed-004 teacher trained (in this process) for one tiny iteration on flat ground, exported at its end."""
    from locomotion.learn.ppo.ppo import train

    run = tmp_path_factory.mktemp("teacher004") / "run"
    cfg = make_train_cfg(["+experiment=teacher_seed004", "terrain=flat", "num_envs=4", "algo.num_steps_per_env=4",
                          "algo.ppo.num_learning_epochs=1", "algo.ppo.num_mini_batches=1", "max_iterations=1",
                          "max_time_min=null", "sim.num_threads=1", "torch_threads=1"])  # fmt: skip
    train(cfg, run)
    torch.set_num_threads(1)
    return run


def test_a_trained_encoder_teachers_export_follows_the_schema_and_acts_as_its_checkpoint(teacher):
    from locomotion.deploy.policy import OnnxPolicy
    from locomotion.learn.io.policy import load_checkpoint

    meta = json.loads((teacher / "exported/policy.json").read_text())
    assert meta["policy"]["kind"] == "encoders_mlp" and meta["action"]["kind"] == "cpg_joint"
    deployed = OnnxPolicy(teacher / "exported/policy.onnx")  # the format /2 reader: schema, names, widths
    deployed.start(32)
    policy, _ = load_checkpoint(teacher / "model_0.pt")
    obs = random_obs(32, torch.Generator().manual_seed(1))
    with torch.inference_mode():
        expected = policy(obs).numpy()
    np.testing.assert_allclose(deployed(flat(obs, meta)), expected, rtol=0, atol=1e-5)


def test_sim2sim_refuses_the_teachers_privileged_terms_in_one_line(teacher):
    from locomotion.deploy.observations import ObservationBuilder

    meta = json.loads((teacher / "exported/policy.json").read_text())
    assert [t["func"] for t in meta["observation"]["terms"] if t["group"] == "privileged"] == PRIVILEGED
    with pytest.raises(ConfigError) as e:
        ObservationBuilder(meta, 1, heights=None)  # refused before it reads the heights
    assert str(e.value) == (
        f"policy: observation term(s) {', '.join(PRIVILEGED)} cannot be built outside the training env; "
        f"this runner builds: {', '.join(ObservationBuilder.SUPPORTED)}"
    )
    assert "\n" not in str(e.value)


def distill_cfg(teacher, *extra: str):
    return make_train_cfg(
        [f"teacher={teacher / 'model_0.pt'}", "student_obs=seed004", *FAST, *TINY_STUDENT, *extra],
        config_name="distill",
    )


def test_the_student_learns_the_teachers_actions_on_its_own_states(teacher):
    from rsl_rl.algorithms import Distillation

    from locomotion.learn.distill.distill import build, validate_distill
    from locomotion.learn.ppo.ppo import checkpoint_train_cfg

    ckpt = str(teacher / "model_0.pt")
    torch.manual_seed(0)
    cfg = distill_cfg(teacher, "num_envs=8", "algo.num_learning_epochs=2", "algo.use_mixed_precision=false")
    validate_distill(cfg)
    env, runner = build(to_typed(cfg), to_typed(checkpoint_train_cfg(ckpt, "teacher")))
    runner.checkpoint_key = "teacher"
    runner.load(ckpt, load_cfg={"teacher": True, "iteration": False})
    runner.learn(1)
    st, alg = runner.alg.storage, runner.alg
    assert isinstance(alg, Distillation)
    assert env.num_actions == 16 and st.observations["policy"].shape[-1] == 136 + 208
    assert st.observations["reconstruction"].shape[-1] == 41 + 208
    with torch.no_grad():  # the labels: the teacher's actions on the states the student visited
        for t in range(8):
            torch.testing.assert_close(alg.teacher(st.observations[t]), st.privileged_actions[t])
    assert not torch.allclose(st.actions, st.privileged_actions)  # the student acted (beta 0), not the teacher
    losses = [alg.update() for _ in range(5)]  # the same batch again: the update learns it
    # behavior: the student's actions against the teacher's on those states; the decoders' losses fall too
    assert losses[-1]["behavior"] < 0.5 * losses[0]["behavior"], losses
    assert all(losses[-1][k] < losses[0][k] for k in ("behavior", "privileged", "heights")), losses


def test_distill_trains_exports_and_evaluates_the_student_of_an_encoder_teacher(teacher, tmp_path):
    from locomotion.deploy.policy import OnnxPolicy
    from locomotion.eval import evaluate_checkpoint
    from locomotion.learn.distill.distill import distill, validate_distill

    run = tmp_path / "student"
    cfg = distill_cfg(teacher, "num_envs=4", "algo.num_learning_epochs=1", "max_time_min=null", "max_iterations=2",
                      "save_interval=1")
    validate_distill(cfg)
    run.mkdir()
    distill(cfg, run)
    torch.set_num_threads(1)
    assert [r.split(",")[0] for r in (run / "metrics.csv").read_text().splitlines()[1:]] == ["1", "2"]
    ck = torch.load(run / "model_1.pt", weights_only=False)
    assert any(k.startswith("encoders.privileged") for k in ck["teacher_state_dict"])
    assert any("rnn" in k for k in ck["student_state_dict"])
    meta = json.loads((run / "exported/student.json").read_text())
    assert meta["policy"]["kind"] == "gru" and meta["action"] == {**meta["action"], "kind": "cpg_joint", "dim": 16}
    assert {t["group"] for t in meta["observation"]["terms"]} == {"policy"} and meta["observation"]["dim"] == 344
    assert "cpg_phase" in {t["name"] for t in meta["observation"]["terms"]}
    OnnxPolicy(run / "exported/student.onnx")  # the student reads no privileged term: deploy loads it

    result = evaluate_checkpoint(run / "model_1.pt", envs_per_command=1, episode_length_s=0.4, settle_s=0.1,
                                 num_threads=1, output_json=str(tmp_path / "eval.json"))  # fmt: skip
    rows = json.loads((tmp_path / "eval.json").read_text())["rows"]
    assert rows and len(rows) == len(result["rows"]) and all(0.0 <= r["fall_rate"] <= 1.0 for r in rows)
