"""A user's evaluation scenario by dotted path: `evaluate scenario=my_pkg.my_scenario` runs the module's
evaluate() on the loaded policy and prints its format_table(), as the shipped scenarios do."""

import json
import sys

import pytest
from omegaconf import OmegaConf

from locomotion import pretrained
from locomotion.errors import ConfigError
from locomotion.eval import evaluate_checkpoint
from locomotion.eval.config import EvaluateCfg, validate_evaluate

SCENARIO = '''
import torch
from locomotion.env import LocomotionEnv


def evaluate(policy, train_cfg, cfg):
    train_cfg.num_envs = cfg.envs_per_command
    env = LocomotionEnv(train_cfg)
    obs = env.get_observations()
    heights = []
    with torch.no_grad():
        for _ in range(50):
            obs, _, _, _ = env.step(policy(obs))
            heights.append(env.sim.qpos[:, 2].mean().item())
    return {"scenario": "standing_height", "summary": {"base_height_m": sum(heights) / len(heights)}}


def format_table(result):
    return f"base height {result['summary']['base_height_m']:.3f} m"
'''


@pytest.fixture
def scenario_module(tmp_path, monkeypatch):
    (tmp_path / "my_pkg").mkdir()
    (tmp_path / "my_pkg" / "__init__.py").write_text("")
    (tmp_path / "my_pkg" / "standing.py").write_text(SCENARIO)
    monkeypatch.syspath_prepend(str(tmp_path))
    yield "my_pkg.standing"
    for m in ("my_pkg.standing", "my_pkg"):
        sys.modules.pop(m, None)


def test_a_user_scenario_runs_on_the_loaded_policy_and_writes_its_json(scenario_module, tmp_path, caplog):
    ckpt = pretrained.checkpoint("go1_flat")
    out = tmp_path / "result.json"
    cfg = EvaluateCfg(checkpoint=str(ckpt), scenario=scenario_module, envs_per_command=2, output_json=str(out))
    validate_evaluate(OmegaConf.structured(cfg))
    with caplog.at_level("INFO"):
        result = evaluate_checkpoint(ckpt, cfg)
    assert 0.2 < result["summary"]["base_height_m"] < 0.4  # the shipped Go1 policy stands at its walking height
    assert json.loads(out.read_text())["summary"] == result["summary"]
    assert "base height" in caplog.text


@pytest.mark.parametrize(
    ("name", "says"),
    [
        ("stairs", "unknown scenario 'stairs'; known: velocity_grid"),
        ("no_such_pkg.scenario", "cannot import it"),
        ("torch.nn", r"needs evaluate\(\) and format_table\(\); lacks"),
    ],
)
def test_a_bad_scenario_is_refused_in_one_line(name, says):
    cfg = EvaluateCfg(checkpoint=str(pretrained.checkpoint("go1_flat")), scenario=name)
    with pytest.raises(ConfigError, match=says) as e:
        validate_evaluate(OmegaConf.structured(cfg))
    assert "\n" not in str(e.value)
