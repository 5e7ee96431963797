"""The DAgger student: its height-noise model, the teacher-layout check, a smoke distillation with
resume and evaluation, and the exported recurrent student in ONNX Runtime."""
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from omegaconf import OmegaConf, open_dict

from locomotion.sensors.height_noise import HeightNoise

ROOT = Path(__file__).resolve().parents[1]
SMALL_TERRAIN = ["terrain.num_rows=2", "terrain.num_cols=4"]


def noise(**kw):
    base = dict(gaussian_std_m=0.0, foot_offset_std_m=0.0, outlier_prob=0.0, outlier_m=0.3, missing_prob=0.0)
    base.update(kw)
    return HeightNoise(2000, 4, torch.Generator().manual_seed(0), **base)


def test_gaussian_noise_has_its_standard_deviation_and_scales_with_the_curriculum():
    n = noise(gaussian_std_m=0.05)
    clean = torch.full((2000, 4 * 52), 0.1)
    assert (n.apply(clean) - clean).std().item() == pytest.approx(0.05, rel=0.02)
    n.scale = 0.5
    assert (n.apply(clean) - clean).std().item() == pytest.approx(0.025, rel=0.02)
    n.scale = 0.0
    assert torch.equal(n.apply(clean), clean)


def test_foot_offsets_are_constant_within_an_episode_and_redrawn_at_reset():
    n = noise(foot_offset_std_m=0.04)
    clean = torch.zeros(2000, 4 * 52)
    a, b = n.apply(clean).view(2000, 4, 52), n.apply(clean).view(2000, 4, 52)
    assert torch.equal(a, b)  # same offsets step to step
    assert torch.allclose(a, a[..., :1].expand_as(a))  # one offset per foot, shared by its 52 samples
    assert a[..., 0].std().item() == pytest.approx(0.04, rel=0.05)
    n.reset(torch.arange(1000))
    c = n.apply(clean).view(2000, 4, 52)
    assert not torch.equal(c[:1000], a[:1000]) and torch.equal(c[1000:], a[1000:])


def test_outliers_and_missing_samples_occur_at_their_rates():
    n = noise(outlier_prob=0.1, outlier_m=0.5)
    clean = torch.zeros(2000, 4 * 52)
    out = n.apply(clean)
    hit = out != 0
    assert hit.float().mean().item() == pytest.approx(0.1, abs=0.005)
    assert out.abs().max().item() <= 0.5 and out[hit].abs().mean().item() == pytest.approx(0.25, rel=0.05)
    n = noise(missing_prob=0.2, fill_m=-0.7)
    out = n.apply(torch.full((2000, 4 * 52), 0.1))
    assert (out == -0.7).float().mean().item() == pytest.approx(0.2, abs=0.005)
    assert torch.all((out == -0.7) | (out == 0.1))


@pytest.mark.parametrize("native", [True, False])
def test_the_student_update_is_bf16_where_the_cpu_runs_it_natively_unless_set(monkeypatch, native):
    from locomotion.learn.distill import distill
    monkeypatch.setattr(distill, "native_bf16", lambda device: native)
    assert distill.bf16_update(distill.DistillAlgoCfg()) is native  # the default: null
    assert distill.bf16_update(distill.DistillAlgoCfg(use_mixed_precision=False)) is False
    assert distill.bf16_update(distill.DistillAlgoCfg(use_mixed_precision=True)) is True


@pytest.fixture(scope="module")
def teacher(tmp_path_factory):
    run = tmp_path_factory.mktemp("teacher") / "run"
    cmd = [sys.executable, "-m", "locomotion.apps.train", "+experiment=teacher_rough", "num_envs=16",
           "algo.num_steps_per_env=8", "max_iterations=1", "max_time_min=null", "sim.num_threads=1",
           "torch_threads=1", "export=false", *SMALL_TERRAIN, f"hydra.run.dir={run}"]
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    return run / "model_0.pt"


def _distill(run_dir, teacher, *extra, timeout=300):
    cmd = [sys.executable, "-m", "locomotion.apps.distill", f"teacher={teacher}", "num_envs=16", "num_threads=1",
           "torch_threads=1", "algo.num_steps_per_env=8", "algo.num_learning_epochs=1", "algo.gradient_length=4",
           "max_time_min=null", f"hydra.run.dir={run_dir}", *extra]
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=timeout)


def test_a_teacher_group_that_differs_from_the_teachers_inputs_is_refused(teacher, tmp_path):
    from locomotion.errors import ConfigError
    from locomotion.learn.distill.distill import validate_distill
    from locomotion.schemas import make_train_cfg
    cfg = make_train_cfg([f"teacher={teacher}"], config_name="distill")
    validate_distill(cfg)  # the shipped config matches the shipped teacher
    bad = cfg.copy()
    bad.observations.teacher.terms.joint_vel.scale = 1.0
    with pytest.raises(ConfigError, match=r"^observations\.teacher\.terms\.joint_vel: term 5 differs"):
        validate_distill(bad)
    bad = cfg.copy()
    with open_dict(bad):
        del bad.observations.teacher.terms["height_scan_feet"]
    with pytest.raises(ConfigError, match=r"^observations\.teacher\.terms: 10 terms, the teacher's policy group has 11"):
        validate_distill(bad)
    p = _distill(tmp_path / "run", teacher, "~observations.teacher.terms.base_lin_vel")  # and on the CLI
    assert p.returncode == 2
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: observations.teacher.terms.base_ang_vel"), p.stderr
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize("preset", ["teacher_rough_payload", "teacher_rough_payload_anymal_c"])
def test_the_payload_student_reads_what_a_payload_teacher_read(preset):
    from locomotion.errors import ConfigError
    from locomotion.schemas import make_train_cfg
    from locomotion.terms.observations import check_same_layout
    policy = make_train_cfg([f"+experiment={preset}"]).task.observations.policy
    student = make_train_cfg(["teacher=x", "student_obs=rough_payload"], config_name="distill").observations
    check_same_layout("observations.teacher", student.teacher, policy, whose="the teacher's policy")
    assert "payload_estimate" in student.policy.terms and "payload_params" in student.reconstruction.terms
    plain = make_train_cfg(["teacher=x"], config_name="distill").observations  # student_obs=rough: no estimate
    with pytest.raises(ConfigError, match=r"^observations\.teacher\.terms: 11 terms, the teacher's policy group has 12"):
        check_same_layout("observations.teacher", plain.teacher, policy, whose="the teacher's policy")


@pytest.mark.slow
def test_distill_trains_resumes_evaluates_and_exports_a_recurrent_student(teacher, tmp_path):
    import onnxruntime as ort
    run = tmp_path / "run"
    p = _distill(run, teacher, "max_iterations=2", "save_interval=1", "noise_curriculum_iterations=2")
    assert p.returncode == 0, p.stderr[-3000:]
    assert [r.split(",")[0] for r in (run / "metrics.csv").read_text().splitlines()[1:]] == ["1", "2"]
    header = (run / "metrics.csv").read_text().splitlines()[0].split(",")
    for col in ("behavior", "privileged", "heights", "heights_rmse_m"):
        assert col in header
    ck = torch.load(run / "model_1.pt", weights_only=False)
    assert "student_state_dict" in ck and ck["infos"]["distill"]["teacher"] == str(teacher)
    assert any("rnn" in k for k in ck["student_state_dict"])

    p = _distill(tmp_path / "resumed", teacher, f"resume={run}/model_1.pt", "max_iterations=3")
    assert p.returncode == 0, p.stderr[-3000:]
    resumed = (tmp_path / "resumed" / "metrics.csv").read_text().splitlines()[1:]
    assert [r.split(",")[0] for r in resumed] == ["3"]  # continued at the iteration after the checkpoint

    out = tmp_path / "eval.json"
    cmd = [sys.executable, "-m", "locomotion.apps.evaluate", f"checkpoint={run}/model_1.pt", "scenario=stairs_up",
           "envs_per_command=2", "stairs_time_limit_s=1.0", "settle_s=0.2", "step_heights_m=[0.12]",
           "num_threads=1", "physics=nominal", f"output_json={out}"]
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=180)
    assert p.returncode == 0, p.stderr[-2000:]
    result = json.loads(out.read_text())
    assert result["time_limit_s"] == 1.0 and [r["envs"] for r in result["rows"]] == [2]
    row = result["rows"][0]
    assert row["success_rate"] in (0.0, 0.5, 1.0) and row["success_rate"] + row["fall_rate"] <= 1.0
    assert math.isnan(row["time_to_goal_s"]) or row["time_to_goal_s"] <= 1.0  # within the limit or not at all

    from locomotion.learn.io.policy import load_policy, run_config

    # evaluation keeps the student's height noise on unless height_noise_scale says otherwise
    from locomotion.eval import scenarios
    cfg = run_config(run / "model_1.pt")
    for scale in (1.0, 0.0):
        env = scenarios._make_env(cfg, 2, None, duration_s=1.0, seed=1, threads=1, height_noise_scale=scale)
        obs = env.obs_manager.compute(env)
        seen = obs["policy"][:, env.obs_manager.term_slices("policy")["height_scan_feet_noisy"]]
        clean = obs["reconstruction"][:, env.obs_manager.term_slices("reconstruction")["height_scan_feet"]]
        assert torch.equal(seen, clean) == (scale == 0.0)

    # the exported student against torch over a 100-step rollout, hidden state carried by the caller, across an
    # episode reset at step 50: the deployment resets its memory (h = 0, ONNX and TorchScript alike) as torch does
    from locomotion.env import LocomotionEnv
    cfg = run_config(run / "model_1.pt")
    cfg.num_envs, cfg.sim.num_threads = 1, 1
    env = LocomotionEnv(cfg)
    policy = load_policy(run / "model_1.pt", env, cfg)
    sess = ort.InferenceSession(str(run / "exported/student.onnx"))
    ts = torch.jit.load(str(run / "exported/student.pt"))
    h = np.zeros((1, 1, 256), dtype=np.float32)
    h_ts = torch.zeros(1, 1, 256)
    obs = env.get_observations()
    with torch.inference_mode():
        for k in range(100):
            if k == 50:
                env.place(torch.arange(1), torch.zeros(1, 2), torch.zeros(1))  # a new episode
                obs = env.get_observations()
                policy.reset()
                h = np.zeros_like(h)
                h_ts = torch.zeros(1, 1, 256)
                fresh = policy(obs).clone()
                policy.reset()
            ref = policy(obs)
            if k == 50:
                torch.testing.assert_close(ref, fresh)  # the memory of the first episode is gone
            a_onnx, h = sess.run(["actions", "h_out"], {"obs": obs["policy"].numpy(), "h_in": h})
            np.testing.assert_allclose(a_onnx, ref.numpy(), rtol=1e-4, atol=1e-4)
            a_ts, h_ts = ts(obs["policy"], h_ts)
            np.testing.assert_allclose(a_ts.numpy(), ref.numpy(), rtol=1e-4, atol=1e-4)
            obs, *_ = env.step(ref)
