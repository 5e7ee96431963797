"""Seed 003's parallel branch of the policy (section 5.3): beside the actor's main hidden layers a small side
branch (20 neurons per layer in the seed) from the same input to the same output; one branch learns, the other
is frozen (in simulation the side is frozen; to adapt to a changed world the main is frozen and the side learns).

Built as one MLP whose hidden layer k is main_k + width units wide, with the weights between the branches held
at zero: the same function as two branches summed at the output, and a plain MLP for export and deployment. A
gradient mask per parameter keeps the frozen branch and the zero blocks where they are, and Adam's momentum
there is cleared after a checkpoint is loaded (a zero gradient then moves nothing). A fresh actor starts with
the side branch's output weights at zero (ours: the seed does not say how its branch started), so a frozen
side branch adds nothing until it is trained.
"""

from __future__ import annotations

import torch
from torch import nn

BRANCHES = ("main", "side")


def actor_dims(algo) -> list[int]:
    """The actor's hidden widths: the main branch's (algo.actor_hidden_dims) plus the side branch's."""
    width = algo.sac_options.side_branch_width
    return [int(h) + (int(width) if width else 0) for h in algo.actor_hidden_dims]


def _masks(actor, main_dims: list[int], train: str) -> list[tuple[torch.Tensor, torch.Tensor, torch.Tensor]]:
    """(parameter, trainable mask, structural mask) for the hidden layers, mu and log_std."""
    hidden = [m for m in actor.latent_pi if isinstance(m, nn.Linear)]
    out: list[tuple[torch.Tensor, torch.Tensor, torch.Tensor]] = []
    for i, layer in enumerate(hidden):
        rows_main = torch.arange(layer.out_features) < main_dims[i]
        if i == 0:
            struct = torch.ones_like(layer.weight, dtype=torch.bool)
        else:
            cols_main = torch.arange(layer.in_features) < main_dims[i - 1]
            struct = rows_main[:, None] == cols_main[None, :]
        rows = rows_main if train == "main" else ~rows_main
        out.append((layer.weight, struct & rows[:, None], struct))
        out.append((layer.bias, rows, torch.ones_like(rows)))
    for head in (actor.mu, actor.log_std):
        cols_main = torch.arange(head.in_features) < main_dims[-1]
        cols = cols_main if train == "main" else ~cols_main
        out.append((head.weight, cols[None, :].expand_as(head.weight).clone(), torch.ones_like(head.weight).bool()))
        out.append(
            (
                head.bias,
                torch.full_like(head.bias, train == "main", dtype=torch.bool),
                torch.ones_like(head.bias).bool(),
            )
        )
    return out


def _masked(mask: torch.Tensor):
    return lambda grad: grad * mask


class SideBranch:
    def __init__(self, actor, algo):
        self.main_dims = [int(h) for h in algo.actor_hidden_dims]
        self.width = int(algo.sac_options.side_branch_width)
        self.masks = _masks(actor, self.main_dims, algo.sac_options.train_branch)
        with torch.no_grad():
            for p, _, struct in self.masks:
                p[~struct] = 0.0
            for head in (actor.mu, actor.log_std):  # a fresh side branch adds nothing
                head.weight[:, self.main_dims[-1] :] = 0.0
        for p, train, _ in self.masks:
            p.register_hook(_masked(train.float()))

    @torch.no_grad()
    def settle(self, optimizer: torch.optim.Optimizer) -> None:
        """Clear Adam's momentum on every frozen entry (after a checkpoint's optimizer state is loaded)."""
        for p, train, _ in self.masks:
            state = optimizer.state.get(p, {})
            if "exp_avg" in state:
                state["exp_avg"].mul_(train.float())
