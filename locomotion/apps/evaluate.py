"""`evaluate`: a checkpoint on the velocity grid or a terrain scenario (locomotion/eval/).

    evaluate checkpoint=outputs/<run>/model_199.pt [envs_per_command=32]
    evaluate checkpoint=... scenario=stairs_up step_heights_m=[0.12]

Prints a table and writes it as JSON beside the checkpoint (output_json=...), with the run's log of the
same name.
"""

from __future__ import annotations

import torch
from omegaconf import DictConfig

from locomotion.apps._cli import announce, keep_log_beside, run
from locomotion.envcfg import to_typed
from locomotion.eval.config import validate_evaluate


def evaluate(cfg: DictConfig) -> dict:
    from locomotion.eval import evaluate_checkpoint, result_path

    torch.set_num_threads(int(cfg.torch_threads))
    typed = to_typed(cfg)
    log = keep_log_beside(result_path(typed.checkpoint, typed))  # eval_<scenario>.log beside its .json
    result = evaluate_checkpoint(typed.checkpoint, typed)
    announce(f"results: {result_path(typed.checkpoint, typed)}" + (f", log: {log}" if log else ""))
    return result


def main():
    run("evaluate", evaluate, validate_evaluate)


if __name__ == "__main__":
    main()
