"""Several processes on one host (one per GPU with NCCL, or CPU processes with gloo), for
distillation: `launch` starts them and returns rank 0's result; `Ranks` is what a process knows of
the others and the few collectives the DAgger loop needs.

Each process rolls out its share of the worlds and writes its own Parquet part of the round; every
process then streams all parts in the same order and trains on its own slice of each batch, with
the gradients averaged, so that one update is the one-process update of the same total batch.
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import torch
import torch.distributed as dist
from torch import nn


@dataclass(frozen=True)
class Ranks:
    rank: int = 0
    world_size: int = 1

    @property
    def main(self) -> bool:
        return self.rank == 0

    def batch_share(self, batch_rows: int) -> slice:
        """This process's rows of a batch: every world_size-th, from its rank."""
        return slice(self.rank, batch_rows, self.world_size)

    def average_gradients(self, module: nn.Module) -> None:
        """Mean over processes of every parameter's gradient (all processes then step alike)."""
        if self.world_size == 1:
            return
        grads = [p.grad for p in module.parameters() if p.grad is not None]
        flat = torch.cat([g.reshape(-1) for g in grads])
        dist.all_reduce(flat)
        flat /= self.world_size
        offset = 0
        for g in grads:
            g.copy_(flat[offset : offset + g.numel()].view_as(g))
            offset += g.numel()

    def broadcast_parameters(self, module: nn.Module) -> None:
        """Every process starts from rank 0's weights."""
        if self.world_size > 1:
            for tensor in module.state_dict().values():
                dist.broadcast(tensor, src=0)

    def sum(self, values: list[float]) -> list[float]:
        """Element-wise sum over processes (float64)."""
        if self.world_size == 1:
            return values
        t = torch.tensor(values, dtype=torch.float64, device=self._device())
        dist.all_reduce(t)
        return t.tolist()

    def barrier(self) -> None:
        if self.world_size > 1:
            dist.barrier()

    def _device(self) -> torch.device:
        return torch.device("cuda", torch.cuda.current_device()) if dist.get_backend() == "nccl" else torch.device("cpu")


SINGLE = Ranks()


def rank_seed(seed: int, rank: int) -> int:
    """A seed of process `rank`'s own; rank 0 keeps `seed`, so one process is the one-process run."""
    return seed + (rank << 32)


def rank_device(device: str, rank: int) -> str:
    """The device of a process: GPU `rank` for a CUDA device (one process per GPU), else the CPU."""
    return f"cuda:{rank}" if device.startswith("cuda") else device


def _worker(rank: int, world_size: int, rendezvous: str, device: str, result_file: str, fn: Callable, args: tuple) -> None:
    if device.startswith("cuda"):
        torch.cuda.set_device(rank)
    backend = "nccl" if device.startswith("cuda") else "gloo"
    dist.init_process_group(backend, init_method=f"file://{rendezvous}", rank=rank, world_size=world_size)
    try:
        result = fn(Ranks(rank, world_size), *args)
        if rank == 0:
            torch.save(result, result_file)
    finally:
        dist.destroy_process_group()


def launch(fn: Callable, processes: int, device: str, *args: object):
    """Run fn(ranks, *args) in `processes` spawned processes and return rank 0's result. fn and args
    must be picklable (a module-level function). If any process fails, the others are stopped and
    its error is raised here."""
    import torch.multiprocessing as mp

    if device.startswith("cuda") and processes > torch.cuda.device_count():
        raise ValueError(f"{processes} processes need {processes} GPUs; this machine has {torch.cuda.device_count()}")
    with tempfile.TemporaryDirectory(prefix="omx-ranks-") as tmp:
        rendezvous, result_file = str(Path(tmp) / "rendezvous"), str(Path(tmp) / "result.pt")
        mp.spawn(_worker, args=(processes, rendezvous, device, result_file, fn, args), nprocs=processes, join=True)
        return torch.load(result_file, weights_only=False)
