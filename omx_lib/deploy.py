"""Sim-to-sim check of an exported expert: its ONNX file in a plain single-world MuJoCo loop.

Everything the loop needs comes from the ONNX metadata (`omx_lib.policy.metadata`): observation
terms in order, PD target convention, action scale, control rate. No torch and no project env:
the observations are rebuilt here in numpy from `mujoco.MjData`, as a robot-side controller
would, so that an error in the export or the metadata shows up as a tracking failure. The robot is
the project's MJCF (`omx_lib.robot.model.g1_model`: position servos with the paper's kp/kd).
The episode starts from the reference state of the clip's first frame with no noise and no
randomization and ends at the clip's end or at a termination (the thresholds in the metadata).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from omx_lib.motion import quat
from omx_lib.motion.canonical import Motion
from omx_lib.robot.model import g1_model

GRAVITY_W = np.array([0.0, 0.0, -1.0])


@dataclass
class DeployResult:
    success: bool
    steps: int
    mpjpe_mm: float


def onnx_metadata(path: Path) -> dict:
    import onnxruntime as ort

    session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    return {k: json.loads(v) for k, v in session.get_modelmeta().custom_metadata_map.items()}


def _rot6d(q: np.ndarray) -> np.ndarray:
    """First two columns of the rotation matrix, row-major (as the env's observation)."""
    return quat.to_matrix(q)[:, :2].reshape(6)


def _apply_inverse(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    return quat.rotate(quat.conj(q), v)


class _Robot:
    """Body poses and velocities of one MjData, indexed like the canonical motion (world excluded)."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.m, self.d = model, data

    def pos(self, b: int) -> np.ndarray:
        return self.d.xpos[b + 1].copy()

    def quat(self, b: int) -> np.ndarray:
        return self.d.xquat[b + 1].copy()


def _observation(meta: dict, terms: list, robot: _Robot, ref: dict, frame: int, last_action: np.ndarray) -> np.ndarray:
    d, anchor = robot.d, ref["anchor"]
    robot_pos, robot_q = robot.pos(anchor), robot.quat(anchor)
    ref_pos, ref_q = ref["body_pos_w"][frame, anchor], ref["body_quat_w"][frame, anchor]
    pelvis_q = d.qpos[3:7]
    values = {
        "ref_joint_pos": ref["joint_pos"][frame],
        "ref_joint_vel": ref["joint_vel"][frame],
        "anchor_pos_b": _apply_inverse(robot_q, ref_pos - robot_pos),
        "anchor_ori_b": _rot6d(quat.mul(quat.conj(robot_q), ref_q)),
        "base_lin_vel_b": _apply_inverse(pelvis_q, d.qvel[0:3]),  # the free joint's velocity is in the world frame
        "base_ang_vel_b": d.qvel[3:6].copy(),  # ... and its angular velocity in the body frame
        "joint_pos_rel": d.qpos[7:] - np.asarray(meta["default_joint_pos"]),
        "joint_vel": d.qvel[6:].copy(),
        "last_action": last_action,
    }
    out = np.concatenate([values[name] for name, _ in terms]).astype(np.float32)
    assert out.shape[0] == sum(size for _, size in terms)
    return out


def _terminated(meta: dict, robot: _Robot, ref: dict, frame: int) -> bool:
    t, a = meta["terminations"], ref["anchor"]
    robot_pos, robot_q = robot.pos(a), robot.quat(a)
    ref_pos, ref_q = ref["body_pos_w"][frame, a], ref["body_quat_w"][frame, a]
    if abs(ref_pos[2] - robot_pos[2]) > t["anchor_z_m"]:
        return True
    if abs(_apply_inverse(ref_q, GRAVITY_W)[2] - _apply_inverse(robot_q, GRAVITY_W)[2]) > t["anchor_gravity"]:
        return True
    # End effectors against the reference moved onto the robot anchor in x, y and heading.
    w, x, y, z = quat.mul(robot_q, quat.conj(ref_q))
    heading = np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    yaw = np.array([np.cos(0.5 * heading), 0.0, 0.0, np.sin(0.5 * heading)])
    for b in ref["end_effectors"]:
        z_ref = (np.array([robot_pos[0], robot_pos[1], ref_pos[2]]) + quat.rotate(yaw, ref["body_pos_w"][frame, b] - ref_pos))[2]
        if abs(z_ref - robot.pos(b)[2]) > t["end_effector_z_m"]:
            return True
    return False


def _torso_relative(pos: np.ndarray, torso_pos: np.ndarray, torso_q: np.ndarray) -> np.ndarray:
    return np.stack([_apply_inverse(torso_q, p - torso_pos) for p in pos])


def _start_state(ref: dict, frame: int, lower: np.ndarray, upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(qpos, qvel) of the reference at `frame`, as the env initializes an episode."""
    root_pos, root_q = ref["body_pos_w"][frame, 0], ref["body_quat_w"][frame, 0]
    qpos = np.concatenate([root_pos, root_q, np.clip(ref["joint_pos"][frame], lower, upper)])
    ang_vel_b = _apply_inverse(root_q, ref["body_ang_vel_w"][frame, 0])
    return qpos, np.concatenate([ref["body_lin_vel_w"][frame, 0], ang_vel_b, ref["joint_vel"][frame]])


def run_expert(onnx_path: Path, motion: Motion, start_frame: int = 0, num_frames: int | None = None) -> DeployResult:
    """One deterministic episode of the expert on `motion` from `start_frame` for `num_frames`
    frames (default: to the motion's end)."""
    import onnxruntime as ort

    meta = onnx_metadata(onnx_path)
    if meta.get("policy_kind") != "expert":
        raise ValueError(f"{onnx_path}: the deploy loop runs experts; this policy is a {meta.get('policy_kind')!r}")
    [spec] = meta["inputs"]
    session = ort.InferenceSession(str(onnx_path), providers=["CPUExecutionProvider"])
    model = g1_model()
    model.opt.timestep = meta["sim_dt_s"]
    data = mujoco.MjData(model)
    names = list(motion.body_names)
    fields = ("joint_pos", "joint_vel", "body_pos_w", "body_quat_w", "body_lin_vel_w", "body_ang_vel_w")
    ref = {k: getattr(motion, k) for k in fields}
    anchor = ref["anchor"] = names.index(meta["anchor_body"])
    ref["end_effectors"] = [names.index(b) for b in meta["end_effector_bodies"]]
    tracked = [names.index(b) for b in meta["tracked_bodies"] if b != meta["anchor_body"]]
    stop = motion.num_frames if num_frames is None else min(motion.num_frames, start_frame + num_frames)
    q0, scale = np.asarray(meta["default_joint_pos"]), np.asarray(meta["action_scale"])
    data.qpos[:], data.qvel[:] = _start_state(ref, start_frame, model.jnt_range[1:, 0], model.jnt_range[1:, 1])
    mujoco.mj_forward(model, data)
    decimation = round(1.0 / (meta["control_rate_hz"] * meta["sim_dt_s"]))
    robot, action, errors = _Robot(model, data), np.zeros(29, dtype=np.float32), []
    frame, success = start_frame, True
    while frame < stop - 1:
        obs = _observation(meta, spec["terms"], robot, ref, frame, action)
        action = session.run(None, {spec["name"]: obs[None]})[0][0].astype(np.float32)
        data.ctrl[:] = (ref["joint_pos"][frame] if meta["action_prior"] else q0) + scale * action
        for _ in range(decimation):
            mujoco.mj_step(model, data)
        frame += 1
        robot_rel = _torso_relative(np.stack([robot.pos(b) for b in tracked]), robot.pos(anchor), robot.quat(anchor))
        ref_pos, ref_q = ref["body_pos_w"][frame], ref["body_quat_w"][frame]
        ref_rel = _torso_relative(ref_pos[tracked], ref_pos[anchor], ref_q[anchor])
        errors.append(np.linalg.norm(robot_rel - ref_rel, axis=-1).mean())
        if _terminated(meta, robot, ref, frame):
            success = False
            break
    return DeployResult(success, len(errors), 1000.0 * float(np.mean(errors)))
