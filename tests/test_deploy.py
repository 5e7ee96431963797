"""Policies outside the training env (locomotion/deploy): the export's metadata, the plain-MuJoCo runner's
observations, heights and physics against the env's, the import boundary, bad input, and `play`'s keys."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

ROOT = Path(__file__).resolve().parent.parent


def _flat_env(n=2, extra=()):
    from locomotion.env import LocomotionEnv
    from locomotion.schemas import make_train_cfg

    cfg = make_train_cfg([f"num_envs={n}", "sim.num_threads=1", "randomization=none", *extra])
    env = LocomotionEnv(cfg)
    env.set_observation_noise(False)
    return env


def test_the_export_metadata_describes_the_policy_and_onnx_agrees_with_torch(tiny_run):
    import onnxruntime as ort

    meta = json.loads((tiny_run / "exported/policy.json").read_text())
    sess = ort.InferenceSession(str(tiny_run / "exported/policy.onnx"))
    assert json.loads(sess.get_modelmeta().custom_metadata_map["locomotion_policy"]) == meta  # the same block twice
    names = [t["name"] for t in meta["observation"]["terms"]]
    assert names[:4] == ["base_lin_vel", "base_ang_vel", "projected_gravity", "velocity_command"]
    assert sum(t["dim"] for t in meta["observation"]["terms"]) == meta["observation"]["dim"] == 48
    r = meta["robot"]
    assert r["joint_names"][0] == "FR_hip_joint" and len(r["joint_names"]) == meta["action"]["dim"] == 12
    assert r["homing_pose_rad"][:3] == [-0.1, 0.8, -1.5] and r["kp_nm_per_rad"][0] == 35.0
    assert meta["physics"]["timestep_s"] == 0.01 and meta["physics"]["decimation"] == 2  # conf/sim/100hz.yaml
    assert meta["policy"] == {"kind": "mlp", "inputs": ["obs"], "outputs": ["actions"], "state": []}
    assert len(meta["config_sha256"]) == 64

    from locomotion.learn.io.policy import load_checkpoint

    policy, _ = load_checkpoint(tiny_run / "model_0.pt")
    obs = torch.randn(5, 48)  # a dynamic batch
    with torch.inference_mode():
        ref = policy({"policy": obs}).numpy()
    np.testing.assert_allclose(np.asarray(sess.run(None, {"obs": obs.numpy()})[0]), ref, rtol=1e-4, atol=1e-5)
    ts = torch.jit.load(str(tiny_run / "exported/policy.pt"))
    np.testing.assert_allclose(ts(obs).detach().numpy(), ref, rtol=1e-4, atol=1e-5)


def test_a_gru_policy_exports_its_state_as_inputs_and_outputs(tmp_path):
    import onnxruntime as ort
    from rsl_rl.models import RNNModel
    from tensordict import TensorDict

    from locomotion.learn.io.export import export_policy

    obs = TensorDict({"policy": torch.zeros(3, 7)}, batch_size=[3])
    model = RNNModel(obs, {"actor": ["policy"]}, "actor", 4, hidden_dims=[16], rnn_type="gru", rnn_hidden_dim=8)
    meta = {"observation": {"dim": 7, "terms": []}}
    paths = export_policy(model, tmp_path, meta, name="student")
    sess = ort.InferenceSession(paths["onnx"])
    assert [i.name for i in sess.get_inputs()] == ["obs", "h_in"]
    assert json.loads(Path(paths["json"]).read_text())["recurrent"] == {"kind": "gru", "layers": 1, "hidden": 8}
    x = torch.randn(4, 3, 7)  # 4 steps of 3 robots
    h = np.zeros((1, 3, 8), np.float32)
    with torch.inference_mode():
        for k in range(4):
            ref = model(TensorDict({"policy": x[k]}, batch_size=[3]))
            a, h = sess.run(None, {"obs": x[k].numpy(), "h_in": h})
            np.testing.assert_allclose(np.asarray(a), ref.numpy(), rtol=1e-4, atol=1e-5)  # the state carried by the caller


def test_the_runner_rebuilds_the_envs_observation_from_the_metadata_alone(tiny_run):
    """Same state in the env and in plain MjData: the same 48 columns, with the runner's own code."""
    from locomotion.deploy.policy import OnnxPolicy
    from locomotion.deploy.runner import Sim2Sim

    env = _flat_env(2)
    g = torch.Generator().manual_seed(0)
    for _ in range(30):
        obs, *_ = env.step(0.5 * torch.randn(2, 12, generator=g))
    sim = Sim2Sim(OnnxPolicy(tiny_run / "exported/policy.onnx"), 2)
    for i, d in enumerate(sim.datas):
        d.qpos[:] = env.sim.qpos[i].numpy()
        d.qvel[:] = env.sim.qvel[i].numpy()
        import mujoco

        mujoco.mj_forward(sim.model, d)
    sim.action = env.action_term.action.numpy().astype(float)
    x = sim.obs.compute(sim.robots.read(), env.command.vel.numpy(), sim.action)
    np.testing.assert_allclose(x, obs["policy"].numpy(), rtol=1e-4, atol=1e-5)


class _ZeroPolicy:
    """What the runner needs of a policy: its metadata and a callable (here: zero actions)."""

    def __init__(self, meta):
        self.meta, self.obs_dim, self.action_dim = meta, meta["observation"]["dim"], meta["action"]["dim"]

    def start(self, n):
        pass

    def reset(self, ids):
        pass

    def __call__(self, obs):
        return np.zeros((len(obs), self.action_dim), np.float32)


@pytest.mark.parametrize("task", [["task=goal"], ["+experiment=hexapod_seed003"]])
def test_the_runner_builds_goal_and_direction_observations_as_the_env(task):
    """Seed 002's goal and seed 003's bits, yaw and (just after a reset, uniform) histories."""
    import mujoco

    from locomotion.deploy.runner import Sim2Sim
    from locomotion.learn.io.export import policy_metadata

    env = _flat_env(2, task)
    g = torch.Generator().manual_seed(3)
    for _ in range(10):
        env.step(0.3 * torch.randn(2, env.num_actions, generator=g))
    env.place(torch.arange(2), torch.tensor([[0.5, 0.0], [0.0, -0.5]]), torch.tensor([0.3, -1.2]))  # histories: uniform
    obs = env.get_observations()["policy"]
    sim = Sim2Sim(_ZeroPolicy(policy_metadata(env, {})), 2)  # type: ignore[arg-type]
    for i, d in enumerate(sim.datas):
        d.qpos[:], d.qvel[:] = env.sim.qpos[i].numpy(), env.sim.qvel[i].numpy()
        mujoco.mj_forward(sim.model, d)
    sim.action[:] = env.action_term.action.numpy()
    if env.goal is not None:
        env.goal.place(torch.tensor([[3.0, 1.0], [-2.0, 2.0]]))
        obs = env.obs_manager.compute(env)["policy"]
        sim.goal_w[:] = env.goal.goal_w.numpy()
    sim.direction[:] = env.command.direction_index.clamp(min=0).numpy()
    sim.frame_yaw[:] = env.command.frame_yaw_rad.numpy()
    sim.time_s[:] = (env.episode_length_buf * env.step_dt).numpy()
    x = sim.observe(env.command.vel.numpy())
    np.testing.assert_allclose(x, obs.numpy(), rtol=1e-4, atol=1e-5)


def test_the_runners_physics_is_the_envs_for_the_same_targets():
    """Plain MjData with the runner's actuators and the env's batch, same start and joint targets: same motion."""
    from locomotion.deploy.runner import Sim2Sim
    from locomotion.learn.io.export import policy_metadata

    env = _flat_env(1)
    meta = policy_metadata(env, {})

    sim = Sim2Sim(_ZeroPolicy(meta), 1)  # type: ignore[arg-type]
    import mujoco

    d = sim.datas[0]
    d.qpos[:] = env.sim.qpos[0].numpy()
    d.qvel[:] = 0.0
    env.sim.qvel[:] = 0.0
    mujoco.mj_forward(sim.model, d)
    g = torch.Generator().manual_seed(1)
    for _ in range(25):
        a = 0.3 * torch.randn(1, 12, generator=g)
        env.action_term.process(a)
        env.actuator.actuate(env.sim, env.decimation)
        d.ctrl[sim.index.actuator_ids] = sim.index.homing_rad + 0.25 * a[0].numpy()
        mujoco.mj_step(sim.model, d, nstep=sim.decimation)  # the env's physics, from the metadata
    np.testing.assert_allclose(d.qpos, env.sim.qpos[0].numpy(), atol=1e-6)


def test_ray_cast_heights_match_the_terrains_own_height_query():
    from locomotion.deploy.observations import RayHeights
    from locomotion.deploy.scene import terrain_only_model
    from locomotion.deploy.scenarios import stairs_terrain

    terrain = stairs_terrain({"terrain": None}, 0.12)
    rays = RayHeights(terrain_only_model(terrain))
    rng = np.random.default_rng(0)
    xy = terrain.origins_w[0, 0, :2] + rng.uniform(-4.5, 4.5, size=(400, 2))
    seen = rays(xy, np.full(400, 3.0))
    truth = terrain.height_at(xy[:, 0], xy[:, 1])
    assert terrain.height_range[1] > 0.5  # a real pyramid
    # equal except within a few mm of a riser, where the two discretizations may pick the other step
    assert np.mean(np.abs(seen - truth) < 1e-3) > 0.97
    assert np.max(np.abs(seen - truth)) <= 0.12 + 1e-6


DEPLOY_MODULES = ("locomotion.deploy.sim2sim", "locomotion.deploy.play", "locomotion.deploy.runner")
FORBIDDEN = ("torch", "rsl_rl", "locomotion.env", "locomotion.learn", "locomotion.terms", "locomotion.envcfg",
             "locomotion.eval", "locomotion.sim", "locomotion.robot")


def test_sim2sim_runs_without_the_training_env_torch_or_rsl_rl(tiny_run, tmp_path):
    out = tmp_path / "grid.json"
    code = (
        "import sys\n"
        "from locomotion.deploy import sim2sim, play, runner\n"
        f"sim2sim.run(sim2sim.Sim2SimCfg(policy={str(tiny_run / 'exported/policy.onnx')!r}, envs_per_command=1,"
        f" episode_length_s=0.4, settle_s=0.1, output_json={str(out)!r}))\n"
        f"bad = sorted(m for m in sys.modules if m.split('.')[0] in ('torch', 'rsl_rl') or m.startswith({FORBIDDEN!r}))\n"
        "print('IMPORTED', bad)\n"
    )
    p = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr[-2000:]
    assert "IMPORTED []" in p.stdout, p.stdout
    result = json.loads(out.read_text())
    assert len(result["rows"]) == 10 and result["summary"]["robots"] == 10


def _sim2sim(*args):
    return subprocess.run([sys.executable, "-m", "locomotion.deploy.sim2sim", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)


def _one_error_line(p, *starts):
    lines = [line for line in p.stderr.splitlines() if line.strip()]
    assert p.returncode == 2 and len(lines) == 1, p.stderr[-2000:]
    assert lines[0].startswith("error: "), lines
    for s in starts:
        assert s in lines[0], lines[0]


def test_bad_exports_and_models_are_refused_in_one_line(tiny_run, tmp_path):
    import onnx

    onnx_path = tiny_run / "exported/policy.onnx"
    _one_error_line(_sim2sim(f"policy={tmp_path / 'none.onnx'}"), "policy: file not found")
    junk = tmp_path / "junk.onnx"
    junk.write_bytes(b"not a model")
    _one_error_line(_sim2sim(f"policy={junk}"), "junk.onnx is not an ONNX model")
    bare = onnx.load(str(onnx_path))  # no metadata inside, none beside it
    del bare.metadata_props[:]
    onnx.save(bare, str(tmp_path / "bare.onnx"))
    _one_error_line(_sim2sim(f"policy={tmp_path / 'bare.onnx'}"), "carries no 'locomotion_policy' metadata")
    meta = json.loads((tiny_run / "exported/policy.json").read_text())
    meta["observation"]["terms"] = meta["observation"]["terms"][:-1]  # a metadata block that lies about the model
    (tmp_path / "bare.json").write_text(json.dumps(meta))
    _one_error_line(_sim2sim(f"policy={tmp_path / 'bare.onnx'}"), "model takes 48 observations, its metadata lists 36")
    xml = (ROOT / "robots/go1/go1.xml").read_text().replace('"RL_calf_joint"', '"RL_knee"')
    (tmp_path / "go1_vendor.xml").write_text(xml.replace('meshdir="', f'meshdir="{ROOT / "robots/go1"}/'))
    _one_error_line(_sim2sim(f"policy={onnx_path}", f"mjcf={tmp_path / 'go1_vendor.xml'}"),
                    "go1_vendor.xml has no joint RL_calf_joint")
    _one_error_line(_sim2sim(f"policy={onnx_path}", "cone=round"), "cone: unknown cone 'round'")
    _one_error_line(_sim2sim(f"policy={onnx_path}", "timestep_s=0.003"), "does not divide the control period")
    _one_error_line(_sim2sim("pretrained=nobody"), "no pretrained policy 'nobody'")
    _one_error_line(_sim2sim(f"policy={onnx_path}", "robots=3"), "robots")  # a typo: OmegaConf names the key


def test_a_vendor_model_with_other_joint_names_runs_through_joint_map(tiny_run, tmp_path):
    from locomotion.deploy.policy import OnnxPolicy
    from locomotion.deploy.runner import Sim2Sim

    xml = (ROOT / "robots/go1/go1.xml").read_text().replace('"RL_calf_joint"', '"RL_knee"')
    vendor = tmp_path / "go1_vendor.xml"
    vendor.write_text(xml.replace('meshdir="', f'meshdir="{ROOT / "robots/go1"}/'))
    sim = Sim2Sim(OnnxPolicy(tiny_run / "exported/policy.onnx"), 1, mjcf=str(vendor),
                  joint_map={"RL_calf_joint": "RL_knee"})
    knee = sim.model.joint("RL_knee").qposadr[0]
    assert sim.index.qpos_adr[-1] == knee and sim.datas[0].qpos[knee] == pytest.approx(-1.5)


# ---- with the shipped flat policy (pretrained/go1_flat): behaviour

def _pretrained_or_skip(name="go1_flat"):
    from locomotion.pretrained import names

    if name not in names():
        pytest.skip(f"pretrained/{name} is not in this checkout")
    from locomotion.pretrained import checkpoint, exported_policy

    return checkpoint(name), exported_policy(name)


def test_every_shipped_policy_loads_and_matches_its_card():
    """Each pretrained/<name>: its card's files exist, its export passes the metadata checks, its checkpoint is
    the card's iteration, and the ONNX model and the TorchScript one give the same actions."""
    import json

    import numpy as np
    import torch

    from locomotion.deploy.policy import OnnxPolicy
    from locomotion.pretrained import PRETRAINED_DIR, checkpoint, exported_policy, names

    assert names(), "nothing shipped in pretrained/"
    for name in names():
        card = json.loads((PRETRAINED_DIR / name / "card.json").read_text())
        assert card["name"] == name and card["evaluation"]
        for rel in card["export"].values():
            assert (PRETRAINED_DIR / name / rel).is_file(), (name, rel)
        assert checkpoint(name).name == f"model_{card['iteration']}.pt"
        policy = OnnxPolicy(exported_policy(name))
        policy.start(3)
        obs = np.random.default_rng(0).normal(size=(3, policy.obs_dim)).astype(np.float32)
        args = [torch.from_numpy(obs)] + [torch.from_numpy(s.copy()) for s in policy.state]  # start()'s values
        onnx_actions = policy(obs)
        script = torch.jit.load(str(PRETRAINED_DIR / name / card["export"]["pt"]))
        out = script(*args)
        torch_actions = (out[0] if isinstance(out, tuple) else out).detach().numpy()
        np.testing.assert_allclose(onnx_actions, torch_actions, atol=1e-4, err_msg=name)


@pytest.mark.slow
def test_sim2sim_and_evaluate_agree_on_the_same_policy_and_commands():
    from locomotion.deploy.sim2sim import Sim2SimCfg, run
    from locomotion.eval import evaluate_checkpoint

    ckpt, onnx_path = _pretrained_or_skip()
    ours = evaluate_checkpoint(ckpt, envs_per_command=8, num_threads=1, output_json="/dev/null", episode_length_s=8.0)
    theirs = run(Sim2SimCfg(policy=str(onnx_path), envs_per_command=8, output_json="/dev/null", episode_length_s=8.0))
    a, b = ours["summary"], theirs["summary"]
    assert abs(a["lin_vel_error_m_s"] - b["lin_vel_error_m_s"]) <= 0.02, (a, b)
    assert abs(a["yaw_rate_error_rad_s"] - b["yaw_rate_error_rad_s"]) <= 0.03, (a, b)


def test_a_flat_policy_walks_the_same_at_100_and_200_hz_physics():
    """conf/sim/100hz.yaml is the default on flat ground because flat walking does not depend on the rate:
    the shipped go1_flat (trained at 100 Hz since 2026-12-24; the policy before it at 200 Hz) tracks as well with
    5 ms steps as with 10 ms."""
    from locomotion.deploy.sim2sim import Sim2SimCfg, run

    _, onnx_path = _pretrained_or_skip()
    at = {dt: run(Sim2SimCfg(policy=str(onnx_path), envs_per_command=4, episode_length_s=6.0, timestep_s=dt,
                             output_json="/dev/null"))["summary"] for dt in (0.005, 0.01)}
    a, b = at[0.005], at[0.01]
    assert a["fall_rate"] == b["fall_rate"] == 0.0, (a, b)
    assert abs(a["lin_vel_error_m_s"] - b["lin_vel_error_m_s"]) <= 0.01, (a, b)
    assert abs(a["yaw_rate_error_rad_s"] - b["yaw_rate_error_rad_s"]) <= 0.02, (a, b)


def test_play_keys_drive_the_robot_where_they_point():
    from locomotion.deploy.play import PlayCfg, Player, run_scripted
    from locomotion.deploy.policy import OnnxPolicy

    _, onnx_path = _pretrained_or_skip()
    policy = OnnxPolicy(onnx_path)

    def final(keys, seconds=5.0):
        player = Player(policy, PlayCfg(policy=str(onnx_path)))
        path = run_scripted(player, keys, key_interval_s=0.2, duration_s=seconds)
        return path[-1], player

    (x, y, _), player = final("WWWWW")  # vx 0.5 m/s for ~4 s
    assert player.teleop.command == [0.5, 0.0, 0.0]
    assert x > 1.2 and abs(y) < 0.5
    (x, y, _), _ = final("SSSSS")
    assert x < -1.2 and abs(y) < 0.5
    (x, y, _), _ = final("AAAAA")  # +vy: to the robot's left
    assert y > 1.0 and abs(x) < 0.5
    (x, y, _), _ = final("WWWWW     ", seconds=6.0)  # space: stop after 1 s of walking
    assert 0.1 < x < 1.0
    (x, y, _), player = final("QQQQQ")
    yaw = math.atan2(*player.sim.state["base_quat_w"][0][[3, 0]]) * 2  # about z only
    assert player.teleop.command[2] == pytest.approx(1.0) and abs(x) < 0.5 and abs(yaw) > 1.0


def test_a_shipped_policy_is_found_by_name_for_every_command(tiny_run, tmp_path, monkeypatch):
    """pretrained=<name>: evaluate/replay get its checkpoint before Hydra composes, sim2sim/play its export;
    an unknown name lists the shipped ones; the checkpoint ships without optimizer state and still loads."""
    import shutil

    from locomotion import pretrained
    from locomotion.learn.io import checkpoints
    from locomotion.apps.export_policy import export_checkpoint
    from locomotion.learn.io.policy import load_checkpoint
    from locomotion.learn.io.runs import expand_checkpoint_overrides

    monkeypatch.setattr(pretrained, "PRETRAINED_DIR", tmp_path)
    d = tmp_path / "tiny_flat"
    d.mkdir()
    ckpt = checkpoints.read_checkpoint(tiny_run / "model_0.pt")
    del ckpt["optimizer_state_dict"]
    torch.save(ckpt, d / "model_0.pt")
    shutil.copy(tiny_run / "config.yaml", d / "config.yaml")
    export_checkpoint(d / "model_0.pt", d / "exported")
    assert pretrained.names() == ["tiny_flat"]
    assert expand_checkpoint_overrides(["pretrained=tiny_flat", "seed=2"], "evaluate") == [
        f"checkpoint={d / 'model_0.pt'}", "seed=2"]
    assert pretrained.exported_policy("tiny_flat") == d / "exported/policy.onnx"
    load_checkpoint(d / "model_0.pt")  # no optimizer needed to act
    monkeypatch.chdir(tmp_path)  # what the commands make of a shipped policy goes under outputs/, not into the repo
    assert pretrained.output_dir(d / "model_0.pt") == Path("outputs/pretrained/tiny_flat")
    assert pretrained.output_dir(d / "exported/policy.onnx") == Path("outputs/pretrained/tiny_flat")
    assert pretrained.output_dir(tiny_run / "model_0.pt") == tiny_run
    from locomotion.errors import ConfigError

    with pytest.raises(ConfigError, match=r"^pretrained: no pretrained policy 'nope'; shipped: tiny_flat$"):
        expand_checkpoint_overrides(["pretrained=nope"], "replay")


def test_play_streams_to_rerun_without_a_display(tiny_run):
    p = subprocess.run([sys.executable, "-m", "locomotion.deploy.play", f"policy={tiny_run / 'exported/policy.onnx'}",
                        "rerun=true", "duration_s=0.5"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr[-2000:]
    assert "rerun: open http://localhost:9090" in p.stderr + p.stdout


def test_sim2sim_writes_a_rerun_file_of_robot_0(tiny_run, tmp_path):
    from rerun.chunk import RrdReader

    from locomotion.deploy.sim2sim import Sim2SimCfg, run

    run(Sim2SimCfg(policy=str(tiny_run / "exported/policy.onnx"), envs_per_command=1, episode_length_s=0.5,
                   settle_s=0.1, rrd=str(tmp_path / "s.rrd"), output_json=str(tmp_path / "s.json")))
    paths, times = set(), set()
    for chunk in RrdReader(tmp_path / "s.rrd").stream():
        paths.add(chunk.entity_path)
        if chunk.entity_path == "/velocity/vx" and not chunk.is_static:
            times.update(chunk.to_record_batch().column("sim_time").cast("int64").to_pylist())
    assert "/velocity/vx_cmd" in paths and any(p.startswith("/world/robot/body1/geom") for p in paths)
    assert len(times) == 25  # one row per control period of the 0.5 s episode


def test_play_draws_a_goal_policys_goal_where_g_puts_it_and_streams_it_to_rerun(tmp_path):
    from rerun.chunk import RrdReader

    from locomotion.deploy.live import _draw_goal
    from locomotion.deploy.play import PlayCfg, Player
    from locomotion.deploy.rerun_geoms import RobotStream
    from locomotion.learn.io.export import policy_metadata

    import mujoco

    env = _flat_env(1, ["task=goal"])
    player = Player(_ZeroPolicy(policy_metadata(env, {})), PlayCfg(policy="-"))  # type: ignore[arg-type]
    player.tick()
    player.press(ord("G"))  # a new goal 3 m ahead
    player.tick()
    centre, half = player.goal_box()  # pyright: ignore[reportGeneralTypeIssues]
    base = player.sim.state["base_pos_w"][0]
    assert math.isclose(float(np.linalg.norm(centre[:2] - base[:2])), 3.0, abs_tol=0.05) and centre[2] == half
    scene = mujoco.MjvScene(player.sim.model, maxgeom=10)
    _draw_goal(scene, player.goal_box())
    assert scene.ngeom == 1 and np.allclose(scene.geoms[0].pos, centre)
    stream = RobotStream(player.sim.model, app_id="t", path=str(tmp_path / "p.rrd"))
    stream.log(player.sim.datas[0], 0.0, command=[0, 0, 0], lin_vel_b=np.zeros(3), ang_vel_b=np.zeros(3),
               goal_box=player.goal_box())
    stream.close()
    assert "/world/goal" in {c.entity_path for c in RrdReader(tmp_path / "p.rrd").stream()}
    velocity = Player(_ZeroPolicy(policy_metadata(_flat_env(1, []), {})), PlayCfg(policy="-"))  # type: ignore[arg-type]
    assert velocity.goal_box() is None


def _rrd_archetypes(path) -> dict:
    """entity path -> the archetype names logged there (static chunks of an .rrd)."""
    from rerun.chunk import RrdReader

    out: dict = {}
    for chunk in RrdReader(path).stream():
        out.setdefault(chunk.entity_path, set()).update(chunk.to_record_batch().schema.names)
    return out


def test_plays_rerun_stream_shows_the_ground_plane_and_a_terrains_height_field_and_boxes(tmp_path):
    """The world body's geoms were skipped: a live stream showed the robot over nothing."""
    import mujoco

    from locomotion.deploy.play import PlayCfg, Player
    from locomotion.deploy.rerun_geoms import RobotStream, geom_archetype
    from locomotion.deploy.scenarios import stairs_terrain
    from locomotion.learn.io.export import policy_metadata
    from terrains import TerrainConfig, TerrainGrid

    import rerun as rr

    meta = policy_metadata(_flat_env(1, []), {})
    flat = Player(_ZeroPolicy(meta), PlayCfg(policy="-"))  # type: ignore[arg-type]
    plane = mujoco.mj_name2id(flat.sim.model, mujoco.mjtObj.mjOBJ_GEOM, "ground")
    RobotStream(flat.sim.model, app_id="t", path=str(tmp_path / "flat.rrd")).close()
    assert f"/world/ground/geom{plane}" in _rrd_archetypes(tmp_path / "flat.rrd")

    terrain = stairs_terrain(meta, 0.12)
    stairs = Player(_ZeroPolicy(meta), PlayCfg(policy="-"), terrain)  # type: ignore[arg-type]
    m = stairs.sim.model
    world = range(m.body_geomadr[0], m.body_geomadr[0] + m.body_geomnum[0])
    RobotStream(m, app_id="t", path=str(tmp_path / "stairs.rrd")).close()
    logged = {p for p in _rrd_archetypes(tmp_path / "stairs.rrd") if p.startswith("/world/ground/")}
    assert logged == {f"/world/ground/geom{g}" for g in world}
    assert sum(m.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX for g in world) == len(terrain.boxes) > 0  # the steps

    slope = TerrainGrid(TerrainConfig.from_dict(dict(num_rows=1, num_cols=1, tile_size_m=4.0, border_m=1.0, seed=7,
                                                    proportions={"random_uniform": 1.0}, difficulty_range=[1.0, 1.0])))
    m = Player(_ZeroPolicy(meta), PlayCfg(policy="-"), slope).sim.model  # type: ignore[arg-type]
    hf = next(g for g in range(m.body_geomnum[0]) if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_HFIELD)
    mesh = geom_archetype(rr, m, hf)
    v = mesh.vertex_positions.as_arrow_array().to_pylist()  # pyright: ignore[reportOptionalMemberAccess]
    v_w = np.asarray(v, float).reshape(-1, 3) + m.geom_pos[hf]  # the world body's geom frame: translated only
    assert v_w[:, 2].max() - v_w[:, 2].min() > 0.05  # random heights (no x-y symmetry), not a flat sheet
    np.testing.assert_allclose(v_w[:, 2], slope.height_at(v_w[:, 0], v_w[:, 1]), atol=1e-4)


def test_a_goal_set_with_the_base_rolled_30_deg_lies_along_its_heading(monkeypatch):
    """G's goal frame came from the quaternion's w and z alone: rolled 30 deg at yaw 60 deg, the goal swung
    3.4 deg (0.18 m at 3 m)."""
    import mujoco

    from locomotion.deploy.play import PlayCfg, Player
    from locomotion.learn.io.export import policy_metadata

    meta = policy_metadata(_flat_env(1, ["task=goal"]), {})
    player = Player(_ZeroPolicy(meta), PlayCfg(policy="-"))  # type: ignore[arg-type]
    sim, d = player.sim, player.sim.datas[0]
    yaw, roll = math.radians(60), math.radians(30)
    q_yaw, q_roll, q = np.zeros(4), np.zeros(4), np.zeros(4)
    mujoco.mju_axisAngle2Quat(q_yaw, [0, 0, 1], yaw)
    mujoco.mju_axisAngle2Quat(q_roll, [1, 0, 0], roll)
    mujoco.mju_mulQuat(q, q_yaw, q_roll)  # yaw, then roll about the base's own x
    b = sim.index.base_qpos_adr
    d.qpos[b : b + 3], d.qpos[b + 3 : b + 7] = [1.0, -2.0, 0.3], q
    mujoco.mj_forward(sim.model, d)
    sim.state = sim.robots.read()
    monkeypatch.setattr(sim, "step", lambda command: np.zeros(sim.n, bool))  # the pose stays as set
    player.press(ord("G"))
    player.tick()
    expected = np.array([1.0, -2.0]) + 3.0 * np.array([math.cos(yaw), math.sin(yaw)])
    np.testing.assert_allclose(sim.goal_w[0], expected, atol=1e-9)
