"""DAgger data as a Parquet dataset: one row per visited state, hive-partitioned by round and motion
(`<root>/round=0003/motion=walk/part-0.parquet`; part k is the rows of distillation process k).

Schema (version in the file metadata, key `omx.schema_version`):

| column | type | meaning |
|---|---|---|
| actor | fixed_size_binary[640]: 160 float32 (little-endian) | the actor observation the policies saw (noise included) |
| expert_action | fixed_size_binary[116]: 29 float32 | the motion's expert on `actor` (deterministic mean) |
| student_action | fixed_size_binary[116]: 29 float32 | the student's action on the same state |
| expert_acted | bool | the expert's action was executed (beta mixture) |
| episode | int64 | episode id, unique within the round (across its parts) |
| step | int32 | control step within the episode (0 = the reset state) |
| clip | int32 | 10 s clip of the motion the frame falls in |
| frame | int32 | frame of the motion |
| terminated, time_out | bool | how the step that followed ended the episode (both false: it goes on) |

The float blocks are fixed-size binary values rather than fixed-size lists: Parquet stores a
repetition level per list element (a 218-float row cost 218 encoded values and capped writing at
~400 k rows/s), and a binary value is one. Version 1 files (lists) are refused with their version.

The student's history is not stored: an episode's rows are contiguous and complete from step 0,
so the reader rebuilds it from the proprioception of the previous rows (`omx_lib.sim.obs_layout`).
"""

from __future__ import annotations

import json
import os
import queue
import random
import threading
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import torch

from omx_lib.io import write_atomic
from omx_lib.sim.obs_layout import ACTOR_DIM, ACTOR_TERMS, COMMAND_COLUMNS, HISTORY_STEPS, PROPRIO_COLUMNS

SCHEMA_VERSION = 2
ACTION_DIM = 29
FLOAT_BLOCKS = {"actor": ACTOR_DIM, "expert_action": ACTION_DIM, "student_action": ACTION_DIM}
_FLOAT = np.dtype("<f4")


def schema() -> pa.Schema:
    # Required (non-null) fields: Parquet then stores no definition levels, ~20 % faster to write.
    columns = [(name, pa.binary(width * _FLOAT.itemsize)) for name, width in FLOAT_BLOCKS.items()]
    columns += [
        ("expert_acted", pa.bool_()),
        ("episode", pa.int64()),
        ("step", pa.int32()),
        ("clip", pa.int32()),
        ("frame", pa.int32()),
        ("terminated", pa.bool_()),
        ("time_out", pa.bool_()),
    ]
    fields = [pa.field(name, t, nullable=False) for name, t in columns]
    meta = {
        "omx.schema_version": str(SCHEMA_VERSION),
        "omx.actor_terms": json.dumps(ACTOR_TERMS),
        "omx.history_steps": str(HISTORY_STEPS),
    }
    return pa.schema(fields, metadata=meta)


def float_block(column: pa.Array | pa.ChunkedArray, width: int) -> np.ndarray:
    """(R, width) float32 view of a fixed-size binary column (a copy only when it has several chunks)."""
    if isinstance(column, pa.ChunkedArray):
        column = column.combine_chunks()
    data = np.frombuffer(column.buffers()[1], dtype=_FLOAT)
    return data[column.offset * width : (column.offset + len(column)) * width].reshape(-1, width)


@dataclass
class Rows:
    """Columns of some rows as numpy arrays, in the schema's order and dtypes."""

    actor: np.ndarray  # (R, 160) float32
    expert_action: np.ndarray  # (R, 29) float32
    student_action: np.ndarray  # (R, 29) float32
    expert_acted: np.ndarray  # (R,) bool
    episode: np.ndarray  # (R,) int64
    step: np.ndarray  # (R,) int32
    clip: np.ndarray
    frame: np.ndarray
    terminated: np.ndarray
    time_out: np.ndarray

    def take(self, index: np.ndarray) -> Rows:
        return Rows(**{k: v[index] for k, v in vars(self).items()})

    def table(self) -> pa.Table:
        cols = []
        for f in schema():
            v = getattr(self, f.name)
            if f.name in FLOAT_BLOCKS:
                block = pa.py_buffer(np.ascontiguousarray(v, dtype=_FLOAT))
                cols.append(pa.FixedSizeBinaryArray.from_buffers(f.type, len(v), [None, block]))
            else:
                cols.append(pa.array(v, type=f.type))
        return pa.Table.from_arrays(cols, schema=schema())

    @staticmethod
    def from_table(t: pa.Table | pa.RecordBatch) -> Rows:
        out = {}
        for f in schema():
            col = t.column(f.name)
            if f.name in FLOAT_BLOCKS:
                out[f.name] = float_block(col, FLOAT_BLOCKS[f.name])
            else:
                out[f.name] = col.to_numpy(zero_copy_only=False)
        return Rows(**out)


def partition_path(root: Path, round_index: int, motion: str, part: int = 0) -> Path:
    return Path(root) / f"round={round_index:04d}" / f"motion={motion}" / f"part-{part}.parquet"


ROW_GROUP_ROWS = 1 << 16
_WRITE_OPTIONS = {"compression": "none", "use_dictionary": False, "write_statistics": False, "data_page_version": "2.0"}


def write_rows(rows: Rows, index: np.ndarray, path: Path) -> None:
    """Write rows[index] to one file, one row group at a time: uncompressed PLAIN pages without
    statistics (float observations barely compress, and encoding is what bounds the write rate).
    Gathering a row group at a time reuses a few MB of memory instead of touching a fresh copy of
    the whole partition, which cost up to 2x the encoding on a cold VM."""

    def write(p: Path) -> None:
        with pq.ParquetWriter(p, schema(), **_WRITE_OPTIONS) as writer:
            for s in range(0, index.size, ROW_GROUP_ROWS):
                writer.write_table(rows.take(index[s : s + ROW_GROUP_ROWS]).table(), row_group_size=ROW_GROUP_ROWS)

    write_atomic(path, write)


def write_round(
    root: Path, round_index: int, motion_names: list[str], motion_of_row: np.ndarray, rows: Rows, part: int = 0
) -> list[Path]:
    """Write one round's part, one file per motion (in parallel threads: pyarrow releases the GIL);
    each motion's rows keep their order, so episodes stay contiguous. Files are written atomically."""
    jobs = []
    for m, name in enumerate(motion_names):
        index = np.flatnonzero(motion_of_row == m)
        if index.size:
            jobs.append((partition_path(root, round_index, name, part), index))
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        list(pool.map(lambda job: write_rows(rows, job[1], job[0]), jobs))
    return [path for path, _ in jobs]


def read_partition(path: Path) -> Rows:
    t = pq.read_table(path, memory_map=True)
    version = (t.schema.metadata or {}).get(b"omx.schema_version", b"?").decode()
    if version != str(SCHEMA_VERSION):
        raise ValueError(f"{path}: DAgger schema version {version}, this code reads {SCHEMA_VERSION}")
    return Rows.from_table(t)


@dataclass
class Batch:
    proprio: torch.Tensor
    command: torch.Tensor
    history: torch.Tensor
    expert_action: torch.Tensor


def history_index(step: np.ndarray, carry: int) -> np.ndarray:
    """(R - carry, HISTORY_STEPS) rows, oldest first, whose proprioception is the history of rows
    carry..R-1 (an episode's rows are contiguous; before its step 0 the first row stands in)."""
    i = np.arange(carry, step.shape[0])
    k = np.arange(HISTORY_STEPS, 0, -1)
    return i[:, None] - np.minimum(k[None, :], step[carry:, None])


def iter_batches(
    files: list[Path], batch_size: int, shuffle_rows: int = 1 << 16, seed: int = 0, read_rows: int = 1 << 15
) -> Iterator[Batch]:
    """Stream training batches from the given partition files: record batches are read one at a
    time, histories rebuilt across their boundaries, and rows shuffled within a buffer of about
    `shuffle_rows` rows (files in random order), so memory stays bounded by the buffer.

    A buffered row keeps the index of its history's rows in its record batch's proprioception (15
    ints, not 15 x P floats); a history is gathered once, into the batch that takes the row."""
    rng = random.Random(seed)
    order = list(files)
    rng.shuffle(order)
    # Per buffered chunk: proprio, command, expert action, the proprioception its histories index
    # into, and the (rows, HISTORY_STEPS) indices.
    buffer: list[tuple[np.ndarray, ...]] = []
    buffered = 0
    nprng = np.random.default_rng(seed)

    def drain(final: bool) -> Iterator[Batch]:
        nonlocal buffer, buffered
        if not buffer:
            return
        offsets = np.cumsum([0] + [chunk[3].shape[0] for chunk in buffer[:-1]])
        p, c, a, pool = (torch.from_numpy(np.concatenate([chunk[k] for chunk in buffer])) for k in range(4))
        hidx = torch.from_numpy(np.concatenate([chunk[4] + off for chunk, off in zip(buffer, offsets, strict=True)]))
        perm = torch.from_numpy(nprng.permutation(p.shape[0]))

        def take(j: torch.Tensor) -> Batch:
            # torch's index_select copies rows on all cores, ~2.5x numpy's fancy indexing here.
            history = pool.index_select(0, hidx.index_select(0, j).reshape(-1)).reshape(j.numel(), HISTORY_STEPS, -1)
            return Batch(p.index_select(0, j), c.index_select(0, j), history, a.index_select(0, j))

        n_full = (p.shape[0] // batch_size) * batch_size
        for s in range(0, n_full, batch_size):
            yield take(perm[s : s + batch_size])
        rest = perm[n_full:]
        buffer, buffered = [], rest.numel()
        if not rest.numel():
            return
        if final:
            yield take(rest)
            buffered = 0
        else:
            kept = hidx.index_select(0, rest).numpy()  # the rest's histories keep only the pool rows they use
            used, local = np.unique(kept, return_inverse=True)
            r = rest.numpy()
            buffer = [(p.numpy()[r], c.numpy()[r], a.numpy()[r], pool.numpy()[used], local.reshape(kept.shape))]

    for path in order:
        pf = pq.ParquetFile(path, memory_map=True)
        prev_p = np.zeros((0, len(PROPRIO_COLUMNS)), np.float32)
        prev_step = np.zeros(0, np.int32)
        for rb in pf.iter_batches(batch_size=read_rows, columns=["actor", "expert_action", "step"]):
            actor = float_block(rb.column("actor"), ACTOR_DIM)
            expert = float_block(rb.column("expert_action"), ACTION_DIM)
            step = rb.column("step").to_numpy(zero_copy_only=False)
            # np.take along the columns: ~3.5x faster than fancy indexing here.
            p = np.take(actor, PROPRIO_COLUMNS, axis=1)
            all_p = np.concatenate([prev_p, p])
            all_step = np.concatenate([prev_step, step])
            command = np.take(actor, COMMAND_COLUMNS, axis=1)
            hidx = history_index(all_step, prev_p.shape[0])
            if hidx.size and hidx.min() < 0:
                raise ValueError(f"{path}: an episode's rows do not start at step 0 (its history is not in the file)")
            buffer.append((p, command, expert, all_p, hidx))
            buffered += p.shape[0]
            prev_p, prev_step = all_p[-HISTORY_STEPS:], all_step[-HISTORY_STEPS:]
            if buffered >= shuffle_rows:
                yield from drain(final=False)
    yield from drain(final=True)


def prefetch(batches: Iterator[Batch], depth: int = 2, pin_memory: bool = True) -> Iterator[Batch]:
    """The same batches in the same order, each assembled up to `depth` batches ahead by a background
    thread and (`pin_memory`) copied into page-locked memory: on a GPU the host's history gathering
    then overlaps the training step, and `.to(device, non_blocking=True)` copies without a host wait."""
    ready: queue.Queue = queue.Queue(maxsize=depth)
    stop = threading.Event()
    end = object()

    def offer(item: object) -> bool:
        while not stop.is_set():
            try:
                ready.put(item, timeout=0.1)
                return True
            except queue.Full:
                continue
        return False

    def produce() -> None:
        try:
            for b in batches:
                if pin_memory:
                    b = Batch(*(t.pin_memory() for t in (b.proprio, b.command, b.history, b.expert_action)))
                if not offer(b):
                    return
            offer(end)
        except BaseException as e:  # re-raised in the consumer, whose traceback the user sees
            offer(e)

    worker = threading.Thread(target=produce, name="dagger-prefetch", daemon=True)
    worker.start()
    try:
        while (item := ready.get()) is not end:
            if isinstance(item, BaseException):
                raise item
            yield item
    finally:
        stop.set()
        worker.join()


def round_files(root: Path, rounds: list[int]) -> list[Path]:
    return sorted(p for r in rounds for p in (Path(root) / f"round={r:04d}").glob("motion=*/part-*.parquet"))
