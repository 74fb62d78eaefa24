"""DAgger Parquet write and read throughput (rows/s), rows of the real schema (actor observation
160 floats, expert and student actions 29 each, episode bookkeeping), synthetic random values.

    .venv/bin/python benchmarks/bench_dagger_parquet.py --rows 2000000 --motions 2 \
        [--baseline /tmp/old_dagger_data.py]   # another dagger_data.py, timed first on the same rows

'write' = write_round (partition per motion, threads across partitions); 'read' = read_partition of
every file into numpy columns; 'stream' = iter_batches into training batches (history rebuilt,
shuffled), the rate distillation consumes rows at.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import platform
import shutil
import tempfile
import time
from pathlib import Path
from types import ModuleType

import numpy as np

from omx_lib.train import dagger_data


def synthetic_rows(n: int, module: ModuleType, seed: int = 0) -> object:
    rng = np.random.default_rng(seed)
    step = (np.arange(n) % 500).astype(np.int32)  # 500-step episodes
    return module.Rows(
        actor=rng.standard_normal((n, 160), dtype=np.float32),
        expert_action=rng.standard_normal((n, 29), dtype=np.float32),
        student_action=rng.standard_normal((n, 29), dtype=np.float32),
        expert_acted=np.zeros(n, bool),
        episode=(np.arange(n) // 500).astype(np.int64),
        step=step,
        clip=np.zeros(n, np.int32),
        frame=step.copy(),
        terminated=np.zeros(n, bool),
        time_out=step == 499,
    )


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rows", type=int, default=2_000_000)
    ap.add_argument("--motions", type=int, default=2)
    ap.add_argument("--dir", default=None, help="where to write (default: a temp dir)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--baseline", type=Path, help="another dagger_data.py, timed first on the same rows")
    args = ap.parse_args()
    stamp = time.strftime("%Y-%m-%d %H:%M")
    print(f"# {platform.node()}, {os.cpu_count()} cores, {stamp}, rows {args.rows}, motions {args.motions}")
    modules = {"this": dagger_data}
    if args.baseline:
        spec = importlib.util.spec_from_file_location("baseline_dagger_data", args.baseline)
        baseline = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(baseline)
        modules = {f"baseline {args.baseline.name}": baseline} | modules
    motion = (np.arange(args.rows) // (args.rows // args.motions)).clip(max=args.motions - 1)
    names = [f"m{i}" for i in range(args.motions)]
    for label, module in modules.items():
        rows = synthetic_rows(args.rows, module)
        root = Path(tempfile.mkdtemp(dir=args.dir))
        try:
            for rep in range(args.repeats):
                t0 = time.perf_counter()
                module.write_round(root, rep, names, motion, rows)
                write_s = time.perf_counter() - t0
                files = module.round_files(root, [rep])
                t0 = time.perf_counter()
                n_read = sum(module.read_partition(f).step.shape[0] for f in files)
                read_s = time.perf_counter() - t0
                t0 = time.perf_counter()
                n_stream = sum(b.proprio.shape[0] for b in module.iter_batches(files, 4096))
                stream_s = time.perf_counter() - t0
                size_mb = sum(f.stat().st_size for f in files) / 1e6
                print(json.dumps({
                    "code": label, "repeat": rep, "write_rows_s": round(args.rows / write_s),
                    "read_rows_s": round(n_read / read_s), "stream_rows_s": round(n_stream / stream_s),
                    "mb_on_disk": round(size_mb),
                }), flush=True)  # fmt: skip
                shutil.rmtree(root / f"round={rep:04d}")  # each repeat starts from the same free memory and disk
        finally:
            shutil.rmtree(root)


if __name__ == "__main__":
    main()
