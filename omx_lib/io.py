"""Atomic output writers: a stage either leaves a complete file or none at all."""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np


@contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside `path`; rename it into place only if the block succeeds."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp" + path.suffix, dir=path.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        yield tmp
        if tmp.exists():
            # mkstemp makes the file owner-only; give it the permissions a plain open() would.
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


@contextmanager
def atomic_dir(path: str | Path) -> Iterator[Path]:
    """Yield an empty staging folder beside the folder `path`; it replaces `path` only if the block
    succeeds, so a failed run leaves the previous folder, never a mix, and no staging folder."""
    path = Path(path)
    staging = path.with_name(path.name + ".partial")
    shutil.rmtree(staging, ignore_errors=True)
    staging.mkdir(parents=True)
    try:
        yield staging
        shutil.rmtree(path, ignore_errors=True)
        staging.rename(path)
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def write_atomic(path: str | Path, writer: Callable[[Path], Any]) -> None:
    """Call `writer(tmp_path)` and move the result to `path`."""
    with atomic_path(path) as tmp:
        writer(tmp)


def write_text(path: str | Path, text: str) -> None:
    write_atomic(path, lambda p: p.write_text(text))


def write_csv(path: str | Path, rows: list[dict]) -> None:
    """One header line from the first row's keys, then one line per row (an empty file for no rows)."""
    import csv
    import io

    buf = io.StringIO()
    if rows:
        writer = csv.DictWriter(buf, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    write_text(path, buf.getvalue())


def write_json(path: str | Path, obj: Any) -> None:
    write_text(path, json.dumps(obj, indent=2, sort_keys=True) + "\n")


def write_npz(path: str | Path, arrays: dict[str, np.ndarray]) -> None:
    def _save(p: Path) -> None:
        with open(p, "wb") as f:
            np.savez(f, **arrays)

    write_atomic(path, _save)


def write_torch(path: str | Path, obj: Any) -> None:
    """torch.save through a file object: given a path, torch names the archive's records after the
    file, and the atomic writer's random temporary name would make every save different bytes."""
    import torch

    def save(p: Path) -> None:
        with open(p, "wb") as f:
            torch.save(obj, f)

    write_atomic(path, save)


def read_torch(path: str | Path, device: Any) -> Any:
    """torch.load onto `device`: a checkpoint written on a GPU records CUDA storages, which a CPU
    machine cannot restore as they are (a GPU-trained expert shipped for the CPU run)."""
    import torch

    return torch.load(path, map_location=device, weights_only=False)


def digest(keyed: dict, files: Sequence[Path] = ()) -> str:
    """16 hex digits of a config (JSON, keys sorted) and the bytes of `files`: what a checkpoint must
    match to be resumed, and an env config's identity in a fingerprint."""
    import hashlib

    h = hashlib.sha256(json.dumps(keyed, sort_keys=True, default=str).encode())
    for f in files:
        h.update(Path(f).read_bytes())
    return h.hexdigest()[:16]


def commit() -> str:
    """The checkout's HEAD commit, or "unknown" outside a git checkout (the GPU machine's copy)."""
    import subprocess

    try:
        proc = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return proc.stdout.strip() if proc.returncode == 0 else "unknown"


def loaded_code() -> dict:
    """The project's source files imported by this process (omx_lib/, pipeline/), each as 16 hex digits
    of its bytes, and one digest over them all: which code produced an output. Unlike a commit hash it
    names the code itself (a dirty tree included), and a commit that leaves these files alone leaves
    the output's bytes alone, so an unchanged stage rerun at a later commit changes nothing downstream."""
    import hashlib
    import sys

    root = Path(__file__).resolve().parent.parent
    packages = (root / "omx_lib", root / "pipeline")
    files = {}
    for module in list(sys.modules.values()):
        path = getattr(module, "__file__", None)
        if path and any(Path(path).resolve().is_relative_to(p) for p in packages):
            rel = Path(path).resolve().relative_to(root).as_posix()
            files[rel] = hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]
    files = dict(sorted(files.items()))
    return {"digest": digest(files), "files": files}


def write_parquet(path: str | Path, rows: list[dict]) -> None:
    """Rows of plain values as one Parquet table, the columns in the first row's key order."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    write_atomic(path, lambda p: pq.write_table(pa.Table.from_pylist(rows), p))
