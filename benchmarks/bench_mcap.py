"""Measured-log MCAP: write and streaming read of a long log; peak memory of the read.

    .venv/bin/python benchmarks/bench_mcap.py --minutes 10 --rate 500
    ... --baseline /tmp/old_mcap_log.py   # also read the same file with another version of the reader

The log is synthetic random data in the real schema (29 joints: /joint_states and /joint_commands
as foxglove.JointStates, /imu JSON). The readers read the file `--repeats` times in turn, timed (the
rate is the median read's: the first read in a process is slower), then once each under tracemalloc for
the Python heap's peak (tracemalloc slows numpy's allocations, so it is not timed); plus the process's
peak RSS at the end. `decompress_s`: zstd decompression of every chunk alone, the floor
of any reader of this file on one core.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import platform
import resource
import statistics
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import numpy as np
import zstandard
from mcap.records import Chunk
from mcap.stream_reader import StreamReader

from omx_lib.robot import g1
from omx_lib.sysid.mcap_log import JointLog, read_log, write_log


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--minutes", type=float, default=10.0)
    ap.add_argument("--rate", type=float, default=500.0)
    ap.add_argument("--baseline", type=Path, help="another mcap_log.py whose read_log reads the same file too")
    ap.add_argument("--repeats", type=int, default=3, help="timed reads of each reader, taking turns")
    args = ap.parse_args()
    n = round(args.minutes * 60 * args.rate)
    rng = np.random.default_rng(0)
    f32 = np.float32

    def cols() -> np.ndarray:
        return rng.standard_normal((n, 29), dtype=f32)

    log = JointLog(
        list(g1.JOINT_NAMES), np.arange(n) / args.rate, cols(), cols(), cols(), cols(), g1.KP.astype(f32), g1.KD.astype(f32),
        args.rate, imu_angular_velocity=rng.standard_normal((n, 3), dtype=f32), metadata={"synthetic": "true"},
    )  # fmt: skip
    print(f"# {platform.node()}, {os.cpu_count()} cores, {time.strftime('%Y-%m-%d %H:%M')}, {n} samples")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench_synthetic.mcap"
        t0 = time.perf_counter()
        write_log(path, log)
        write_s = time.perf_counter() - t0
        del log
        readers = {"current": read_log}
        if args.baseline:
            spec = importlib.util.spec_from_file_location("baseline_mcap_log", args.baseline)
            module = importlib.util.module_from_spec(spec)
            sys.modules[spec.name] = module  # its dataclasses look their module up there
            spec.loader.exec_module(module)
            readers = {f"baseline {args.baseline.name}": module.read_log} | readers
        with open(path, "rb") as f:
            t0 = time.perf_counter()
            chunks = [r for r in StreamReader(f, emit_chunks=True).records if isinstance(r, Chunk)]
            read_chunks_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        for chunk in chunks:
            zstandard.ZstdDecompressor().decompress(chunk.data, max_output_size=chunk.uncompressed_size)
        decompress_s = time.perf_counter() - t0
        del chunks
        read_s = {name: [] for name in readers}
        for _ in range(args.repeats):  # the readers in turn, so neither is always the first to touch the file
            for name, reader in readers.items():
                t0 = time.perf_counter()
                reader(path)
                read_s[name].append(time.perf_counter() - t0)
        for name, reader in readers.items():
            tracemalloc.start()
            back = reader(path)
            _, peak = tracemalloc.get_traced_memory()
            tracemalloc.stop()
            rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e3
            print(json.dumps({
                "reader": name, "samples": back.num_samples, "file_mb": round(path.stat().st_size / 1e6),
                "write_s": round(write_s, 1), "read_s": [round(t, 3) for t in read_s[name]],
                "read_samples_s": round(back.num_samples / statistics.median(read_s[name])),  # the median read's
                "decompress_s": round(decompress_s, 2), "decompress_bound_samples_s": round(back.num_samples / decompress_s),
                "chunk_records_read_s": round(read_chunks_s, 2),
                "read_peak_heap_mb": round(peak / 1e6), "process_peak_rss_mb": round(rss_mb),
            }), flush=True)  # fmt: skip
            del back


if __name__ == "__main__":
    main()
