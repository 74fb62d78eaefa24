"""ONNX export of the policies (experts, students, the post-trained residual): one self-contained
graph with a dynamic batch axis."""

from __future__ import annotations

import copy
import warnings
from pathlib import Path
from typing import TYPE_CHECKING

import torch
from torch import nn

from omx_lib.io import write_atomic
from omx_lib.sim.obs_layout import COMMAND_DIM, HISTORY_STEPS, PROPRIO_DIM

if TYPE_CHECKING:
    from rsl_rl.runners import OnPolicyRunner


def export_onnx_module(
    module: nn.Module, dest: Path, inputs: dict[str, tuple[int, ...]], outputs: list[str], metadata: dict[str, str] | None
) -> None:
    """One self-contained ONNX graph of `module(*inputs)` with a dynamic batch axis (the inputs'
    shapes are given without it), `metadata` (`omx_lib.policy.metadata`) in its metadata_props."""
    from omx_lib.policy.metadata import embed

    args = tuple(torch.zeros(2, *shape) for shape in inputs.values())
    # Traced on the CPU from a copy: the module may live on a GPU and stays there for its caller.
    module = copy.deepcopy(module).cpu().eval()

    def write(path: Path) -> None:
        # The TorchScript exporter (deprecated since torch 2.9, kept in the pinned 2.13) traces these
        # feed-forward graphs in ~0.2 s; the torch.export one spends ~10 s per process compiling.
        # It has no ONNX form for the Transformer's fused inference kernel, hence the unfused path;
        # its trace warns that attention's key/value shape check is fixed, which holds (self-attention).
        fastpath = torch.backends.mha.get_fastpath_enabled()
        torch.backends.mha.set_fastpath_enabled(False)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", DeprecationWarning)
                warnings.simplefilter("ignore", torch.jit.TracerWarning)
                torch.onnx.export(
                    module, args, str(path), input_names=list(inputs), output_names=outputs, dynamo=False,
                    dynamic_axes={name: {0: "batch"} for name in [*inputs, *outputs]}, opset_version=18,
                )  # fmt: skip
        finally:
            torch.backends.mha.set_fastpath_enabled(fastpath)

    write_atomic(dest, write)
    embed(dest, metadata or {})


def export_actor_onnx(runner: OnPolicyRunner, dest: Path, metadata: dict[str, str] | None = None) -> None:
    """A PPO runner's deterministic actor (observation normalizer, MLP, mean action), `obs` ->
    `actions`."""
    actor = runner.alg.get_policy().as_onnx(verbose=False)
    export_onnx_module(actor, dest, {"obs": (actor.input_size,)}, ["actions"], metadata)


def export_student_onnx(
    module: nn.Module, dest: Path, with_noise: bool, metadata: dict[str, str] | None = None, action_dim: int = 29
) -> None:
    """Export `module(proprio, command, history[, noise]) -> action`; the flow sampler takes its
    initial noise as an input, so the graph is deterministic and the caller draws N(0, I)."""
    inputs = {"proprio": (PROPRIO_DIM,), "command": (COMMAND_DIM,), "history": (HISTORY_STEPS, PROPRIO_DIM)}
    if with_noise:
        inputs["noise"] = (action_dim,)
    export_onnx_module(module, dest, inputs, ["action"], metadata)


class FlowWithResidual(nn.Module):
    """The post-trained policy as one graph: the flow sampler's base action from its own inputs
    (its proprioception carries the previous *base* action), the residual actor on (proprioception
    with the previous *total* action, command, base action), and their sum. Outputs the total
    action and the base action, which the controller feeds back into the next step's inputs."""

    def __init__(self, sampler: nn.Module, residual_actor: nn.Module) -> None:
        super().__init__()
        self.sampler, self.residual_actor = sampler, residual_actor

    def forward(
        self, base_proprio: torch.Tensor, proprio: torch.Tensor, command: torch.Tensor, history: torch.Tensor, noise: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        base = self.sampler(base_proprio, command, history, noise)
        return base + self.residual_actor(torch.cat([proprio, command, base], dim=-1)), base


def export_residual_onnx(module: FlowWithResidual, dest: Path, metadata: dict[str, str] | None, action_dim: int = 29) -> None:
    inputs = {
        "base_proprio": (PROPRIO_DIM,), "proprio": (PROPRIO_DIM,), "command": (COMMAND_DIM,),
        "history": (HISTORY_STEPS, PROPRIO_DIM), "noise": (action_dim,),
    }  # fmt: skip
    export_onnx_module(module, dest, inputs, ["action", "base_action"], metadata)
