"""One entry point for every supported motion input: human BVH (retargeted), G1 CSV and npz (converted)."""

from __future__ import annotations

from pathlib import Path

from omx_lib.errors import InputError
from omx_lib.motion.bvh import load_human_bvh
from omx_lib.motion.canonical import Motion
from omx_lib.motion.g1_formats import read_beyondmimic_npz, read_g1_csv
from omx_lib.motion.retarget import RetargetConfig, RetargetQuality, condition_g1_input, quality, retarget_human

FORMATS = ("bvh", "g1_csv", "npz")


def load_motion_input(
    path: Path, fmt: str, fps: float | None, cfg: RetargetConfig, bvh_unit: str = "auto", bvh_up_axis: str = "auto"
) -> tuple[Motion, RetargetQuality]:
    """Canonical motion and quality record of one input file; `fps` is needed for G1 CSV only, the
    BVH unit and up axis ('auto': read from the file) for BVH only."""
    if not path.is_file():
        raise InputError(path, "motion file not found")
    if fmt != "bvh" and (bvh_unit, bvh_up_axis) != ("auto", "auto"):
        raise InputError(path, f"a unit or up_axis is given for a {fmt} motion: they apply to BVH files only")
    if cfg.g1_input_heights not in ("ground", "keep") or cfg.g1_input_joint_limits not in ("clamp", "refuse"):
        choices = "g1_input_heights must be ground|keep, g1_input_joint_limits clamp|refuse"
        raise InputError(Path("params.yaml"), f"retarget: {choices}")
    if fmt == "bvh":
        return _checked(path, *retarget_human(load_human_bvh(path, bvh_unit, bvh_up_axis), cfg), cfg)
    if fmt == "g1_csv":
        motion = read_g1_csv(path, fps)
    elif fmt == "npz":
        motion = read_beyondmimic_npz(path)
    else:
        raise InputError(path, f"unknown motion format {fmt!r}; use one of {', '.join(FORMATS)}")
    motion, violations, shift = condition_g1_input(motion, cfg, str(path))
    q = quality(motion, cfg)
    q.input_joint_limit_violations, q.input_ground_shift_m = violations, shift
    return _checked(path, motion, q, cfg)


def _checked(path: Path, motion: Motion, q: RetargetQuality, cfg: RetargetConfig) -> tuple[Motion, RetargetQuality]:
    """Refuse a motion with a flag on more than `cfg.max_flagged_share` of its frames."""
    for flag, ranges in q.flagged_frames.items():
        frames = sum(b - a for a, b in ranges)
        if frames > cfg.max_flagged_share * motion.num_frames:
            shown = ", ".join(f"{a}-{b - 1}" for a, b in ranges[:5]) + (", ..." if len(ranges) > 5 else "")
            raise InputError(path, f"{flag} in {frames} of {motion.num_frames} frames ({shown}), over retarget.max_flagged_share")
    return motion, q
