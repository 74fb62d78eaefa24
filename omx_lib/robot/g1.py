"""Unitree G1 (29 DoF) constants: joint/body order, motors, PD gains, action scale, default pose.

Numbers come from the OmniXtreme paper's appendix ("Actuator Modeling" table, "Unitree G1
Joint-to-Motor Mapping" table, "PD control") unless a comment names another source.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# MuJoCo joint order of mjlab's g1.xml (g1_29dof_rev_1_0), free joint excluded.
JOINT_NAMES: tuple[str, ...] = (
    "left_hip_pitch_joint", "left_hip_roll_joint", "left_hip_yaw_joint", "left_knee_joint",
    "left_ankle_pitch_joint", "left_ankle_roll_joint",
    "right_hip_pitch_joint", "right_hip_roll_joint", "right_hip_yaw_joint", "right_knee_joint",
    "right_ankle_pitch_joint", "right_ankle_roll_joint",
    "waist_yaw_joint", "waist_roll_joint", "waist_pitch_joint",
    "left_shoulder_pitch_joint", "left_shoulder_roll_joint", "left_shoulder_yaw_joint",
    "left_elbow_joint", "left_wrist_roll_joint", "left_wrist_pitch_joint", "left_wrist_yaw_joint",
    "right_shoulder_pitch_joint", "right_shoulder_roll_joint", "right_shoulder_yaw_joint",
    "right_elbow_joint", "right_wrist_roll_joint", "right_wrist_pitch_joint", "right_wrist_yaw_joint",
)  # fmt: skip

# MuJoCo body order, world excluded.
BODY_NAMES: tuple[str, ...] = (
    "pelvis",
    "left_hip_pitch_link", "left_hip_roll_link", "left_hip_yaw_link", "left_knee_link",
    "left_ankle_pitch_link", "left_ankle_roll_link",
    "right_hip_pitch_link", "right_hip_roll_link", "right_hip_yaw_link", "right_knee_link",
    "right_ankle_pitch_link", "right_ankle_roll_link",
    "waist_yaw_link", "waist_roll_link", "torso_link",
    "left_shoulder_pitch_link", "left_shoulder_roll_link", "left_shoulder_yaw_link",
    "left_elbow_link", "left_wrist_roll_link", "left_wrist_pitch_link", "left_wrist_yaw_link",
    "right_shoulder_pitch_link", "right_shoulder_roll_link", "right_shoulder_yaw_link",
    "right_elbow_link", "right_wrist_roll_link", "right_wrist_pitch_link", "right_wrist_yaw_link",
)  # fmt: skip

NUM_JOINTS = len(JOINT_NAMES)
ANCHOR_BODY = "torso_link"
FOOT_BODIES: tuple[str, ...] = ("left_ankle_roll_link", "right_ankle_roll_link")
HAND_BODIES: tuple[str, ...] = ("left_wrist_yaw_link", "right_wrist_yaw_link")
KNEE_BODIES: tuple[str, ...] = ("left_knee_link", "right_knee_link")


@dataclass(frozen=True)
class Motor:
    """One row of the paper's actuator table: torque-speed envelope, friction and armature."""

    name: str
    tau_y1_nm: float  # torque ceiling while motoring, flat up to v_x1
    tau_y2_nm: float  # torque ceiling while braking (and at zero speed)
    v_x1_rad_s: float  # end of the flat part of the envelope
    v_x2_rad_s: float  # speed where the envelope reaches zero torque
    mu_s_nm: float  # Coulomb friction amplitude
    v_act_rad_s: float  # tanh velocity scale of the Coulomb term
    mu_d_nm_s_rad: float  # viscous friction coefficient
    armature_kg_m2: float  # reflected rotor inertia


MOTORS: dict[str, Motor] = {
    m.name: m
    for m in (
        Motor("5020-16", 24.8, 31.9, 30.86, 40.13, 0.6, 0.01, 0.06, 3.610e-03),
        Motor("7520-14.3", 71.0, 83.3, 22.63, 35.52, 1.6, 0.01, 0.16, 1.018e-02),
        Motor("7520-22.5", 111.0, 131.0, 14.5, 22.7, 2.4, 0.01, 0.24, 2.510e-02),
        Motor("4010-25", 4.8, 8.6, 15.3, 24.76, 0.6, 0.01, 0.06, 4.250e-03),
    )
}

# The paper's joint-to-motor table, keyed by joint type. Hip pitch is on the 7520-22.5 (unlike
# BeyondMimic, which uses the 7520-14.3 there).
_MOTOR_OF_JOINT_TYPE: dict[str, str] = {
    "hip_pitch": "7520-22.5", "hip_roll": "7520-22.5", "knee": "7520-22.5", "hip_yaw": "7520-14.3",
    "ankle_pitch": "5020-16", "ankle_roll": "5020-16",
    "waist_roll": "5020-16", "waist_pitch": "5020-16", "waist_yaw": "7520-14.3",
    "shoulder_pitch": "5020-16", "shoulder_roll": "5020-16", "shoulder_yaw": "5020-16",
    "elbow": "5020-16", "wrist_roll": "5020-16", "wrist_pitch": "4010-25", "wrist_yaw": "4010-25",
}  # fmt: skip

# Ankles and waist roll/pitch are 4-bar linkages driven by two 5020 motors. As in mjlab and
# BeyondMimic we take a 1:1 nominal linkage ratio, so the joint sees the sum of both motors:
# twice the armature (hence twice kp and kd) and twice the torque.
_PARALLEL_LINKAGE_TYPES = frozenset({"ankle_pitch", "ankle_roll", "waist_roll", "waist_pitch"})

# Per-joint effort limits of Unitree's g1_29dof_rev_1_0 URDF (N m), the tau_max of the action
# scale; mjlab's g1_constants.py uses the same values.
_TAU_MAX_URDF_OF_JOINT_TYPE: dict[str, float] = {
    "hip_pitch": 88.0, "hip_roll": 139.0, "hip_yaw": 88.0, "knee": 139.0,
    "ankle_pitch": 50.0, "ankle_roll": 50.0,
    "waist_yaw": 88.0, "waist_roll": 50.0, "waist_pitch": 50.0,
    "shoulder_pitch": 25.0, "shoulder_roll": 25.0, "shoulder_yaw": 25.0, "elbow": 25.0,
    "wrist_roll": 25.0, "wrist_pitch": 5.0, "wrist_yaw": 5.0,
}  # fmt: skip

NATURAL_FREQ_RAD_S = 2.0 * math.pi * 10.0  # paper, "PD control": 10 Hz
DAMPING_RATIO = 2.0
ACTION_SCALE_FACTOR = 0.25

# Default joint pose q0 (rad): mjlab's KNEES_BENT_KEYFRAME, which BeyondMimic's G1 task starts from.
_DEFAULT_POSE_OF_JOINT_TYPE: dict[str, float] = {
    "hip_pitch": -0.312, "knee": 0.669, "ankle_pitch": -0.363, "elbow": 0.6, "shoulder_pitch": 0.2,
}  # fmt: skip
_DEFAULT_SHOULDER_ROLL = 0.2  # left +, right -
DEFAULT_ROOT_HEIGHT_M = 0.76


def joint_type(joint_name: str) -> str:
    """'left_hip_pitch_joint' -> 'hip_pitch'."""
    base = joint_name.removesuffix("_joint")
    for side in ("left_", "right_"):
        base = base.removeprefix(side)
    return base


def motor_of(joint_name: str) -> Motor:
    return MOTORS[_MOTOR_OF_JOINT_TYPE[joint_type(joint_name)]]


def motors_per_joint(joint_name: str) -> int:
    return 2 if joint_type(joint_name) in _PARALLEL_LINKAGE_TYPES else 1


def _per_joint(fn) -> np.ndarray:
    return np.array([fn(j) for j in JOINT_NAMES], dtype=np.float64)


# No-load speed of each joint's motor (rad/s; the envelope's zero-torque speed, 1:1 linkages): the
# fastest the real joint can turn.
JOINT_SPEED_LIMIT_RAD_S: np.ndarray = _per_joint(lambda j: motor_of(j).v_x2_rad_s)
ARMATURE: np.ndarray = _per_joint(lambda j: motors_per_joint(j) * motor_of(j).armature_kg_m2)
KP: np.ndarray = ARMATURE * NATURAL_FREQ_RAD_S**2
KD: np.ndarray = 2.0 * ARMATURE * DAMPING_RATIO * NATURAL_FREQ_RAD_S
TAU_MAX_URDF: np.ndarray = _per_joint(lambda j: _TAU_MAX_URDF_OF_JOINT_TYPE[joint_type(j)])
ACTION_SCALE: np.ndarray = ACTION_SCALE_FACTOR * TAU_MAX_URDF / KP


def _default_pose(j: str) -> float:
    t = joint_type(j)
    if t == "shoulder_roll":
        return _DEFAULT_SHOULDER_ROLL if j.startswith("left") else -_DEFAULT_SHOULDER_ROLL
    return _DEFAULT_POSE_OF_JOINT_TYPE.get(t, 0.0)


DEFAULT_JOINT_POS: np.ndarray = _per_joint(_default_pose)
