"""ONNX export of the distilled students: one self-contained graph with a dynamic batch axis."""

from __future__ import annotations

from pathlib import Path

import torch
from torch import nn

from omx_lib.io import write_atomic
from omx_lib.sim.obs_layout import COMMAND_DIM, HISTORY_STEPS, PROPRIO_DIM


def export_student_onnx(
    module: nn.Module, dest: Path, with_noise: bool, metadata: dict[str, str] | None = None, action_dim: int = 29
) -> None:
    """Export `module(proprio, command, history[, noise]) -> action`; the flow sampler takes its
    initial noise as an input, so the graph is deterministic and the caller draws N(0, I).
    `metadata` (`omx_lib.policy.metadata`) goes into the file's metadata_props."""
    b = 2
    args = [torch.zeros(b, PROPRIO_DIM), torch.zeros(b, COMMAND_DIM), torch.zeros(b, HISTORY_STEPS, PROPRIO_DIM)]
    names = ["proprio", "command", "history"]
    if with_noise:
        args.append(torch.zeros(b, action_dim))
        names.append("noise")
    batch = torch.export.Dim("batch")
    module = module.eval()

    def write(path: Path) -> None:
        torch.onnx.export(
            module, tuple(args), str(path), input_names=names, output_names=["action"], dynamo=True,
            dynamic_shapes=tuple({0: batch} for _ in args), external_data=False, verbose=False,
        )  # fmt: skip

    write_atomic(dest, write)
    from omx_lib.policy.metadata import embed

    embed(dest, metadata or {})
