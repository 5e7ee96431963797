"""algo=sac: stable-baselines3's SAC on the batched env. Its settings are checked before any run, its env
adapter bootstraps through time-outs and not through falls, its checkpoint's plain-torch policy is the SAC
actor at its mean, and a resumed run gets back every piece of learning state (replay buffer included)."""

import numpy as np
import pytest
import torch

from locomotion.errors import ConfigError
from locomotion.learn.sac import sac
from locomotion.learn.sac.sac_checkpoints import BUFFER_FILE
from locomotion.learn.ppo.ppo import validate_train
from locomotion.learn.sac.sac_policy import ActionMap
from locomotion.schemas import make_train_cfg

TINY = ["quick_check=false", "algo=sac", "num_envs=8", "algo.num_steps_per_env=4", "max_time_min=null", "sim.num_threads=1",
        "torch_threads=1", "algo.sac.batch_size=32", "algo.sac.learning_starts=16", "algo.sac.buffer_size=400",
        "algo.actor_hidden_dims=[32,32]", "algo.critic_hidden_dims=[32,32]"]


@pytest.mark.parametrize("override, key", [
    ("+algo.sac.batchsize=64", "algo.sac.batchsize"),         # a typo (forced in with +): not an SB3 SAC keyword
    ("algo.sac.gamma=1.5", "algo.sac.gamma"),
    ("algo.sac.ent_coef=lots", "algo.sac.ent_coef"),
    ("algo.sac.buffer_size=4", "algo.sac.buffer_size"),       # smaller than one batched step of 8 envs
    ("algo.activation=crelu", "algo.activation"),             # rsl-rl's, not a torch module SB3 can take
    ("algo.action_bound=0", "algo.action_bound"),
    ("algo.symmetry.enabled=true", "algo.symmetry.enabled"),
    ("logger=wandb", "logger"),
    ("algo.name=td3", "algo.name"),
])
def test_bad_sac_settings_are_one_line_errors_naming_the_key(override, key):
    with pytest.raises(ConfigError) as e:
        validate_train(make_train_cfg([*TINY, override]))
    assert str(e.value).startswith(f"{key}: ") and "\n" not in str(e.value)


def test_sac_preset_penalizes_falls_and_maps_tanh_onto_the_default_pose():
    cfg = make_train_cfg(["algo=sac"])
    validate_train(cfg)
    assert cfg.algo.name == "sac" and cfg.task.rewards.termination.weight == -100.0
    assert cfg.task.clip_reward_at_zero is True and cfg.task.rewards.tracking_lin_vel.weight == 1.0
    assert "termination" not in make_train_cfg([]).task.rewards  # PPO's default task is untouched
    assert cfg.num_envs == 256 and make_train_cfg([]).num_envs == 1024
    assert make_train_cfg(["algo=sac", "num_envs=64"]).num_envs == 64  # the command line still wins
    low, high = torch.tensor([-2.0, -5.0, -1.0]), torch.tensor([4.0, 1.0, 6.0])
    amap = ActionMap(low, high, bound=3.0)
    assert torch.equal(amap(torch.zeros(1, 3)), torch.zeros(1, 3))  # 0: the default pose
    assert torch.equal(amap(torch.ones(1, 3)), torch.tensor([[3.0, 1.0, 3.0]]))  # +-3 units, inside the box
    assert torch.equal(amap(-torch.ones(1, 3)), torch.tensor([[-2.0, -3.0, -1.0]]))


def test_adapter_hands_sb3_the_true_last_observation_and_time_out_flags():
    from locomotion.env import LocomotionEnv
    from locomotion.envcfg import to_typed
    from locomotion.learn.sac.sb3_vec_env import Sb3VecEnv

    env = LocomotionEnv(to_typed(make_train_cfg([*TINY, "task.episode_length_s=0.5"])))
    venv = Sb3VecEnv(env, sac.make_policy(env, env.cfg.algo).action_map)
    venv.reset()
    zeros = np.zeros((8, 12), np.float32)
    venv.step(zeros)
    b = env.info.base_qpos_adr
    env.sim.qpos[3, b + 3:b + 7] = torch.tensor([0.0, 1.0, 0.0, 0.0], dtype=torch.float64)  # upside down
    env.sim.batch.forward()
    obs, _, dones, infos = venv.step(zeros)
    assert dones[3] and dones.sum() == 1 and infos[3]["TimeLimit.truncated"] is False  # a fall: no bootstrap
    gravity_z = slice(8, 9)  # policy columns: lin vel 3, ang vel 3, projected gravity 3
    assert infos[3]["terminal_observation"][gravity_z] > 0.8 > -0.8 > obs[3, gravity_z]  # last: upside down
    assert infos[0] == {}
    for _ in range(env.max_episode_length - 2):
        obs, _, dones, infos = venv.step(zeros)
    assert dones[[0, 1, 2, 4, 5, 6, 7]].all() and all(infos[i]["TimeLimit.truncated"] is True for i in (0, 7))
    assert len(venv.returns) == 8 and len(venv.episode_logs) == 2
    # the tracking errors are every step's, not only those where episodes ended (a long episode would hide them)
    assert len(venv.step_metrics) == env.max_episode_length and "Metrics/lin_vel_error_m_s" in venv.step_metrics[-1]


@pytest.fixture(scope="module")
def sac_run(tmp_path_factory):
    run = tmp_path_factory.mktemp("sac") / "run"
    sac.train(make_train_cfg([*TINY, "max_iterations=3", "save_interval=2"]), run)
    return run


def test_a_sac_run_writes_checkpoints_buffer_metrics_and_export(sac_run):
    import csv

    assert {p.name for p in sac_run.glob("model_*.pt")} == {"model_1.pt", "model_2.pt"}
    saved = torch.load(sac_run / BUFFER_FILE, weights_only=False)
    # the final checkpoint's buffer: the batched steps of 3 iterations of 4 (the last one not yet stored)
    assert saved["iter"] == 2 and len(saved["arrays"]["observations"]) == saved["pos"] == 3 * 4 - 1
    rows = list(csv.DictReader(open(sac_run / "metrics.csv")))
    assert [int(r["iteration"]) for r in rows] == [1, 2, 3] and [int(r["env_steps"]) for r in rows] == [32, 64, 96]
    assert float(rows[-1]["updates"]) > 0 and "critic_loss" in rows[-1]
    assert (sac_run / "exported" / "policy.onnx").is_file()


def test_the_checkpoint_policy_is_the_sac_actor_at_its_mean(sac_run):
    """evaluate/export's plain-torch policy gives what SB3's own deterministic predict gives."""
    from locomotion.learn.io.policy import load_policy, run_config

    cfg = make_train_cfg([*TINY, "max_iterations=3", f"resume={sac_run / 'model_2.pt'}"])
    progress = sac.build(cfg, sac_run.parent / "probe")
    env, model = progress.env, progress.model_
    policy = load_policy(sac_run / "model_2.pt", env, run_config(sac_run / "model_2.pt"))
    obs = env.get_observations()
    ours = policy(obs)
    normalized = model.get_env().normalize_obs(obs["policy"].numpy())
    a_tanh, _ = model.predict(normalized, deterministic=True)
    theirs = progress.venv.action_map(torch.as_tensor(a_tanh))
    torch.testing.assert_close(ours, theirs, atol=1e-5, rtol=1e-5)
    assert ours.abs().max() <= cfg.algo.action_bound + 1e-6


def test_resume_restores_networks_optimizers_entropy_normalizer_counters_and_buffer(sac_run):
    """A killed run resumes from its checkpoint where it was, learning state and replay buffer alike."""
    first = sac.build(make_train_cfg([*TINY, "max_iterations=3"]), sac_run.parent / "a")
    first.learn(2, None)  # its checkpoint model_1.pt + replay_buffer.pt
    again = sac.build(make_train_cfg([*TINY, "max_iterations=3", f"resume={first.last_checkpoint}"]), sac_run.parent / "a")
    a, b = first.model_, again.model_
    for name, sd in a.get_parameters().items():
        for k, v in sd.items() if "optimizer" not in name else []:
            torch.testing.assert_close(b.get_parameters()[name][k], v, msg=name)
    assert a.actor.optimizer.state_dict()["state"][0]["step"] == b.actor.optimizer.state_dict()["state"][0]["step"]
    torch.testing.assert_close(a.log_ent_coef, b.log_ent_coef)
    assert (a.num_timesteps, a._n_updates) == (b.num_timesteps, b._n_updates) and again.iteration == 2
    np.testing.assert_array_equal(a.get_env().obs_rms.mean, b.get_env().obs_rms.mean)
    ra, rb = a.replay_buffer, b.replay_buffer
    assert (ra.pos, ra.full) == (rb.pos, rb.full) and ra.pos > 0
    np.testing.assert_array_equal(ra.observations, rb.observations)
    np.testing.assert_array_equal(ra.timeouts, rb.timeouts)
    again.learn(3, None)  # and it goes on from there
    assert again.iteration == 3 and b.num_timesteps == a.num_timesteps + 4 * 8


def test_export_policy_and_evaluate_take_a_sac_checkpoint(sac_run, tmp_path):
    """export-policy writes the SAC policy with its metadata, and ONNX Runtime gives the checkpoint's actions."""
    import json

    import onnxruntime as ort

    from locomotion.apps.export_policy import export_checkpoint
    from locomotion.learn.io.policy import load_checkpoint

    paths = export_checkpoint(sac_run / "model_2.pt", tmp_path)
    meta = json.loads(open(paths["json"]).read())
    assert meta["policy"] == {"kind": "mlp", "inputs": ["obs"], "outputs": ["actions"], "state": []} and meta["action"]["dim"] == 12
    policy, _ = load_checkpoint(sac_run / "model_2.pt")
    obs = torch.randn(5, meta["observation"]["dim"])
    onnx = ort.InferenceSession(paths["onnx"]).run(None, {"obs": obs.numpy()})[0]
    np.testing.assert_allclose(onnx, policy(obs).detach().numpy(), atol=1e-5)
