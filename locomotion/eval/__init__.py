"""Evaluation: a checkpoint on the velocity grid (velocity_grid.py) or a terrain scenario (scenarios.py),
as a table and a JSON file. `evaluate` (apps/evaluate.py) is this package's command line."""

from __future__ import annotations

import dataclasses
import json
import logging
from pathlib import Path

from locomotion.eval import goal, scenarios
from locomotion.eval import velocity_grid as vg
from locomotion.eval.config import EvaluateCfg
from locomotion.learn.io.policy import load_checkpoint
from locomotion.terms.randomization import RandomizationCfg

log = logging.getLogger(__name__)


def evaluate_checkpoint(checkpoint, cfg: EvaluateCfg | None = None, **settings) -> dict:
    """Evaluate one checkpoint; cfg (default: the schema's defaults) with `settings` replacing its fields,
    e.g. evaluate_checkpoint(path, envs_per_command=8, scenario="stairs_up"). Prints the table and writes
    the JSON (output_json, default <run dir>/eval_<scenario>.json)."""
    cfg = dataclasses.replace(cfg or EvaluateCfg(checkpoint=str(checkpoint)), checkpoint=str(checkpoint), **settings)
    policy, train_cfg = load_checkpoint(checkpoint, stochastic=cfg.stochastic)
    if cfg.scenario == "velocity_grid":
        # nominal physics unless physics=training (the policy's own randomization, pushes included)
        rz = train_cfg.randomization if cfg.physics == "training" else RandomizationCfg(name="nominal")
        result = vg.grid_from_cfg(policy, train_cfg, cfg, randomization=rz)
        result["summary"]["physics"] = "training" if cfg.physics == "training" else "nominal"
        table = vg.format_table(result)
    elif cfg.scenario == "directions":
        from locomotion.eval import directions

        result = directions.evaluate_directions(policy, train_cfg, cfg)
        table = directions.format_table(result)
    elif cfg.scenario == "dynamics":
        from locomotion.eval import dynamics

        result = dynamics.evaluate_dynamics(policy, train_cfg, cfg)
        table = dynamics.format_table(result)
    elif cfg.scenario == "robustness":
        from locomotion.eval import robustness

        result = robustness.evaluate_robustness(policy, train_cfg, cfg)
        table = robustness.format_table(result)
    elif cfg.scenario == "episodes":
        from locomotion.eval import episodes

        result = episodes.evaluate_episodes(policy, train_cfg, cfg)
        table = episodes.format_table(result)
    else:
        result = scenarios.evaluate_scenario(policy, train_cfg, cfg.scenario, cfg=cfg)
        table = goal.format_table(result) if cfg.scenario == "goal" else scenarios.format_table(result)
    result["checkpoint"] = str(checkpoint)
    result["stochastic"] = cfg.stochastic
    log.info(table)
    out = result_path(checkpoint, cfg)
    out.write_text(json.dumps(result, indent=2))
    log.info(f"wrote {out}")
    return result


def result_path(checkpoint, cfg: EvaluateCfg) -> Path:
    """Where evaluate writes its JSON: output_json, or eval_<scenario>.json beside the checkpoint (a shipped
    policy's: under outputs/pretrained/<name>/)."""
    from locomotion.pretrained import output_dir

    return Path(cfg.output_json or output_dir(checkpoint) / f"eval_{cfg.scenario}.json")
