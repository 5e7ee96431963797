"""Ship a trained checkpoint as pretrained/<name>/: the checkpoint without its optimizer state, its run's
config.yaml, its export (policy/student .onnx + .json, TorchScript), its evaluation JSONs and a card.json
(what it does, the command that trained it, the numbers).

  python benchmarks/package_pretrained.py outputs/<run>/model_<it>.pt go1_flat \
      --trained-with "train max_time_min=20 seed=0" --about "Go1 walking on flat ground, joystick commands"
  python benchmarks/package_pretrained.py ... --scenarios stairs_up stairs_down blocks   # terrain policies

The evaluations run here with the defaults of `evaluate` (physics=both for the scenarios, 5 layouts).
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import torch

from locomotion.eval import evaluate_checkpoint
from locomotion.learn.io import checkpoints
from locomotion.apps.export_policy import export_checkpoint
from locomotion.pretrained import PRETRAINED_DIR


def package(
    checkpoint: str, name: str, *, trained_with: str, about: str, scenarios: list[str], envs: int, evals: list[str]
) -> Path:
    """evals: evaluation JSONs already made for this checkpoint (copied, and summarized on the card)."""
    src = Path(checkpoint)
    out = PRETRAINED_DIR / name
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    ckpt = checkpoints.read_checkpoint(src)
    ckpt.pop("optimizer_state_dict", None)
    dst = out / src.name
    torch.save(ckpt, dst)
    shutil.copy(src.parent / "config.yaml", out / "config.yaml")
    paths = export_checkpoint(dst, out / "exported")
    numbers = {}
    for f in evals:
        shutil.copy(f, out / Path(f).name)
        numbers[Path(f).stem] = _summary(json.loads(Path(f).read_text()))
    for scenario in ["velocity_grid", *scenarios] if not evals else scenarios:
        result = evaluate_checkpoint(
            dst, scenario=scenario, envs_per_command=envs, output_json=str(out / f"eval_{scenario}.json")
        )
        numbers[scenario] = _summary(result)
    card = {
        "name": name,
        "about": about,
        "trained_with": trained_with,
        "source": str(src),
        "iteration": int(ckpt.get("iter", -1)),
        "export": {k: str(Path(v).relative_to(out)) for k, v in paths.items()},
        "evaluation": numbers,
    }
    (out / "card.json").write_text(json.dumps(card, indent=2) + "\n")
    print(json.dumps(card, indent=2))
    return out


def _summary(result: dict):
    if "results" in result:  # eval_scenarios.py's file: every scenario
        return {k: _summary(v) for k, v in result["results"].items()}
    keys = ("row", "physics", "success_rate", "fall_rate", "progress_m", "lin_vel_error_m_s")
    return result.get("summary") or [{k: r.get(k) for k in keys if k in r} for r in result["rows"]]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("checkpoint")
    p.add_argument("name")
    p.add_argument("--trained-with", required=True, help="the command that trained it")
    p.add_argument("--about", required=True, help="one line: what the policy does")
    p.add_argument("--scenarios", nargs="*", default=[], help="terrain scenarios to evaluate besides the grid")
    p.add_argument("--envs", type=int, default=32, help="robots per command / row")
    p.add_argument("--evals", nargs="*", default=[], help="evaluation JSONs to ship instead of evaluating here")
    a = p.parse_args()
    package(
        a.checkpoint,
        a.name,
        trained_with=a.trained_with,
        about=a.about,
        scenarios=a.scenarios,
        envs=a.envs,
        evals=a.evals,
    )


if __name__ == "__main__":
    main()
