"""Retargeting and scoring throughput (frames/s, one process, one thread).

    .venv/bin/python benchmarks/bench_retarget.py [--seconds 20] [--long-minutes 5]

Retarget frames are output frames at 50 fps (GMR reports 35-70 frames/s per CPU core; the target
here is >= 200). Scoring frames are canonical frames through `score_motion`. `--long-minutes` also
retargets a long clip: the LAFAN1 fixture played forward and backward until it lasts that long
(a palindrome, so the clip has no jump where it repeats), and reports frames/s and peak memory.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np

from omx_lib.motion.bvh import HumanMotion, load_human_bvh
from omx_lib.motion.difficulty import score_motion
from omx_lib.motion.g1_formats import read_g1_csv
from omx_lib.motion.retarget import RetargetConfig, retarget_human

FIXTURES = Path(__file__).resolve().parents[2] / "shared" / "fixtures" / "motions"


def _crop(h: HumanMotion, seconds: float) -> HumanMotion:
    return HumanMotion(h.fps, h.keypoint_pos_w[: int(seconds * h.fps)], h.skeleton, h.source)


def _palindrome(h: HumanMotion, minutes: float) -> HumanMotion:
    frames = int(minutes * 60.0 * h.fps)
    cycle = np.concatenate([h.keypoint_pos_w, h.keypoint_pos_w[::-1]])
    tiled = np.concatenate([cycle] * (frames // cycle.shape[0] + 1))[:frames]
    return HumanMotion(h.fps, tiled, h.skeleton, h.source)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=20.0, help="motion length per BVH fixture")
    ap.add_argument("--long-minutes", type=float, default=0.0, help="also retarget a clip this long (0: no)")
    args = ap.parse_args()
    print(
        f"# {platform.node()} {platform.processor() or platform.machine()}, {os.cpu_count()} cores, {time.strftime('%Y-%m-%d')}"
    )
    cfg = RetargetConfig(progress=False)
    for name in ("lafan1_dance1_subject2__bvhtools_test2.bvh", "cmu_12_01_walk.bvh"):
        human = _crop(load_human_bvh(FIXTURES / name), args.seconds)
        t0 = time.perf_counter()
        motion, q = retarget_human(human, cfg)
        dt = time.perf_counter() - t0
        print(
            f"retarget {name}: {motion.num_frames} frames in {dt:.2f} s = {motion.num_frames / dt:.0f} frames/s "
            f"(keypoint error {q.keypoint_error_mean_mm:.1f} mm, penetration {100 * q.max_penetration_m:.2f} cm)"
        )
    if args.long_minutes:
        import resource

        human = _palindrome(load_human_bvh(FIXTURES / "lafan1_dance1_subject2__bvhtools_test2.bvh"), args.long_minutes)
        t0 = time.perf_counter()
        motion, q = retarget_human(human, cfg)
        dt = time.perf_counter() - t0
        peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        print(
            f"retarget LAFAN1 palindrome, {args.long_minutes:g} min: {motion.num_frames} frames in {dt:.1f} s = "
            f"{motion.num_frames / dt:.0f} frames/s, peak RSS {peak_mb:.0f} MB (keypoint error {q.keypoint_error_mean_mm:.1f} mm)"
        )
    motion = read_g1_csv(FIXTURES / "fight1_subject2.csv", 30.0)
    times = []
    for _ in range(5):
        t0 = time.perf_counter()
        score_motion(motion)
        times.append(time.perf_counter() - t0)
    best = float(np.min(times))
    rate = motion.num_frames / best
    print(f"score fight1_subject2.csv: {motion.num_frames} frames, best of 5 {best * 1e3:.1f} ms = {rate:.0f} frames/s")


if __name__ == "__main__":
    main()
