"""Motion complexity metrics and the six difficulty scores of the paper's appendix ("Motion
Complexity Metrics"), computed on a canonical G1 motion.

Choices where the appendix leaves room (written down here and in the report):
- ang_max is the peak torso angular speed |w| (rad/s); v_max and a_max are the peak joint speed
  (rad/s) and joint acceleration (rad/s^2, forward difference of joint_vel), i.e. the formulas the
  appendix writes out; the base linear velocity/acceleration it mentions are recorded unscored.
- contacts: a body is in contact while the lowest point of its collision geometry (capsule and
  sphere surfaces, in the frame's pose) is below the tolerance band above z = 0 (retargets
  penetrate the ground by 1-3.5 cm, so no z >= 0 test). Link origins would miss a planted hand:
  its capsule reaches ~11 cm beyond the wrist link. The knee link's linkage-brace capsule is left
  out: it runs down the shin to 4.4 cm above the floor when standing, inside the band.
- airborne: both feet out of contact (h_air = the same band).
- robust companions beside the paper's peaks (which one glitch frame decides): the 99th
  percentile of joint speed and acceleration (over frames and joints), scored with the same
  divisors, and the glitch frames: frames whose peak joint acceleration exceeds GLITCH_FACTOR times
  the motion's 99th percentile and GLITCH_MIN_RAD_S2. The radar uses the paper's scores.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from functools import lru_cache

import numpy as np

from omx_lib.motion import quat
from omx_lib.motion.canonical import Motion
from omx_lib.robot import g1
from omx_lib.robot.geometry import lowest_point_per_body
from omx_lib.robot.model import kinematic_model

CONTACT_BODIES: tuple[str, ...] = g1.FOOT_BODIES + g1.HAND_BODIES + g1.KNEE_BODIES
CONTACT_BAND_M = 0.05
GLITCH_FACTOR = 3.0
GLITCH_MIN_RAD_S2 = 200.0
SCORE_AXES: tuple[str, ...] = ("ang", "v", "a", "com", "air", "sw")
SCORE_LABELS: dict[str, str] = {
    "ang": "base angular velocity",
    "v": "joint velocity",
    "a": "joint acceleration",
    "com": "CoM vertical speed",
    "air": "airborne ratio",
    "sw": "contact switch",
}


@dataclass
class MotionMetrics:
    ang_max_rad_s: float
    v_max_rad_s: float
    a_max_rad_s2: float
    j_max_rad_s3: float
    base_lin_vel_max_m_s: float
    base_lin_acc_max_m_s2: float
    com_vz_max_m_s: float
    airborne_ratio: float
    contact_switch_hz: float
    v_p99_rad_s: float
    a_p99_rad_s2: float
    glitch_frames: list[int]


@dataclass
class DifficultyScores:
    ang: float
    v: float
    a: float
    com: float
    air: float
    sw: float

    v_p99: float  # robust companions: not in SCORE_AXES, so not on the radar
    a_p99: float

    def vector(self) -> np.ndarray:
        return np.array([getattr(self, k) for k in SCORE_AXES])


@lru_cache(maxsize=1)
def _body_masses() -> tuple[np.ndarray, np.ndarray]:
    """Body masses (B,) and local CoM offsets (B,3)."""
    model = kinematic_model()
    return model.body_mass[1:].copy(), model.body_ipos[1:].copy()


def com_pos_w(motion: Motion) -> np.ndarray:
    """Whole-body centre of mass (T,3) in m."""
    mass, ipos = _body_masses()
    offsets = np.broadcast_to(ipos, motion.body_pos_w.shape)
    body_com = motion.body_pos_w + quat.rotate(motion.body_quat_w.astype(np.float64), offsets)
    return np.einsum("b,tbi->ti", mass, body_com) / mass.sum()


def contact_states(motion: Motion, band_m: float = CONTACT_BAND_M) -> np.ndarray:
    """Binary contact state (T,K) of CONTACT_BODIES."""
    qpos = np.concatenate([motion.body_pos_w[:, 0], motion.body_quat_w[:, 0], motion.joint_pos], axis=1).astype(np.float64)
    return lowest_point_per_body(qpos, CONTACT_BODIES, skip=("linkage_brace",)) < band_m


def motion_metrics(motion: Motion, band_m: float = CONTACT_BAND_M) -> MotionMetrics:
    dt = motion.dt_s
    qd = motion.joint_vel.astype(np.float64)
    qdd = np.diff(qd, axis=0) / dt
    qddd = np.diff(qdd, axis=0) / dt
    torso = motion.body_index(g1.ANCHOR_BODY)
    base_v = motion.body_lin_vel_w[:, torso].astype(np.float64)
    base_a = np.diff(base_v, axis=0) / dt
    com_vz = np.gradient(com_pos_w(motion)[:, 2], dt)
    contacts = contact_states(motion, band_m)
    feet = [CONTACT_BODIES.index(b) for b in g1.FOOT_BODIES]
    switches = np.any(contacts[1:] != contacts[:-1], axis=1).sum()

    def peak(x: np.ndarray) -> float:
        return float(np.abs(x).max()) if x.size else 0.0

    def p99(x: np.ndarray) -> float:
        return float(np.percentile(np.abs(x), 99.0)) if x.size else 0.0

    frame_peak = np.abs(qdd).max(axis=1) if qdd.size else np.zeros(0)
    glitch = np.flatnonzero((frame_peak > GLITCH_FACTOR * p99(qdd)) & (frame_peak > GLITCH_MIN_RAD_S2))

    return MotionMetrics(
        ang_max_rad_s=float(np.linalg.norm(motion.body_ang_vel_w[:, torso], axis=-1).max()),
        v_max_rad_s=peak(qd),
        a_max_rad_s2=peak(qdd),
        j_max_rad_s3=peak(qddd),
        base_lin_vel_max_m_s=float(np.linalg.norm(base_v, axis=-1).max()),
        base_lin_acc_max_m_s2=float(np.linalg.norm(base_a, axis=-1).max()) if base_a.size else 0.0,
        com_vz_max_m_s=peak(com_vz),
        airborne_ratio=float(np.mean(~contacts[:, feet].any(axis=1))),
        contact_switch_hz=float(switches / ((motion.num_frames - 1) * dt)),
        v_p99_rad_s=p99(qd),
        a_p99_rad_s2=p99(qdd),
        glitch_frames=[int(f) for f in glitch],
    )


def difficulty_scores(m: MotionMetrics) -> DifficultyScores:
    """The appendix's clamped linear normalizations to [0, 1]."""
    return DifficultyScores(
        ang=min(m.ang_max_rad_s / 20.0, 1.0),
        v=min(m.v_max_rad_s / 20.0, 1.0),
        a=min(m.a_max_rad_s2 / 200.0, 1.0),
        com=min(m.com_vz_max_m_s / 2.0, 1.0),
        air=float(np.clip(m.airborne_ratio, 0.0, 1.0)),
        sw=min(m.contact_switch_hz / 10.0, 1.0),
        v_p99=min(m.v_p99_rad_s / 20.0, 1.0),
        a_p99=min(m.a_p99_rad_s2 / 200.0, 1.0),
    )


def score_motion(motion: Motion) -> dict:
    metrics = motion_metrics(motion)
    return {"metrics": asdict(metrics), "scores": asdict(difficulty_scores(metrics))}
