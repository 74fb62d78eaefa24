"""The canonical G1 motion (mjlab/BeyondMimic npz layout, MuJoCo order, names stored) and its builders."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from omx_lib.errors import InputError
from omx_lib.io import write_npz
from omx_lib.motion import quat
from omx_lib.robot import g1
from omx_lib.robot.model import kinematic_model

CANONICAL_FPS = 50.0
ARRAY_KEYS = ("joint_pos", "joint_vel", "body_pos_w", "body_quat_w", "body_lin_vel_w", "body_ang_vel_w")


@dataclass
class Motion:
    """A G1 reference motion at `fps` (frames/s); arrays are float32 in the units of their names."""

    fps: float
    joint_pos: np.ndarray  # (T, 29) rad
    joint_vel: np.ndarray  # (T, 29) rad/s
    body_pos_w: np.ndarray  # (T, B, 3) m
    body_quat_w: np.ndarray  # (T, B, 4) w, x, y, z
    body_lin_vel_w: np.ndarray  # (T, B, 3) m/s
    body_ang_vel_w: np.ndarray  # (T, B, 3) rad/s
    joint_names: tuple[str, ...] = g1.JOINT_NAMES
    body_names: tuple[str, ...] = g1.BODY_NAMES
    source: str = ""

    @property
    def num_frames(self) -> int:
        return int(self.joint_pos.shape[0])

    @property
    def dt_s(self) -> float:
        return 1.0 / self.fps

    @property
    def duration_s(self) -> float:
        return self.num_frames / self.fps

    def body_index(self, name: str) -> int:
        return self.body_names.index(name)

    def slice(self, start: int, stop: int) -> Motion:
        return Motion(
            self.fps,
            *(getattr(self, k)[start:stop] for k in ARRAY_KEYS),
            joint_names=self.joint_names,
            body_names=self.body_names,
            source=self.source,
        )

    def save(self, path: str | Path) -> None:
        arrays = {k: getattr(self, k).astype(np.float32) for k in ARRAY_KEYS}
        arrays["fps"] = np.array([self.fps])
        arrays["joint_names"] = np.array(self.joint_names)
        arrays["body_names"] = np.array(self.body_names)
        arrays["source"] = np.array(self.source)
        write_npz(path, arrays)


def load_canonical(path: str | Path) -> Motion:
    """Read a canonical npz written by `Motion.save` (names must be stored)."""
    with np.load(path) as d:
        missing = [k for k in (*ARRAY_KEYS, "fps", "joint_names", "body_names") if k not in d.files]
        if missing:
            raise InputError(path, f"not a canonical motion npz, missing keys {missing}")
        return Motion(
            float(d["fps"].reshape(-1)[0]),
            *(d[k] for k in ARRAY_KEYS),
            joint_names=tuple(str(n) for n in d["joint_names"]),
            body_names=tuple(str(n) for n in d["body_names"]),
            source=str(d["source"]) if "source" in d.files else "",
        )


def resample(times_in_s: np.ndarray, values: np.ndarray, times_out_s: np.ndarray) -> np.ndarray:
    """Linear interpolation along axis 0."""
    idx = np.clip(np.searchsorted(times_in_s, times_out_s, side="right") - 1, 0, len(times_in_s) - 2)
    u = (times_out_s - times_in_s[idx]) / (times_in_s[idx + 1] - times_in_s[idx])
    u = u.reshape((-1,) + (1,) * (values.ndim - 1))
    return values[idx] * (1.0 - u) + values[idx + 1] * u


def resample_quat(times_in_s: np.ndarray, q: np.ndarray, times_out_s: np.ndarray) -> np.ndarray:
    idx = np.clip(np.searchsorted(times_in_s, times_out_s, side="right") - 1, 0, len(times_in_s) - 2)
    u = (times_out_s - times_in_s[idx]) / (times_in_s[idx + 1] - times_in_s[idx])
    return quat.slerp(q[idx], q[idx + 1], u)


def output_times(num_frames_in: int, fps_in: float, fps_out: float) -> tuple[np.ndarray, np.ndarray]:
    t_in = np.arange(num_frames_in) / fps_in
    n_out = int(np.floor(t_in[-1] * fps_out + 1e-9)) + 1
    return t_in, np.arange(n_out) / fps_out


def forward_kinematics(root_pos_w: np.ndarray, root_quat_w: np.ndarray, joint_pos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Body positions (T,B,3) and orientations (T,B,4) of the G1 for each frame, MuJoCo body order."""
    model = kinematic_model()
    data = mujoco.MjData(model)
    n = root_pos_w.shape[0]
    pos = np.empty((n, model.nbody - 1, 3))
    rot = np.empty((n, model.nbody - 1, 4))
    for t in range(n):
        data.qpos[:3] = root_pos_w[t]
        data.qpos[3:7] = root_quat_w[t]
        data.qpos[7:] = joint_pos[t]
        mujoco.mj_kinematics(model, data)
        pos[t] = data.xpos[1:]
        rot[t] = data.xquat[1:]
    return pos, rot


def motion_from_root_and_joints(
    root_pos_w: np.ndarray,
    root_quat_w: np.ndarray,
    joint_pos: np.ndarray,
    fps_in: float,
    source: str,
    fps_out: float = CANONICAL_FPS,
) -> Motion:
    """Resample a root + joint trajectory to `fps_out` (slerp for the root), run FK, differentiate.

    Velocities are central finite differences (one-sided at the ends), as BeyondMimic's
    csv_to_npz does.
    """
    if root_pos_w.shape[0] < 2:
        raise InputError(source, "a motion needs at least 2 frames")
    root_quat_w = quat.make_continuous(quat.normalize(root_quat_w))
    t_in, t_out = output_times(root_pos_w.shape[0], fps_in, fps_out)
    root_pos = resample(t_in, root_pos_w, t_out)
    root_quat = resample_quat(t_in, root_quat_w, t_out)
    joints = resample(t_in, joint_pos, t_out)
    body_pos, body_quat = forward_kinematics(root_pos, root_quat, joints)
    dt = 1.0 / fps_out
    return Motion(
        fps_out,
        joints.astype(np.float32),
        np.gradient(joints, dt, axis=0).astype(np.float32),
        body_pos.astype(np.float32),
        body_quat.astype(np.float32),
        np.gradient(body_pos, dt, axis=0).astype(np.float32),
        quat.angular_velocity_w(quat.make_continuous(body_quat), dt).astype(np.float32),
        source=source,
    )
