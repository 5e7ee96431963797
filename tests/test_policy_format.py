"""The export format (locomotion-policy/2): every shipped export follows deploy/policy_schema.json and carries
the hashes of the robot it was trained on; a reader refuses another format, a broken field and another model
file in one line; and every shipped export runs in `sim2sim` (its own task) without a fall for a few steps."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import onnx
import pytest

from locomotion.deploy.policy import FORMAT, METADATA_KEY
from locomotion.deploy.robot_files import asset_files, check_model, model_hashes, sha256
from locomotion.deploy.schema import policy_schema, problem
from locomotion.errors import ConfigError

ROOT = Path(__file__).resolve().parent.parent
EXPORTS = sorted((ROOT / "pretrained").glob("*/exported/*.json"))


def _onnx_meta(path: Path) -> dict:
    props = {p.key: p.value for p in onnx.load(str(path)).metadata_props}
    return json.loads(props[METADATA_KEY])


def test_every_shipped_export_is_format_2_follows_the_schema_and_names_its_robots_files():
    assert len(EXPORTS) == len([d for d in (ROOT / "pretrained").iterdir() if (d / "config.yaml").is_file()])
    try:
        import jsonschema  # only where it is installed: the hand-written check below is the one that must pass
    except ImportError:
        jsonschema = None
    for path in EXPORTS:
        meta = json.loads(path.read_text())
        assert meta["format"] == FORMAT == "locomotion-policy/2", path
        assert problem(meta, policy_schema()) is None, (path, problem(meta, policy_schema()))
        if jsonschema is not None:
            jsonschema.validate(meta, policy_schema())
        assert _onnx_meta(path.with_suffix(".onnx")) == meta, f"{path}: the ONNX model's metadata differs"
        mjcf = ROOT / "robots" / meta["robot"]["mjcf"]
        assert meta["robot"]["mjcf_sha256"] == sha256(mjcf), path
        check_model(meta["robot"], mjcf)


def test_the_schema_check_names_the_first_broken_field():
    meta = json.loads((ROOT / "pretrained/go1_flat/exported/policy.json").read_text())
    schema = policy_schema()
    del meta["robot"]["mjcf_sha256"]
    assert problem(meta, schema) == "robot: lacks mjcf_sha256"
    meta["robot"]["mjcf_sha256"] = "not a hash"
    assert problem(meta, schema) == "robot.mjcf_sha256: 'not a hash' does not match ^[0-9a-f]{64}$"
    meta["robot"]["mjcf_sha256"] = "0" * 64
    meta["observation"]["terms"][2]["dim"] = "3"
    assert problem(meta, schema) == 'observation.terms[2].dim: str "3", expected integer'
    meta["observation"]["terms"][2]["dim"] = 3
    meta["action"]["kind"] = "teleport"
    assert problem(meta, schema).startswith("action.kind: 'teleport' is not one of joint_position")


def _sim2sim(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "locomotion.deploy.sim2sim", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)


def _one_error_line(p: subprocess.CompletedProcess, *parts: str) -> str:
    lines = [line for line in p.stderr.splitlines() if line.strip()]
    assert p.returncode == 2 and len(lines) == 1, p.stderr[-2000:]
    for s in ("error: ", *parts):
        assert s in lines[0], lines[0]
    return lines[0]


def _bare_copy(tmp_path: Path, meta: dict) -> Path:
    """go1_flat's model without its embedded metadata, meta as the policy.json beside it."""
    model = onnx.load(str(ROOT / "pretrained/go1_flat/exported/policy.onnx"))
    del model.metadata_props[:]
    out = tmp_path / "policy.onnx"
    onnx.save(model, str(out))
    out.with_suffix(".json").write_text(json.dumps(meta))
    return out


def test_a_reader_refuses_another_format_and_a_broken_field_in_one_line(tmp_path):
    meta = json.loads((ROOT / "pretrained/go1_flat/exported/policy.json").read_text())
    for fmt in ("locomotion-policy/1", "locomotion-policy/3"):
        path = _bare_copy(tmp_path, {**meta, "format": fmt})
        _one_error_line(_sim2sim(f"policy={path}"), f"metadata format '{fmt}', this runner reads '{FORMAT}'",
                        "export-policy checkpoint=")
    broken = json.loads(json.dumps(meta))
    broken["physics"]["cone"] = "round"
    _one_error_line(_sim2sim(f"policy={_bare_copy(tmp_path, broken)}"),
                    "breaks deploy/policy_schema.json at physics.cone: 'round' is not one of pyramidal")


def test_a_policy_on_another_model_file_is_refused_naming_the_file_and_both_hashes(tmp_path):
    meta = json.loads((ROOT / "pretrained/go1_flat/exported/policy.json").read_text())
    xml = (ROOT / "robots/go1/go1.xml").read_text()
    changed = tmp_path / "go1.xml"
    changed.write_text(xml.replace('name="trunk"', 'name="trunk" ', 1))  # one byte more: another file
    assert changed.read_text() != xml
    path = _bare_copy(tmp_path, {**meta, "robot": {**meta["robot"], "mjcf": str(changed)}})
    line = _one_error_line(_sim2sim(f"policy={path}", "envs_per_command=1"), str(changed))
    assert sha256(changed) in line and meta["robot"]["mjcf_sha256"] in line
    # the same file given on purpose (another model of the robot) runs
    ok = _sim2sim(f"policy={path}", f"mjcf={changed}", "envs_per_command=1", "episode_length_s=0.2", "settle_s=0.1",
                  f"output_json={tmp_path / 'out.json'}")
    assert ok.returncode == 0, ok.stderr[-2000:]


def test_an_mjcfs_included_files_and_assets_are_hashed_and_checked(tmp_path):
    (tmp_path / "meshes").mkdir()
    (tmp_path / "meshes/foot.stl").write_bytes(b"solid foot\nendsolid foot\n")
    (tmp_path / "parts.xml").write_text('<mujoco><asset><mesh name="foot" file="foot.stl"/></asset></mujoco>')
    robot = tmp_path / "robot.xml"
    robot.write_text('<mujoco><compiler meshdir="meshes"/><include file="parts.xml"/><worldbody/></mujoco>')
    assert sorted(asset_files(robot)) == ["meshes/foot.stl", "parts.xml"]
    hashes = model_hashes(robot)
    check_model(hashes, robot)
    (tmp_path / "meshes/foot.stl").write_bytes(b"solid foot2\nendsolid foot2\n")
    with pytest.raises(ConfigError, match=r"foot.stl: sha256 [0-9a-f]{64}, the policy was trained on"):
        check_model(hashes, robot)
    (tmp_path / "meshes/foot.stl").unlink()
    with pytest.raises(ConfigError, match="names foot.stl \\(mesh\\), not found"):
        check_model(hashes, robot)


@pytest.mark.parametrize("export", EXPORTS, ids=[p.parts[-3] for p in EXPORTS])
def test_every_shipped_export_runs_its_own_task_in_sim2sim(export, tmp_path):
    """A very short run of each: the velocity grid (1 robot a command), a goal policy's goals, a direction
    policy's bits; nobody falls in the first second."""
    from locomotion.deploy import sim2sim

    onnx_path = export.with_suffix(".onnx")
    cfg = sim2sim.Sim2SimCfg(policy=str(onnx_path), envs_per_command=1, episode_length_s=1.0, settle_s=0.2,
                             goal_time_limit_s=1.0, goal_directions=2, output_json=str(tmp_path / "out.json"))
    result = sim2sim.run(cfg)
    meta = json.loads(export.read_text())
    want = "goal" if meta["command"]["goal"] else "directions" if meta["command"]["directions"] else "velocity_grid"
    assert cfg.scenario == want
    assert result["rows"] and all(r["fall_rate"] == 0.0 for r in result["rows"]), result["rows"]
    if want == "directions":
        assert all(r["progress_m"] > 0.05 for r in result["rows"]), result["rows"]  # each bit walks its way


def test_a_velocity_scenario_on_a_goal_policy_is_refused_in_one_line():
    _one_error_line(_sim2sim("pretrained=aliengo_goal", "scenario=velocity_grid"),
                    "scenario: velocity_grid scores velocity commands, and this is a goal policy", "scenario=goal")
    _one_error_line(_sim2sim("pretrained=go1_flat", "scenario=goal"), "goal needs a goal policy")


def test_the_goal_scenario_reaches_aliengos_goals():
    """aliengo_goal's own task in plain MuJoCo: 3 m goals in 4 bearings reached within 10 s, no falls."""
    from locomotion.deploy import sim2sim

    cfg = sim2sim.Sim2SimCfg(pretrained="aliengo_goal", envs_per_command=4, goal_directions=4,
                             output_json=os.devnull)
    (row,) = sim2sim.run(cfg)["rows"]
    assert row["success_rate"] == 1.0 and row["fall_rate"] == 0.0 and row["time_to_goal_s"] < 10.0
    assert row["path_over_straight"] < 1.5  # it walks to the goal, not around
