"""Evaluation: a checkpoint on the velocity grid (velocity_grid.py) or a terrain scenario (scenarios.py),
as a table and a JSON file. `evaluate` (apps/evaluate.py) is this package's command line."""

from __future__ import annotations

import dataclasses
import importlib
import json
import logging
from collections.abc import Callable
from pathlib import Path

from locomotion.eval import scenarios
from locomotion.eval import velocity_grid as vg
from locomotion.eval.config import SCENARIOS, EvaluateCfg, user_scenario
from locomotion.learn.io.policy import load_checkpoint
from locomotion.terms.randomization import RandomizationCfg

log = logging.getLogger(__name__)


def evaluate_checkpoint(checkpoint, cfg: EvaluateCfg | None = None, **settings) -> dict:
    """Evaluate one checkpoint; cfg (default: the schema's defaults) with `settings` replacing its fields,
    e.g. evaluate_checkpoint(path, envs_per_command=8, scenario="stairs_up"). Prints the table and writes
    the JSON (output_json, default <run dir>/eval_<scenario>.json)."""
    cfg = dataclasses.replace(cfg or EvaluateCfg(checkpoint=str(checkpoint)), checkpoint=str(checkpoint), **settings)
    policy, train_cfg = load_checkpoint(checkpoint, stochastic=cfg.stochastic)
    evaluate, format_table = scenario_functions(cfg.scenario)
    result = evaluate(policy, train_cfg, cfg)
    table = format_table(result)
    result["checkpoint"] = str(checkpoint)
    result["stochastic"] = cfg.stochastic
    log.info(table)
    out = result_path(checkpoint, cfg)
    out.write_text(json.dumps(result, indent=2))
    log.info(f"wrote {out}")
    return result


def _velocity_grid(policy, train_cfg, cfg: EvaluateCfg) -> dict:
    # nominal physics unless physics=training (the policy's own randomization, pushes included)
    rz = train_cfg.randomization if cfg.physics == "training" else RandomizationCfg(name="nominal")
    result = vg.grid_from_cfg(policy, train_cfg, cfg, randomization=rz)
    result["summary"]["physics"] = "training" if cfg.physics == "training" else "nominal"
    return result


def _terrain(policy, train_cfg, cfg: EvaluateCfg) -> dict:
    return scenarios.evaluate_scenario(policy, train_cfg, cfg.scenario, cfg=cfg)


# scenario -> (module, its evaluate function); each module's format_table prints the result. A terrain
# scenario (stairs, blocks, push, ...) is any other name of config.SCENARIOS; a user's is a module's dotted path.
_FUNCTIONS = {
    "velocity_grid": ("locomotion.eval.velocity_grid", _velocity_grid),
    "directions": ("locomotion.eval.directions", "evaluate_directions"),
    "dynamics": ("locomotion.eval.dynamics", "evaluate_dynamics"),
    "robustness": ("locomotion.eval.robustness", "evaluate_robustness"),
    "episodes": ("locomotion.eval.episodes", "evaluate_episodes"),
    "goal": ("locomotion.eval.goal", _terrain),
}


def scenario_functions(scenario: str) -> tuple[Callable[..., dict], Callable[[dict], str]]:
    """The scenario's (evaluate(policy, train_cfg, cfg) -> dict, format_table(result) -> str)."""
    if scenario not in SCENARIOS:
        module = user_scenario(scenario)
        return module.evaluate, module.format_table
    module_name, evaluate = _FUNCTIONS.get(scenario, ("locomotion.eval.scenarios", _terrain))
    module = importlib.import_module(module_name)
    return (getattr(module, evaluate) if isinstance(evaluate, str) else evaluate), module.format_table


def result_path(checkpoint, cfg: EvaluateCfg) -> Path:
    """Where evaluate writes its JSON: output_json, or eval_<scenario>.json beside the checkpoint (a shipped
    policy's: under outputs/pretrained/<name>/)."""
    from locomotion.pretrained import output_dir

    return Path(cfg.output_json or output_dir(checkpoint) / f"eval_{cfg.scenario}.json")
