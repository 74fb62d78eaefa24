"""The specialist-to-unified MLP baseline (paper Table 1): the same observation as the flow policy
(proprioception, command, flattened history), one deterministic action, MSE to the expert."""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import torch
from torch import nn

from omx_lib.policy.flow import mlp
from omx_lib.robot import g1
from omx_lib.sim.obs_layout import COMMAND_DIM, HISTORY_STEPS, PROPRIO_DIM


@dataclass(frozen=True)
class MlpPolicyConfig:
    proprio_dim: int = PROPRIO_DIM
    command_dim: int = COMMAND_DIM
    history_steps: int = HISTORY_STEPS
    action_dim: int = g1.NUM_JOINTS
    hidden: tuple[int, ...] = (512, 512, 512)

    @property
    def input_dim(self) -> int:
        return self.proprio_dim * (1 + self.history_steps) + self.command_dim


def matched_hidden(cfg: MlpPolicyConfig, target_params: int, depth: int) -> tuple[int, ...]:
    """Equal widths for `depth` hidden layers whose parameter count is closest to `target_params`."""

    def count(width: int) -> int:
        dims = [cfg.input_dim, *([width] * depth), cfg.action_dim]
        return sum((a + 1) * b for a, b in itertools.pairwise(dims))

    width = min(range(8, 8193, 8), key=lambda w: abs(count(w) - target_params))
    return (width,) * depth


class MlpPolicy(nn.Module):
    def __init__(self, cfg: MlpPolicyConfig) -> None:
        super().__init__()
        self.cfg = cfg
        self.net = mlp(cfg.input_dim, cfg.hidden, cfg.action_dim, nn.ELU)

    def forward(self, proprio: torch.Tensor, command: torch.Tensor, history: torch.Tensor) -> torch.Tensor:
        return self.net(torch.cat([proprio, command, history.flatten(1)], dim=-1))

    def loss(
        self, proprio: torch.Tensor, command: torch.Tensor, history: torch.Tensor, expert_action: torch.Tensor
    ) -> torch.Tensor:
        return torch.mean((self(proprio, command, history) - expert_action) ** 2)

    def act(self, proprio: torch.Tensor, command: torch.Tensor, history: torch.Tensor) -> torch.Tensor:
        return self(proprio, command, history)
