"""The flow-matching policy (paper appendix "Flow matching policy training", Alg. 1).

State encoder: proprioception and command each become one token, each of the `history_steps` past
proprioceptive states one token (a dedicated 2x256 ReLU MLP per group), a Transformer encoder over
the tokens, mean pooling and a linear projection to the state embedding (width `embed_dim`).
Velocity head: [state embedding, linear action embedding, sinusoidal time embedding] (3 x
`embed_dim`) -> MLP -> v(a_t, t, o). Training: a_t = (1 - t) a_expert + t eps, t ~ Beta(alpha, beta),
loss |v - (eps - a_expert)|^2. Sampling: Euler from t = 1 (noise) to t = 0 in `euler_steps` steps.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import torch
from torch import nn

from omx_lib.robot import g1
from omx_lib.sim.obs_layout import COMMAND_DIM, HISTORY_STEPS, PROPRIO_DIM


@dataclass(frozen=True)
class FlowPolicyConfig:
    proprio_dim: int = PROPRIO_DIM
    command_dim: int = COMMAND_DIM
    history_steps: int = HISTORY_STEPS
    action_dim: int = g1.NUM_JOINTS
    token_mlp: tuple[int, ...] = (128, 128)  # paper: (256, 256); the last is the token width
    transformer_layers: int = 1  # not in the paper
    transformer_heads: int = 4  # not in the paper
    embed_dim: int = 256  # paper: 1024
    head_mlp: tuple[int, ...] = (512, 512)  # paper: (2048, 2048, 2048)
    euler_steps: int = 5  # D
    time_beta_alpha: float = 1.5  # t ~ Beta(alpha, beta); the paper gives no values
    time_beta_beta: float = 1.0


# The paper's sizes; layers and heads of the Transformer are not given there (ours). The default
# above is the small CPU preset: narrower tokens and one layer train ~8x faster on two cores.
PAPER_FLOW = FlowPolicyConfig(
    token_mlp=(256, 256), embed_dim=1024, head_mlp=(2048, 2048, 2048), transformer_layers=4, transformer_heads=8
)


def mlp(in_dim: int, hidden: tuple[int, ...], out_dim: int | None, activation: type[nn.Module] = nn.ReLU) -> nn.Sequential:
    """Linear + activation per hidden width, then a plain linear layer to `out_dim` (if given)."""
    layers: list[nn.Module] = []
    width = in_dim
    for h in hidden:
        layers += [nn.Linear(width, h), activation()]
        width = h
    if out_dim is not None:
        layers.append(nn.Linear(width, out_dim))
    return nn.Sequential(*layers)


def sinusoidal_embedding(t: torch.Tensor, dim: int, max_period: float = 1000.0) -> torch.Tensor:
    """(B,) flow times in [0, 1] -> (B, dim) [sin, cos] features at geometric frequencies 1..max_period."""
    half = dim // 2
    freqs = torch.exp(torch.arange(half, device=t.device, dtype=torch.float32) * (-math.log(max_period) / max(half - 1, 1)))
    angles = t[:, None] * max_period * freqs[None]
    return torch.cat([torch.sin(angles), torch.cos(angles)], dim=-1)


def euler_sample(velocity: Callable[[torch.Tensor, torch.Tensor], torch.Tensor], noise: torch.Tensor, steps: int) -> torch.Tensor:
    """Integrate da/dt = v(a, t) from t = 1 (a = noise) to t = 0 with `steps` forward-Euler steps."""
    a = noise
    for k in range(steps):
        t = torch.full((noise.shape[0],), 1.0 - k / steps, device=noise.device, dtype=noise.dtype)
        a = a - velocity(a, t) / steps
    return a


class StateEncoder(nn.Module):
    def __init__(self, cfg: FlowPolicyConfig) -> None:
        super().__init__()
        token = cfg.token_mlp[-1]
        self.cfg = cfg
        self.proprio = mlp(cfg.proprio_dim, cfg.token_mlp, None)
        self.command = mlp(cfg.command_dim, cfg.token_mlp, None)
        self.history = mlp(cfg.proprio_dim, cfg.token_mlp, None)
        self.position = nn.Parameter(torch.zeros(cfg.history_steps + 2, token))
        layer = nn.TransformerEncoderLayer(
            token, cfg.transformer_heads, dim_feedforward=2 * token, dropout=0.0, batch_first=True, norm_first=True
        )
        self.encoder = nn.TransformerEncoder(layer, cfg.transformer_layers, enable_nested_tensor=False)
        self.project = nn.Linear(token, cfg.embed_dim)

    def forward(self, proprio: torch.Tensor, command: torch.Tensor, history: torch.Tensor) -> torch.Tensor:
        """(B, P), (B, C), (B, H, P) -> (B, embed_dim)."""
        tokens = torch.cat([self.proprio(proprio)[:, None], self.command(command)[:, None], self.history(history)], dim=1)
        return self.project(self.encoder(tokens + self.position).mean(dim=1))


class FlowPolicy(nn.Module):
    def __init__(self, cfg: FlowPolicyConfig) -> None:
        super().__init__()
        self.cfg = cfg
        self.encoder = StateEncoder(cfg)
        self.action_embed = nn.Linear(cfg.action_dim, cfg.embed_dim)
        self.head = mlp(3 * cfg.embed_dim, cfg.head_mlp, cfg.action_dim)

    def velocity(self, state_embedding: torch.Tensor, action: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        time = sinusoidal_embedding(t, self.cfg.embed_dim)
        return self.head(torch.cat([state_embedding, self.action_embed(action), time], dim=-1))

    def loss(
        self, proprio: torch.Tensor, command: torch.Tensor, history: torch.Tensor, expert_action: torch.Tensor
    ) -> torch.Tensor:
        """Flow-matching loss |v(a_t, t, o) - (eps - a_expert)|^2, mean over batch and action dims."""
        b, dev = expert_action.shape[0], expert_action.device
        alpha = torch.tensor(self.cfg.time_beta_alpha, device=dev)
        t = torch.distributions.Beta(alpha, torch.tensor(self.cfg.time_beta_beta, device=dev)).sample((b,))
        eps = torch.randn_like(expert_action)
        a_t = (1 - t[:, None]) * expert_action + t[:, None] * eps
        v = self.velocity(self.encoder(proprio, command, history), a_t, t)
        return torch.mean((v - (eps - expert_action)) ** 2)

    def sample(
        self, proprio: torch.Tensor, command: torch.Tensor, history: torch.Tensor, noise: torch.Tensor, steps: int | None = None
    ) -> torch.Tensor:
        """Actions from `noise` (B, action_dim) by Euler integration; the state is encoded once."""
        s = self.encoder(proprio, command, history)
        return euler_sample(lambda a, t: self.velocity(s, a, t), noise, steps or self.cfg.euler_steps)

    def act(self, proprio: torch.Tensor, command: torch.Tensor, history: torch.Tensor) -> torch.Tensor:
        return self.sample(proprio, command, history, torch.randn(proprio.shape[0], self.cfg.action_dim, device=proprio.device))


def parameter_count(module: nn.Module) -> int:
    return sum(p.numel() for p in module.parameters())


class FlowSampler(nn.Module):
    """The whole D-step sampler as one module (one ONNX graph): (proprio, command, history, noise) -> action."""

    def __init__(self, policy: FlowPolicy, steps: int | None = None) -> None:
        super().__init__()
        self.policy = policy
        self.steps = steps or policy.cfg.euler_steps

    def forward(self, proprio: torch.Tensor, command: torch.Tensor, history: torch.Tensor, noise: torch.Tensor) -> torch.Tensor:
        return self.policy.sample(proprio, command, history, noise, self.steps)
