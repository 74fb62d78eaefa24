"""Synthetic motion library: the skeleton, its proportions, masses and contact spheres."""

from __future__ import annotations

import numpy as np

from omx_lib.motion.bvh import BvhSkeleton

STANDARD: tuple[str, ...] = ("walk", "jog", "turn_in_place", "squat", "side_step", "arm_dance")
EXTREME: tuple[str, ...] = ("jump", "spin_jump", "kick", "cartwheel", "forward_roll", "kip_up")
_UNSEEN = "unseen_"

FPS = 30.0
_DT = 1.0 / FPS
_G = 9.81  # m/s^2
_CM_PER_M = 100.0

# (joint, parent, rest offset in cm): legs point -Y, the character faces +Z, its left is +X.
_JOINTS: tuple[tuple[str, str, tuple[float, float, float]], ...] = (
    ("Hips", "", (0.0, 0.0, 0.0)),
    ("LeftUpLeg", "Hips", (10.5, -2.0, 0.0)),
    ("LeftLeg", "LeftUpLeg", (0.0, -43.5, 0.0)),
    ("LeftFoot", "LeftLeg", (0.0, -42.4, 0.0)),
    ("LeftToe", "LeftFoot", (0.0, -6.0, 16.0)),
    ("RightUpLeg", "Hips", (-10.5, -2.0, 0.0)),
    ("RightLeg", "RightUpLeg", (0.0, -43.5, 0.0)),
    ("RightFoot", "RightLeg", (0.0, -42.4, 0.0)),
    ("RightToe", "RightFoot", (0.0, -6.0, 16.0)),
    ("Spine", "Hips", (0.0, 10.0, 0.0)),
    ("Spine1", "Spine", (0.0, 11.0, 0.0)),
    ("Spine2", "Spine1", (0.0, 11.0, 0.0)),
    ("Neck", "Spine2", (0.0, 26.0, 0.0)),
    ("Head", "Neck", (0.0, 12.0, 0.0)),
    ("LeftShoulder", "Spine2", (3.0, 20.0, 0.0)),
    ("LeftArm", "LeftShoulder", (15.0, 0.0, 0.0)),
    ("LeftForeArm", "LeftArm", (0.0, -33.0, 0.0)),
    ("LeftHand", "LeftForeArm", (0.0, -25.0, 0.0)),
    ("RightShoulder", "Spine2", (-3.0, 20.0, 0.0)),
    ("RightArm", "RightShoulder", (-15.0, 0.0, 0.0)),
    ("RightForeArm", "RightArm", (0.0, -33.0, 0.0)),
    ("RightHand", "RightForeArm", (0.0, -25.0, 0.0)),
)
_NAMES = [j[0] for j in _JOINTS]

_THIGH_M = 0.435
_SHIN_M = 0.424
_HIP_M = np.array([0.105, -0.02, 0.0])  # left hip joint in the pelvis frame; the right one mirrors x
_ANKLE_R_M = 0.08  # ankle height over the heel's ground point
_HEEL_M = np.array([0.0, -_ANKLE_R_M, 0.0])  # ground pivots in the foot frame, from the ankle
_BALL_M = np.array([0.0, -_ANKLE_R_M, 0.16])
_STAND_M = _ANKLE_R_M + _SHIN_M + _THIGH_M - _HIP_M[1] - 0.002  # pelvis height standing, knees soft, 0.957 m

# Body surface approximated by spheres around joints (radius, m): what can touch the ground.
_CONTACT_R_M = {
    "Hips": 0.10, "Spine": 0.10, "Spine1": 0.10, "Spine2": 0.10, "Neck": 0.06, "Head": 0.09,
    "LeftShoulder": 0.07, "RightShoulder": 0.07,
    "LeftUpLeg": 0.08, "LeftLeg": 0.05, "LeftFoot": 0.08, "LeftToe": 0.02,
    "RightUpLeg": 0.08, "RightLeg": 0.05, "RightFoot": 0.08, "RightToe": 0.02,
    "LeftArm": 0.05, "LeftForeArm": 0.04, "LeftHand": 0.04,
    "RightArm": 0.05, "RightForeArm": 0.04, "RightHand": 0.04,
}  # fmt: skip
# Segment masses lumped at joints (fractions of body mass), for the centre of mass in flight.
_MASS = {
    "Hips": 0.14, "Spine": 0.09, "Spine1": 0.09, "Spine2": 0.10, "Neck": 0.02, "Head": 0.07,
    "LeftUpLeg": 0.06, "LeftLeg": 0.07, "LeftFoot": 0.03, "LeftToe": 0.01,
    "RightUpLeg": 0.06, "RightLeg": 0.07, "RightFoot": 0.03, "RightToe": 0.01,
    "LeftShoulder": 0.01, "LeftArm": 0.025, "LeftForeArm": 0.02, "LeftHand": 0.01,
    "RightShoulder": 0.01, "RightArm": 0.025, "RightForeArm": 0.02, "RightHand": 0.01,
}  # fmt: skip

Track = dict[str, np.ndarray]  # joint -> (T, 3) channel values Zrotation, Yrotation, Xrotation in degrees
Key = tuple[float, dict[str, tuple[float, float, float]]]  # (time s, joint -> (z, y, x) deg)


def _skeleton() -> BvhSkeleton:
    root = ["Xposition", "Yposition", "Zposition", "Zrotation", "Yrotation", "Xrotation"]
    return BvhSkeleton(
        names=list(_NAMES),
        parents=[_NAMES.index(p) if p else -1 for _, p, _ in _JOINTS],
        offsets=np.array([o for _, _, o in _JOINTS], dtype=np.float64),
        channels=[root if not p else ["Zrotation", "Yrotation", "Xrotation"] for _, p, _ in _JOINTS],
    )


_SKELETON = _skeleton()
