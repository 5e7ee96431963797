"""Export a trained policy, observation normalizer included, as TorchScript and ONNX (dynamic batch)."""

from __future__ import annotations

import copy
from pathlib import Path

import torch


class _Policy(torch.nn.Module):
    """obs (B, D) -> deterministic actions (B, A): normalizer, MLP, mean head."""

    def __init__(self, actor):
        super().__init__()
        # only these two: the distribution holds non-leaf tensors from the last update
        self.normalizer = copy.deepcopy(actor.obs_normalizer).cpu().eval()
        self.mlp = copy.deepcopy(actor.mlp).cpu().eval()

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.mlp(self.normalizer(obs))


def export_policy(actor, obs_dim: int, out_dir: str | Path) -> dict:
    """Writes policy.pt (TorchScript) and policy.onnx (input 'obs' [batch, D], output 'actions')."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    module = _Policy(actor)
    torch.jit.script(module).save(str(out / "policy.pt"))
    dummy = torch.zeros(1, obs_dim)
    torch.onnx.export(
        module,
        (dummy,),
        str(out / "policy.onnx"),
        input_names=["obs"],
        output_names=["actions"],
        dynamic_axes={"obs": {0: "batch"}, "actions": {0: "batch"}},
        opset_version=17,
        dynamo=False,
    )
    return {"torchscript": str(out / "policy.pt"), "onnx": str(out / "policy.onnx")}
