"""One entry point for every supported motion input: human BVH (retargeted), G1 CSV and npz (converted)."""

from __future__ import annotations

from pathlib import Path

from omx_lib.errors import InputError
from omx_lib.motion.bvh import load_human_bvh
from omx_lib.motion.canonical import Motion
from omx_lib.motion.g1_formats import read_beyondmimic_npz, read_g1_csv
from omx_lib.motion.retarget import RetargetConfig, RetargetQuality, quality, retarget_human

FORMATS = ("bvh", "g1_csv", "npz")


def load_motion_input(path: Path, fmt: str, fps: float | None, cfg: RetargetConfig) -> tuple[Motion, RetargetQuality]:
    """Canonical motion and quality record of one input file; `fps` is needed for G1 CSV only."""
    if not path.is_file():
        raise InputError(path, "motion file not found")
    if fmt == "bvh":
        return retarget_human(load_human_bvh(path), cfg)
    if fmt == "g1_csv":
        motion = read_g1_csv(path, fps)
    elif fmt == "npz":
        motion = read_beyondmimic_npz(path)
    else:
        raise InputError(path, f"unknown motion format {fmt!r}; use one of {', '.join(FORMATS)}")
    return motion, quality(motion, cfg)
