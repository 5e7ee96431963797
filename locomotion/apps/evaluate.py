"""`evaluate`: a checkpoint on the velocity grid or a terrain scenario (locomotion/eval/).

    evaluate checkpoint=outputs/<run>/model_199.pt [envs_per_command=32]
    evaluate checkpoint=... scenario=stairs_up step_heights_m=[0.12]

Prints a table and writes it as JSON beside the checkpoint (output_json=...).
"""

from __future__ import annotations

import torch
from omegaconf import DictConfig

from locomotion.apps._cli import run
from locomotion.envcfg import to_typed
from locomotion.eval.config import validate_evaluate


def evaluate(cfg: DictConfig) -> dict:
    from locomotion.eval import evaluate_checkpoint

    torch.set_num_threads(int(cfg.torch_threads))
    typed = to_typed(cfg)
    return evaluate_checkpoint(typed.checkpoint, typed)


def main():
    run("evaluate", evaluate, validate_evaluate)


if __name__ == "__main__":
    main()
