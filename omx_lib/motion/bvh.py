"""BVH reading, forward kinematics and writing; known human skeletons (LAFAN1, CMU) and their keypoints."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from omx_lib.errors import InputError


@dataclass
class BvhSkeleton:
    names: list[str]
    parents: list[int]  # -1 for the root; parents precede children
    offsets: np.ndarray  # (J, 3) in file units
    channels: list[list[str]]  # per joint, e.g. ["Xposition", ..., "Zrotation", "Yrotation", "Xrotation"]

    @property
    def num_channels(self) -> int:
        return sum(len(c) for c in self.channels)


@dataclass
class BvhClip:
    skeleton: BvhSkeleton
    frames: np.ndarray  # (T, C) channel values in file units and degrees
    frame_time_s: float


@dataclass(frozen=True)
class HumanSkeletonKind:
    """A joint-naming convention of mocap skeletons: how to recognise it and where its keypoints are.
    Units and up axis are not part of it: they are read from each file (`file_unit`, `up_axis`)."""

    name: str
    keypoints: dict[str, str | tuple[str, ...]]  # canonical keypoint -> joint name in the file (the first present of several)

    def joint_name(self, keypoint: str, names: set[str]) -> str | None:
        """The file's joint for `keypoint` among its (bare) joint `names`, None if it has none."""
        options = self.keypoints[keypoint]
        return next((n for n in ((options,) if isinstance(options, str) else options) if n in names), None)


_LIMBS = {
    "pelvis": "Hips", "neck": "Neck", "head": "Head",
    "left_hip": "LeftUpLeg", "left_knee": "LeftLeg", "left_ankle": "LeftFoot",
    "right_hip": "RightUpLeg", "right_knee": "RightLeg", "right_ankle": "RightFoot",
    "left_shoulder": "LeftArm", "left_elbow": "LeftForeArm", "left_wrist": "LeftHand",
    "right_shoulder": "RightArm", "right_elbow": "RightForeArm", "right_wrist": "RightHand",
}  # fmt: skip


def _sided(names: dict[str, str], left: str, right: str) -> dict[str, str]:
    """Both sides' keypoints from one side's joint names, `{}` standing for the side's tag."""
    return {f"{side}_{k}": v.format(tag) for side, tag in (("left", left), ("right", right)) for k, v in names.items()}


# "cmu" also names Mixamo's skeleton (the same joint names, behind a "mixamorig:" namespace).
# "bandai_namco" is the Bandai Namco Research Motiondataset's naming; "biovision" the Collar / Shoulder /
# Elbow / Wrist and Hip / Knee / Ankle / Toe naming of 100STYLE and other Biovision-style exports, where
# "LeftShoulder" is the upper arm's joint (CMU's "LeftShoulder" is the collarbone) and the chest is the
# highest of up to four spine joints (100STYLE's Chest is at the small of the back, its Chest4 below the neck).
SKELETONS: tuple[HumanSkeletonKind, ...] = (
    HumanSkeletonKind("lafan1", {**_LIMBS, "chest": "Spine2", "left_toe": "LeftToe", "right_toe": "RightToe"}),
    HumanSkeletonKind("cmu", {**_LIMBS, "chest": "Spine1", "left_toe": "LeftToeBase", "right_toe": "RightToeBase"}),
    HumanSkeletonKind("bandai_namco", {"pelvis": "Hips", "neck": "Neck", "head": "Head", "chest": "Chest", **_sided(
        {"hip": "UpperLeg_{}", "knee": "LowerLeg_{}", "ankle": "Foot_{}", "toe": "Toes_{}", "shoulder": "UpperArm_{}",
         "elbow": "LowerArm_{}", "wrist": "Hand_{}"}, "L", "R")}),
    HumanSkeletonKind("biovision", {"pelvis": "Hips", "neck": "Neck", "head": "Head",
                                    "chest": ("Chest4", "Chest3", "Chest2", "Chest"), **_sided(
        {"hip": "{}Hip", "knee": "{}Knee", "ankle": "{}Ankle", "toe": "{}Toe", "shoulder": "{}Shoulder",
         "elbow": "{}Elbow", "wrist": "{}Wrist"}, "Left", "Right")}),
)  # fmt: skip
KEYPOINTS: tuple[str, ...] = tuple(SKELETONS[0].keypoints)

# Metres per file unit of the BVH files met in practice: LAFAN1 and Mixamo are in cm, the CMU
# database's cgspeed conversion in the ASF's unit (inch / 0.45, ~0.0564 m).
BVH_UNITS_M: dict[str, float] = {"m": 1.0, "cm": 0.01, "mm": 0.001, "inch": 0.0254, "foot": 0.3048, "cmu": 0.056444}
ADULT_LEG_M = 0.85  # thigh + shank of a ~1.75 m adult; a file's unit is the one that gives its leg the nearest length
LEG_RANGE_M = (0.4, 1.3)  # outside this, no unit makes the skeleton a human's

# A rotation taking each up axis a file may use to +Z. Y-up (x, y, z) -> Z-up (x, -z, y) is GMR's
# LAFAN1 loader's; the others are the same kind of quarter or half turn.
UP_TO_Z_UP: dict[str, np.ndarray] = {
    "+Y": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]),
    "-Y": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]]),
    "+Z": np.eye(3),
    "-Z": np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]),
    "+X": np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]),
    "-X": np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]),
}
UPRIGHT_HEAD_LEGS = 0.5  # a frame is upright along an axis when the head is this many leg lengths above the ankles


def _tokens(path: Path) -> list[str]:
    try:
        return path.read_text(errors="strict").split()
    except UnicodeDecodeError as e:
        raise InputError(path, f"not a text BVH file ({e.reason} at byte {e.start})") from None


def read_bvh(path: str | Path) -> BvhClip:
    """Parse a BVH file; every structural problem becomes an InputError naming the file."""
    path = Path(path)
    tok = _tokens(path)
    pos = 0

    def take() -> str:
        nonlocal pos
        if pos >= len(tok):
            raise InputError(path, "truncated BVH: the file ends inside the HIERARCHY section")
        pos += 1
        return tok[pos - 1]

    def number(what: str) -> float:
        t = take()
        try:
            return float(t)
        except ValueError:
            raise InputError(path, f"malformed BVH: expected a number for {what}, got {t!r}") from None

    if take() != "HIERARCHY":
        raise InputError(path, "malformed BVH: does not start with HIERARCHY")
    names: list[str] = []
    parents: list[int] = []
    offsets: list[list[float]] = []
    channels: list[list[str]] = []
    stack: list[int] = []
    end_site = 0
    kw = take()
    if kw != "ROOT":
        raise InputError(path, f"malformed BVH: expected ROOT, got {kw!r}")
    while True:
        if kw in ("ROOT", "JOINT"):
            name = take()
            if take() != "{":
                raise InputError(path, f"malformed BVH: expected '{{' after joint {name}")
            if take() != "OFFSET":
                raise InputError(path, f"malformed BVH: joint {name} has no OFFSET")
            off = [number(f"{name} OFFSET") for _ in range(3)]
            if take() != "CHANNELS":
                raise InputError(path, f"malformed BVH: joint {name} has no CHANNELS")
            n = int(number(f"{name} channel count"))
            ch = [take() for _ in range(n)]
            for c in ch:
                if c not in ("Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"):
                    raise InputError(path, f"malformed BVH: unknown channel {c!r} on joint {name}")
            names.append(name)
            parents.append(stack[-1] if stack else -1)
            offsets.append(off)
            channels.append(ch)
            stack.append(len(names) - 1)
        elif kw == "End":
            take()  # "Site"
            if take() != "{" or take() != "OFFSET":
                raise InputError(path, "malformed BVH: bad End Site block")
            for _ in range(3):
                number("End Site OFFSET")
            if take() != "}":
                raise InputError(path, "malformed BVH: End Site block not closed")
            end_site += 1
        elif kw == "}":
            if not stack:
                raise InputError(path, "malformed BVH: unbalanced '}'")
            stack.pop()
        elif kw == "MOTION":
            break
        else:
            raise InputError(path, f"malformed BVH: unexpected token {kw!r} in HIERARCHY")
        kw = take()
        if not stack and kw != "MOTION":
            raise InputError(path, f"malformed BVH: expected MOTION after the hierarchy, got {kw!r}")
    if stack:
        raise InputError(path, "malformed BVH: hierarchy not closed before MOTION")
    if take() != "Frames:":
        raise InputError(path, "malformed BVH: expected 'Frames:' after MOTION")
    num_frames = int(number("Frames"))
    if take() != "Frame" or take() != "Time:":
        raise InputError(path, "malformed BVH: expected 'Frame Time:'")
    frame_time = number("Frame Time")
    if not frame_time > 0:
        raise InputError(path, f"malformed BVH: Frame Time must be positive, got {frame_time}")
    skeleton = BvhSkeleton(names, parents, np.array(offsets, dtype=np.float64), channels)
    n_ch = skeleton.num_channels
    body = tok[pos:]
    if len(body) < num_frames * n_ch:
        got = len(body) // n_ch if n_ch else 0
        raise InputError(path, f"truncated BVH: header declares {num_frames} frames of {n_ch} channels, file holds {got}")
    if len(body) > num_frames * n_ch:
        raise InputError(path, f"malformed BVH: {len(body) - num_frames * n_ch} values beyond the declared {num_frames} frames")
    try:
        frames = np.array(body, dtype=np.float64).reshape(num_frames, n_ch)
    except ValueError:
        bad = next(t for t in body if not _is_float(t))
        raise InputError(path, f"malformed BVH: non-numeric value {bad!r} in MOTION") from None
    if not np.all(np.isfinite(frames)):
        row = int(np.argwhere(~np.isfinite(frames))[0, 0])
        raise InputError(path, f"malformed BVH: NaN or inf in frame {row}")
    if num_frames < 2:
        raise InputError(path, f"BVH holds {num_frames} frame(s); a motion needs at least 2")
    return BvhClip(skeleton, frames, frame_time)


def _is_float(t: str) -> bool:
    try:
        float(t)
        return True
    except ValueError:
        return False


def _axis_rotation(axis: str, angle_rad: np.ndarray) -> np.ndarray:
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    z, o = np.zeros_like(c), np.ones_like(c)
    if axis == "X":
        rows = [[o, z, z], [z, c, -s], [z, s, c]]
    elif axis == "Y":
        rows = [[c, z, s], [z, o, z], [-s, z, c]]
    else:
        rows = [[c, -s, z], [s, c, z], [z, z, o]]
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)


def forward_kinematics(clip: BvhClip) -> tuple[np.ndarray, np.ndarray]:
    """Global joint positions (T,J,3, file units) and rotations (T,J,3,3), in the file's axes."""
    sk = clip.skeleton
    t = clip.frames.shape[0]
    n = len(sk.names)
    pos = np.zeros((t, n, 3))
    rot = np.zeros((t, n, 3, 3))
    col = 0
    for j in range(n):
        local_r = np.broadcast_to(np.eye(3), (t, 3, 3)).copy()
        local_p = np.broadcast_to(sk.offsets[j], (t, 3)).copy()
        translated = False
        for c in sk.channels[j]:
            v = clip.frames[:, col]
            col += 1
            if c.endswith("rotation"):
                local_r = local_r @ _axis_rotation(c[0], np.deg2rad(v))
            else:
                if not translated:
                    local_p[:] = 0.0 if j > 0 else local_p
                    translated = True
                local_p[:, "XYZ".index(c[0])] = v
        p = sk.parents[j]
        if p < 0:
            pos[:, j] = local_p
            rot[:, j] = local_r
        else:
            pos[:, j] = pos[:, p] + np.einsum("tij,tj->ti", rot[:, p], local_p)
            rot[:, j] = rot[:, p] @ local_r
    return pos, rot


def _bare(name: str) -> str:
    """A joint name without its exporter's namespace ("mixamorig:Hips", "Armature|Hips" -> "Hips")."""
    return re.split(r"[:|]", name)[-1]


def detect_skeleton(path: str | Path, skeleton: BvhSkeleton) -> HumanSkeletonKind:
    names = {_bare(n) for n in skeleton.names}
    for kind in SKELETONS:
        if all(kind.joint_name(k, names) for k in KEYPOINTS):
            return kind
    raise InputError(
        path,
        f"unknown BVH skeleton: its joints match none of the {', '.join(k.name for k in SKELETONS)} namings "
        f"(first joints: {', '.join(skeleton.names[:6])})",
    )


def keypoint_joints(skeleton: BvhSkeleton, kind: HumanSkeletonKind) -> list[int]:
    """The file's joint index of every keypoint, in KEYPOINTS order."""
    bare = [_bare(n) for n in skeleton.names]
    return [bare.index(kind.joint_name(k, set(bare))) for k in KEYPOINTS]


def leg_length(skeleton: BvhSkeleton, joints: list[int]) -> float:
    """The left leg's thigh + shank in file units (bone lengths: the rest pose's bend does not matter)."""
    knee, ankle = joints[KEYPOINTS.index("left_knee")], joints[KEYPOINTS.index("left_ankle")]
    return float(np.linalg.norm(skeleton.offsets[knee]) + np.linalg.norm(skeleton.offsets[ankle]))


def file_unit(path: str | Path, leg: float) -> str:
    """The unit (a key of BVH_UNITS_M) that makes a leg of `leg` file units an adult's."""
    if not leg > 0:
        raise InputError(path, "BVH skeleton has a zero-length leg: cannot tell its unit")
    unit = min(BVH_UNITS_M, key=lambda u: abs(np.log(leg * BVH_UNITS_M[u] / ADULT_LEG_M)))
    leg_m = leg * BVH_UNITS_M[unit]
    if not LEG_RANGE_M[0] <= leg_m <= LEG_RANGE_M[1]:
        raise InputError(path, f"BVH leg is {leg:g} file units long: no unit of {sorted(BVH_UNITS_M)} makes it a human's")
    return unit


def up_axis(path: str | Path, pos: np.ndarray, joints: list[int], leg: float) -> str:
    """The axis (a key of UP_TO_Z_UP) along which the head is above the ankles (by half of a leg of
    `leg` file units) in the most frames: the up of a motion upright for most of it, however its
    rest pose lies (LAFAN1's points along -X)."""
    head = pos[:, joints[KEYPOINTS.index("head")]]
    ankles = pos[:, [joints[KEYPOINTS.index("left_ankle")], joints[KEYPOINTS.index("right_ankle")]]].mean(axis=1)
    rise = (head - ankles) / leg
    upright = {axis: float((rise[:, "XYZ".index(axis[1])] * (1.0 if axis[0] == "+" else -1.0) > UPRIGHT_HEAD_LEGS).mean())
               for axis in UP_TO_Z_UP}  # fmt: skip
    axis = max(upright, key=upright.get)
    if upright[axis] < 0.5:
        best = f"{axis}, {upright[axis]:.0%} of frames"
        raise InputError(path, f"BVH motion is upright along no axis in most frames (best: {best}): cannot tell its up axis")
    return axis


@dataclass
class HumanMotion:
    """Keypoint trajectories of a human in Z-up metres."""

    fps: float
    keypoint_pos_w: np.ndarray  # (T, K, 3) in KEYPOINTS order
    skeleton: str
    source: str
    unit: str  # the file's, a key of BVH_UNITS_M
    up_axis: str  # the file's, a key of UP_TO_Z_UP

    def keypoint(self, name: str) -> np.ndarray:
        return self.keypoint_pos_w[:, KEYPOINTS.index(name)]


def _drop_leading_pose_jumps(keypoints: np.ndarray) -> np.ndarray:
    """Drop leading frames that jump to the rest of the clip (cgspeed CMU files start with a T-pose)."""
    step = np.linalg.norm(np.diff(keypoints, axis=0), axis=-1).max(axis=-1)
    typical = float(np.median(step))
    start = 0
    while start < len(step) - 1 and step[start] > max(0.05, 10.0 * typical):
        start += 1
    return keypoints[start:]


def _frame_rate(frame_time_s: float) -> float:
    """Frames/s, snapped to an integer when the file's rounded frame time (e.g. 0.033333) implies one."""
    fps = 1.0 / frame_time_s
    return float(round(fps)) if abs(fps - round(fps)) < 1e-3 * fps else fps


def human_from_clip(clip: BvhClip, source: str | Path, unit: str = "auto", axis: str = "auto") -> HumanMotion:
    """Keypoints of a clip of a known skeleton, in Z-up metres. Its unit (a key of BVH_UNITS_M) and up
    axis (of UP_TO_Z_UP) are read from it unless given: a clip lying on the floor for most of its
    frames has no upright pose to read its up axis from."""
    kind = detect_skeleton(source, clip.skeleton)
    joints = keypoint_joints(clip.skeleton, kind)
    leg = leg_length(clip.skeleton, joints)
    unit = file_unit(source, leg) if unit == "auto" else unit
    pos, _ = forward_kinematics(clip)
    axis = up_axis(source, pos, joints, leg) if axis == "auto" else axis
    keypoints = _drop_leading_pose_jumps(pos[:, joints] * BVH_UNITS_M[unit] @ UP_TO_Z_UP[axis].T)
    return HumanMotion(_frame_rate(clip.frame_time_s), keypoints, kind.name, str(source), unit, axis)


def load_human_bvh(path: str | Path, unit: str = "auto", axis: str = "auto") -> HumanMotion:
    return human_from_clip(read_bvh(path), path, unit, axis)


def bvh_reading_problem(unit: str, axis: str) -> str | None:
    """What is wrong with a BVH unit / up axis given by the user ('auto': read from the file)."""
    if unit != "auto" and unit not in BVH_UNITS_M:
        return f"unit {unit!r} is not auto or one of {', '.join(BVH_UNITS_M)}"
    if axis != "auto" and axis not in UP_TO_Z_UP:
        return f"up_axis {axis!r} is not auto or one of {', '.join(UP_TO_Z_UP)}"
    return None


def write_bvh(path: str | Path, clip: BvhClip) -> None:
    """Write a clip as BVH text (parents must precede children, as read_bvh returns them)."""
    sk = clip.skeleton
    children: dict[int, list[int]] = {j: [] for j in range(len(sk.names))}
    for j, p in enumerate(sk.parents):
        if p >= 0:
            children[p].append(j)
    lines = ["HIERARCHY"]

    def emit(j: int, depth: int) -> None:
        ind = "\t" * depth
        lines.append(f"{ind}{'ROOT' if sk.parents[j] < 0 else 'JOINT'} {sk.names[j]}")
        lines.append(f"{ind}{{")
        lines.append(f"{ind}\tOFFSET {' '.join(f'{v:.6f}' for v in sk.offsets[j])}")
        lines.append(f"{ind}\tCHANNELS {len(sk.channels[j])} {' '.join(sk.channels[j])}")
        for c in children[j]:
            emit(c, depth + 1)
        if not children[j]:
            lines.append(f"{ind}\tEnd Site")
            lines.append(f"{ind}\t{{")
            lines.append(f"{ind}\t\tOFFSET 0.000000 0.000000 0.000000")
            lines.append(f"{ind}\t}}")
        lines.append(f"{ind}}}")

    emit(0, 0)
    lines += ["MOTION", f"Frames: {clip.frames.shape[0]}", f"Frame Time: {clip.frame_time_s:.8f}"]
    lines += [" ".join(f"{v:.5f}" for v in row) for row in clip.frames]
    from omx_lib.io import write_text

    write_text(path, "\n".join(lines) + "\n")
