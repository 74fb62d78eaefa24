"""Difficulty metrics against closed forms, and segmentation into clips."""

import numpy as np
import pytest

from omx_lib.motion.canonical import motion_from_root_and_joints
from omx_lib.motion.clips import segment_clips
from omx_lib.motion.difficulty import CONTACT_BAND_M, com_pos_w, difficulty_scores, motion_metrics
from omx_lib.robot import g1

FPS = 50.0
STAND_Z = 0.793  # pelvis height with straight legs and the soles on z = 0 (all joints at zero)


def _motion(root_z: np.ndarray, joints: np.ndarray | None = None, yaw_rate: float = 0.0, fps: float = FPS):
    n = root_z.shape[0]
    t = np.arange(n) / fps
    root_pos = np.stack([np.zeros(n), np.zeros(n), root_z], axis=1)
    half = 0.5 * yaw_rate * t
    root_quat = np.stack([np.cos(half), np.zeros(n), np.zeros(n), np.sin(half)], axis=1)
    joints = np.zeros((n, g1.NUM_JOINTS)) if joints is None else joints
    return motion_from_root_and_joints(root_pos, root_quat, joints, fps, "analytic", fps)


def test_joint_sine_peak_velocity_and_acceleration():
    n = 500
    t = np.arange(n) / FPS
    amp, omega = 0.8, 2 * np.pi * 1.5
    joints = np.zeros((n, g1.NUM_JOINTS))
    joints[:, g1.JOINT_NAMES.index("left_elbow_joint")] = amp * np.sin(omega * t)
    m = motion_metrics(_motion(np.full(n, STAND_Z), joints))
    assert m.v_max_rad_s == pytest.approx(amp * omega, rel=0.01)
    assert m.a_max_rad_s2 == pytest.approx(amp * omega**2, rel=0.01)
    s = difficulty_scores(m)
    assert s.v == pytest.approx(amp * omega / 20.0, rel=0.01)
    assert s.a == pytest.approx(amp * omega**2 / 200.0, rel=0.01)


def test_constant_yaw_rate_gives_base_angular_speed():
    n = 200
    m = motion_metrics(_motion(np.full(n, STAND_Z), yaw_rate=6.0))
    assert m.ang_max_rad_s == pytest.approx(6.0, rel=0.01)
    assert difficulty_scores(m).ang == pytest.approx(0.3, rel=0.01)


def test_ballistic_hops_airborne_ratio_com_speed_and_switch_rate():
    # Sampled at 1 kHz: finite differences across take-off underestimate the speed by g*dt, which is
    # 10 % of it at 50 Hz but 0.5 % here, so the closed form can be held to 1 %.
    fps = 1000.0
    g = 9.81
    flight_s, stance_s, hops = 0.4, 0.6, 5
    period = flight_s + stance_s
    n = int(hops * period * fps)
    t = np.arange(n) / fps
    phase = np.mod(t, period)
    in_flight = phase >= stance_s
    tf = np.where(in_flight, phase - stance_s, 0.0)
    v0 = g * flight_s / 2
    z = STAND_Z + np.where(in_flight, v0 * tf - 0.5 * g * tf**2, 0.0)
    motion = _motion(z, fps=fps)
    m = motion_metrics(motion)
    # Airborne: feet above the contact band, i.e. the part of each flight higher than the band.
    t_band = (v0 - np.sqrt(v0**2 - 2 * g * CONTACT_BAND_M)) / g
    expected_air = (flight_s - 2 * t_band) / period
    assert m.airborne_ratio == pytest.approx(expected_air, rel=0.01)
    # A rigid body: CoM vertical speed peaks at take-off / landing speed g * T_flight / 2.
    assert m.com_vz_max_m_s == pytest.approx(v0, rel=0.01)
    # Every foot, hand and knee state: only the feet switch, twice per hop (both together).
    switches = 2 * hops - (0 if in_flight[-1] else 1)
    assert m.contact_switch_hz == pytest.approx(switches / ((n - 1) / fps), rel=0.01)
    assert np.allclose(com_pos_w(motion)[:, 2] - z, com_pos_w(motion)[0, 2] - z[0], atol=1e-5)


def test_scores_are_clamped():
    m = motion_metrics(_motion(np.full(100, STAND_Z), yaw_rate=40.0))
    assert difficulty_scores(m).ang == 1.0


@pytest.mark.parametrize(
    ("frames", "expected"),
    [
        (300, [(0, 300)]),  # shorter than 10 s: one clip, unsegmented
        (500, [(0, 500)]),
        (1000, [(0, 500), (500, 1000)]),
        (1020, [(0, 500), (500, 1000)]),  # 0.4 s tail dropped
        (1100, [(0, 500), (500, 1000), (1000, 1100)]),  # 2 s tail kept
    ],
)
def test_segment_clips(frames, expected):
    clips = segment_clips(frames, 50.0)
    assert [(c.start_frame, c.stop_frame) for c in clips] == expected
    assert [c.index for c in clips] == list(range(len(expected)))


def test_one_glitch_frame_decides_the_peak_score_but_not_the_robust_one():
    n = 500
    t = np.arange(n) / FPS
    joints = np.zeros((n, g1.NUM_JOINTS))
    knee = g1.JOINT_NAMES.index("left_knee_joint")
    joints[:, knee] = 0.3 * np.sin(2 * np.pi * 0.5 * t)  # gentle: 3 rad/s^2 at most
    joints[250, knee] += 0.4  # one frame thrown 0.4 rad off: ~ 1000 rad/s^2
    m = motion_metrics(_motion(np.full(n, STAND_Z), joints))
    s = difficulty_scores(m)
    assert s.a == 1.0 and s.a_p99 < 0.05
    # The velocities are central differences, so the glitch spreads over the neighbouring frames.
    assert m.glitch_frames and min(m.glitch_frames) >= 248 and max(m.glitch_frames) <= 252
    joints[250, knee] -= 0.4
    clean = motion_metrics(_motion(np.full(n, STAND_Z), joints))
    assert clean.glitch_frames == [] and difficulty_scores(clean).a < 0.05


def test_a_planted_hand_is_a_contact_though_its_link_origin_is_high():
    """Contacts from the collision geometry: with the hand pointing down its capsule reaches ~19 cm
    below the wrist link's origin, so a test at the origin misses the planted hand."""
    from omx_lib.motion.difficulty import CONTACT_BODIES, contact_states
    from omx_lib.robot.geometry import lowest_point_per_body

    joints = np.zeros((10, g1.NUM_JOINTS))
    for name, angle in (("left_shoulder_pitch_joint", 1.0), ("left_elbow_joint", -1.0), ("left_wrist_pitch_joint", 1.6)):
        joints[:, g1.JOINT_NAMES.index(name)] = angle
    reaching = _motion(np.full(10, STAND_Z), np.clip(joints, -1.61, 1.61))
    qpos = np.concatenate([reaching.body_pos_w[:, 0], reaching.body_quat_w[:, 0], reaching.joint_pos], 1).astype(float)
    hand = CONTACT_BODIES.index(g1.HAND_BODIES[0])
    drop = lowest_point_per_body(qpos, CONTACT_BODIES)[0, hand] - 0.01  # the hand's lowest point to 1 cm
    planted = _motion(np.full(10, STAND_Z - drop), reaching.joint_pos)
    wrist_z = planted.body_pos_w[0, planted.body_index(g1.HAND_BODIES[0]), 2]
    assert wrist_z > 0.15  # the link origin alone says "in the air"
    assert contact_states(planted)[:, hand].all()
    assert not contact_states(reaching)[:, hand].any()
    knees = [CONTACT_BODIES.index(b) for b in g1.KNEE_BODIES]
    assert not contact_states(_motion(np.full(10, STAND_Z)))[:, knees].any()  # standing is no kneeling
