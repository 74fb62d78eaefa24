"""Readers of ready-made G1 motions: Unitree-retargeted CSV and BeyondMimic/mjlab npz."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from omx_lib.errors import InputError
from omx_lib.motion import quat
from omx_lib.motion.canonical import Motion, forward_kinematics, motion_from_root_and_joints
from omx_lib.robot import g1

CSV_COLUMNS = 3 + 4 + g1.NUM_JOINTS
QUAT_NORM_TOL = 0.01

# Isaac Lab orders articulation joints breadth-first over the kinematic tree; for the G1 that is
# this interleaving of left/right/waist chains (fixture README, checked by FK on the G1 MJCF).
ISAAC_JOINT_ORDER: tuple[str, ...] = (
    "left_hip_pitch_joint", "right_hip_pitch_joint", "waist_yaw_joint",
    "left_hip_roll_joint", "right_hip_roll_joint", "waist_roll_joint",
    "left_hip_yaw_joint", "right_hip_yaw_joint", "waist_pitch_joint",
    "left_knee_joint", "right_knee_joint", "left_shoulder_pitch_joint", "right_shoulder_pitch_joint",
    "left_ankle_pitch_joint", "right_ankle_pitch_joint", "left_shoulder_roll_joint", "right_shoulder_roll_joint",
    "left_ankle_roll_joint", "right_ankle_roll_joint", "left_shoulder_yaw_joint", "right_shoulder_yaw_joint",
    "left_elbow_joint", "right_elbow_joint", "left_wrist_roll_joint", "right_wrist_roll_joint",
    "left_wrist_pitch_joint", "right_wrist_pitch_joint", "left_wrist_yaw_joint", "right_wrist_yaw_joint",
)  # fmt: skip
ISAAC_TO_MUJOCO = np.array([ISAAC_JOINT_ORDER.index(n) for n in g1.JOINT_NAMES])
NPZ_KEYS = ("fps", "joint_pos", "body_pos_w", "body_quat_w")
FK_MATCH_TOL_M = 0.005


def _check_root_quat(path: str | Path, q: np.ndarray) -> None:
    norm = np.linalg.norm(q, axis=-1)
    bad = np.flatnonzero(np.abs(norm - 1.0) > QUAT_NORM_TOL)
    if bad.size:
        raise InputError(path, f"non-unit root quaternion at row {bad[0]} (norm {norm[bad[0]]:.4f})")


def read_g1_csv(path: str | Path, fps: float) -> Motion:
    """Unitree G1 CSV: no header; root xyz (m), root quaternion x, y, z, w, 29 joints (rad), MuJoCo order.

    The frame rate is not in the file, so the caller gives it (from params).
    """
    path = Path(path)
    if not fps or fps <= 0:
        raise InputError(path, f"a G1 CSV needs its frame rate from params (fps), got {fps!r}")
    rows = []
    for i, line in enumerate(path.read_text().splitlines()):
        if not line.strip():
            continue
        cells = line.split(",")
        if len(cells) != CSV_COLUMNS:
            raise InputError(path, f"row {i} has {len(cells)} columns, a G1 CSV has {CSV_COLUMNS} (root xyz, quat xyzw, joints)")
        try:
            rows.append([float(c) for c in cells])
        except ValueError:
            raise InputError(path, f"row {i} holds a non-numeric value") from None
    data = np.array(rows, dtype=np.float64).reshape(-1, CSV_COLUMNS)
    if not np.all(np.isfinite(data)):
        raise InputError(path, f"NaN or inf in row {int(np.argwhere(~np.isfinite(data))[0, 0])}")
    if data.shape[0] < 2:
        raise InputError(path, f"holds {data.shape[0]} row(s); a motion needs at least 2")
    quat_xyzw = data[:, 3:7]
    _check_root_quat(path, quat_xyzw)
    quat_wxyz = quat_xyzw[:, [3, 0, 1, 2]]
    return motion_from_root_and_joints(data[:, :3], quat_wxyz, data[:, 7:], fps, str(path))


def _fk_body_match_error(
    joint_pos: np.ndarray, root_pos: np.ndarray, root_quat: np.ndarray, body_pos_w: np.ndarray
) -> tuple[float, np.ndarray]:
    """Max over G1 bodies of the distance (m) to the nearest stored body, and that body's index."""
    fk_pos, _ = forward_kinematics(root_pos, root_quat, joint_pos)
    dist = np.linalg.norm(fk_pos[:, :, None, :] - body_pos_w[:, None, :, :], axis=-1).max(axis=0)
    nearest = dist.argmin(axis=1)
    return float(dist.min(axis=1).max()), nearest


def detect_joint_order(path: str | Path, joint_pos: np.ndarray, body_pos_w: np.ndarray, body_quat_w: np.ndarray) -> str:
    """'mujoco' or 'isaac', decided by which reading of the joint columns reproduces the stored
    body positions by FK; an InputError if neither does."""
    probe = np.unique(np.linspace(0, joint_pos.shape[0] - 1, 16).astype(int))
    root_pos, root_quat = body_pos_w[probe, 0].astype(np.float64), quat.normalize(body_quat_w[probe, 0].astype(np.float64))
    errors = {}
    for order, columns in (("mujoco", np.arange(g1.NUM_JOINTS)), ("isaac", ISAAC_TO_MUJOCO)):
        errors[order], _ = _fk_body_match_error(joint_pos[probe][:, columns], root_pos, root_quat, body_pos_w[probe])
        if errors[order] < FK_MATCH_TOL_M:
            return order
    raise InputError(
        path,
        "joint order is neither MuJoCo nor Isaac Lab: FK of the joint columns misses the stored body "
        f"positions by {1000 * min(errors.values()):.0f} mm at best",
    )


def read_beyondmimic_npz(path: str | Path) -> Motion:
    """BeyondMimic/mjlab npz in MuJoCo or Isaac Lab breadth-first order (names stored or not).

    The first stored body must be the root (pelvis), as both tools write it.
    """
    path = Path(path)
    try:
        d = np.load(path)
    except Exception as e:
        raise InputError(path, f"not a readable npz ({type(e).__name__})") from None
    with d:
        missing = [k for k in NPZ_KEYS if k not in d.files]
        if missing:
            raise InputError(path, f"npz misses keys {missing} (BeyondMimic layout needs {list(NPZ_KEYS)})")
        fps = float(np.asarray(d["fps"]).reshape(-1)[0])
        joint_pos, body_pos_w, body_quat_w = (np.asarray(d[k], dtype=np.float64) for k in NPZ_KEYS[1:])
        names = tuple(str(n) for n in d["joint_names"]) if "joint_names" in d.files else None
    if joint_pos.ndim != 2 or joint_pos.shape[1] != g1.NUM_JOINTS:
        raise InputError(path, f"joint_pos has shape {joint_pos.shape}, expected (T, {g1.NUM_JOINTS})")
    if body_pos_w.ndim != 3 or body_pos_w.shape[:1] != joint_pos.shape[:1] or body_quat_w.shape[:2] != body_pos_w.shape[:2]:
        raise InputError(path, f"body arrays {body_pos_w.shape}, {body_quat_w.shape} do not match joint_pos {joint_pos.shape}")
    for k, arr in (("joint_pos", joint_pos), ("body_pos_w", body_pos_w), ("body_quat_w", body_quat_w)):
        if not np.all(np.isfinite(arr)):
            raise InputError(path, f"NaN or inf in {k}")
    if not fps > 0:
        raise InputError(path, f"fps must be positive, got {fps}")
    _check_root_quat(path, body_quat_w[:, 0])
    if names is not None:
        unknown = set(g1.JOINT_NAMES) - set(names)
        if unknown:
            raise InputError(path, f"joint_names lack G1 joints {sorted(unknown)[:3]}")
        joints = joint_pos[:, [names.index(n) for n in g1.JOINT_NAMES]]
    else:
        order = detect_joint_order(path, joint_pos, body_pos_w, body_quat_w)
        joints = joint_pos if order == "mujoco" else joint_pos[:, ISAAC_TO_MUJOCO]
    return motion_from_root_and_joints(body_pos_w[:, 0], body_quat_w[:, 0], joints, fps, str(path))
