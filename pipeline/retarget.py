"""Stage retarget@<motion>: one input motion -> data/retargeted/<motion>.npz and its quality json."""

from __future__ import annotations

import argparse
from pathlib import Path

from omx_lib.errors import InputError
from omx_lib.io import write_json
from omx_lib.motion.bvh import bvh_reading_problem
from omx_lib.motion.loading import load_motion_input
from omx_lib.motion.retarget import RetargetConfig
from pipeline.common import PARAMS_FILE, load_params, main_guard, section, typed_config

OUT_DIR = Path("data/retargeted")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("name", help="motion key in params.yaml 'motions'")
    ap.add_argument("--source", type=Path, required=True)
    ap.add_argument("--format", required=True)
    ap.add_argument("--fps", type=float, default=0.0, help="frame rate of a G1 CSV (not stored in the file)")
    ap.add_argument("--set", default="custom", help="label for the reports: standard, extreme, unseen, ...")
    ap.add_argument("--out-dir", type=Path, default=OUT_DIR)
    args = ap.parse_args()
    params = load_params()
    cfg = typed_config(RetargetConfig, section(params, "retarget"), "retarget")
    entry = section(params, "motions").get(args.name) or {}
    unit, axis = str(entry.get("unit", "auto")), str(entry.get("up_axis", "auto"))
    problem = bvh_reading_problem(unit, axis)
    if problem:
        raise InputError(PARAMS_FILE, f"motions.{args.name}: {problem}")
    motion, quality = load_motion_input(args.source, args.format, args.fps, cfg, unit, axis)
    motion.source = str(args.source)
    record = {"motion": args.name, "source": str(args.source), "format": args.format, "set": args.set}
    record |= {"frames": motion.num_frames, "fps": motion.fps, "duration_s": round(motion.duration_s, 3)}
    record["quality"] = quality.as_dict()
    motion.save(args.out_dir / f"{args.name}.npz")
    write_json(args.out_dir / f"{args.name}.json", record)
    q = quality
    kp = "n/a" if q.keypoint_error_mean_mm is None else f"{q.keypoint_error_mean_mm:.1f} mm"
    print(f"{args.name}: {motion.num_frames} frames, keypoint error {kp}, penetration {100 * q.max_penetration_m:.2f} cm")


if __name__ == "__main__":
    main_guard(main)
