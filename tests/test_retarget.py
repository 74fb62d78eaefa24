"""Human BVH -> G1 retargeting on the real LAFAN1 and CMU fixtures."""

from dataclasses import replace

import numpy as np
import pytest

from omx_lib.motion import bvh
from omx_lib.motion.retarget import RetargetConfig, lowest_points, retarget_human
from omx_lib.robot import g1
from omx_lib.robot.model import kinematic_model
from tests.conftest import fixture_file

CFG = RetargetConfig(progress=False)


def _crop(human: bvh.HumanMotion, seconds: float) -> bvh.HumanMotion:
    n = int(seconds * human.fps)
    return replace(human, keypoint_pos_w=human.keypoint_pos_w[:n])


@pytest.fixture(scope="module", params=["lafan1_dance1_subject2__bvhtools_test2.bvh", "cmu_12_01_walk.bvh"])
def retargeted(request):
    human = _crop(bvh.load_human_bvh(fixture_file(request.param)), 8.0)
    motion, quality = retarget_human(human, CFG)
    return human, motion, quality


def test_retarget_output_is_a_canonical_50fps_motion(retargeted):
    human, motion, _ = retargeted
    assert motion.fps == 50
    assert motion.num_frames == pytest.approx(human.keypoint_pos_w.shape[0] / human.fps * 50, abs=1)
    assert motion.body_pos_w.shape == (motion.num_frames, len(g1.BODY_NAMES), 3)
    assert np.all(np.isfinite(motion.joint_vel))


def test_feet_touch_the_ground_and_nothing_penetrates_beyond_1cm(retargeted):
    human, motion, quality = retargeted
    qpos = np.concatenate([motion.body_pos_w[:, 0], motion.body_quat_w[:, 0], motion.joint_pos], axis=1).astype(float)
    _, all_z, per_foot = lowest_points(qpos)
    # Ground offset: the soles of the frames where the human's foot is planted are on the floor, in
    # all but the lowest 5 % of them (those sink at most the allowed penetration).
    planted = per_foot[_planted_mask(human)]
    assert np.percentile(planted, 5.0) == pytest.approx(0.0, abs=3e-3)
    # The stance soles themselves are on it (the CMU walk's left foot rode 1.3-2.2 cm up, its marker
    # heights differing from the right's: 43 % of its planted frames within 1 cm).
    assert quality.planted_sole_on_floor_share >= 0.95
    assert -all_z.min() <= 0.01
    assert quality.max_penetration_m <= 0.01


def test_joint_limits_hold(retargeted):
    _, motion, quality = retargeted
    model = kinematic_model()
    assert np.all(motion.joint_pos >= model.jnt_range[1:, 0] - 1e-3)
    assert np.all(motion.joint_pos <= model.jnt_range[1:, 1] + 1e-3)
    assert quality.joint_limit_violations == 0


def test_keypoint_error_is_reported_and_small(retargeted):
    _, _, quality = retargeted
    # Mean distance of the ten tracked G1 bodies to their scaled human targets.
    assert 0.0 < quality.keypoint_error_mean_mm < 40.0
    assert quality.keypoint_error_max_mm >= quality.keypoint_error_mean_mm


def test_hands_follow_the_human_arms(retargeted):
    """A wrong arm mapping (left/right swap, bad frames) would fail this correlation."""
    human, motion, _ = retargeted
    t = np.arange(motion.num_frames) / motion.fps
    src_t = np.arange(human.keypoint_pos_w.shape[0]) / human.fps
    for side in ("left", "right"):
        human_rel = human.keypoint(f"{side}_wrist") - human.keypoint("pelvis")
        robot_rel = motion.body_pos_w[:, motion.body_index(f"{side}_wrist_yaw_link")] - motion.body_pos_w[:, 0]
        h = np.interp(t, src_t, human_rel[:, 2])
        if h.std() > 0.02:
            assert np.corrcoef(h, robot_rel[:, 2])[0, 1] > 0.8
        lateral = np.interp(t, src_t, human_rel[:, 1])
        assert np.sign(np.mean(robot_rel[:, 1])) == np.sign(np.mean(lateral))


def test_foot_orientation_targets_stay_continuous_when_the_foot_turns_past_90_degrees():
    """A hip yaw sweep to 170 degrees with the foot turned out: matching the foot's sideways axis to
    the hip line each frame flips it (and the target by 180 degrees) as the foot passes 90 degrees."""
    from omx_lib.motion.retarget import _target_frames

    t = np.linspace(0.0, 1.0, 60)
    yaw = np.deg2rad(170.0) * t
    n = t.size
    zeros = np.zeros((n, 3))

    def at(x, y, z):
        return zeros + np.array([x, y, z], dtype=float)

    kp = {
        "pelvis": at(0, 0, 0.9), "chest": at(0, 0, 1.2), "neck": at(0, 0, 1.45),
        "left_hip": at(0, 0.1, 0.9), "right_hip": at(0, -0.1, 0.9),
        "left_shoulder": at(0, 0.18, 1.4), "right_shoulder": at(0, -0.18, 1.4),
        "right_knee": at(0, -0.1, 0.5), "right_ankle": at(0, -0.1, 0.08), "right_toe": at(0.15, -0.1, 0.03),
        "left_knee": at(0.05, 0.1, 0.5), "left_ankle": at(0, 0.1, 0.08),
    }  # fmt: skip
    # The left foot turns out about the vertical through its ankle, the knee bent forward with it.
    kp["left_toe"] = kp["left_ankle"] + np.stack([0.15 * np.cos(yaw), 0.15 * np.sin(yaw), -0.05 + 0 * yaw], -1)
    kp["left_knee"] = kp["left_ankle"] + np.stack([0.05 * np.cos(yaw), 0.05 * np.sin(yaw), 0.42 + 0 * yaw], -1)
    foot = _target_frames(kp)["left_foot"]
    rel = np.einsum("tji,tjk->tik", foot[:-1], foot[1:])
    step_deg = np.rad2deg(np.arccos(np.clip((np.trace(rel, axis1=1, axis2=2) - 1) / 2, -1, 1)))
    assert step_deg.max() < 30.0
    # The target follows the foot: its x axis points from the ankle to the toe, seen from above.
    heading = np.rad2deg(np.arctan2(foot[:, 1, 0], foot[:, 0, 0]))
    assert np.allclose(heading, np.rad2deg(yaw), atol=1.0)


def _planted_mask(human: bvh.HumanMotion) -> np.ndarray:
    from omx_lib.motion.canonical import output_times
    from omx_lib.motion.retarget import _pin_feet, _scaled_keypoints

    _, times = output_times(human.keypoint_pos_w.shape[0], human.fps, CFG.fps)
    kp, _, _ = _scaled_keypoints(human, times)
    return _pin_feet(kp, 1.0 / CFG.fps, CFG)


def test_a_sunk_stretch_of_frames_is_lifted_alone_not_the_whole_clip():
    """The 4-minute LAFAN1 clip floated 6 cm: a few frames whose sole sank 6 cm set the ground offset
    of the whole clip. The offset comes from the planted frames; a sunk stretch is lifted alone."""
    from omx_lib.motion.retarget import ground_root

    human = _crop(bvh.load_human_bvh(fixture_file("cmu_12_01_walk.bvh")), 4.0)
    motion, _ = retarget_human(human, CFG)
    planted = _planted_mask(human)
    qpos = np.concatenate([motion.body_pos_w[:, 0], motion.body_quat_w[:, 0], motion.joint_pos], axis=1).astype(float)
    sunk = qpos.copy()
    sunk[100:107, 2] -= 0.06
    grounded = ground_root(sunk, planted, CFG)
    _, all_z, per_foot = lowest_points(grounded)
    # The planted soles stay on the floor (the single-lowest-frame rule lifted them all by 6 cm) ...
    assert np.percentile(per_foot[planted], 5.0) == pytest.approx(0.0, abs=3e-3)
    # ... and the sunk frames are lifted out of the floor.
    assert -all_z.min() <= 0.01
    far = np.r_[0:80, 127 : qpos.shape[0]]  # the smoothed lift reaches a few frames around the stretch
    assert np.allclose(grounded[far, 2], ground_root(qpos, planted, CFG)[far, 2], atol=1e-3)


def test_one_bad_target_stretch_cannot_throw_a_joint_faster_than_its_motor():
    """The left toe keypoint swung behind the ankle for five frames (the foot target turns 180 degrees
    and back, as the LAFAN1 clip's flip did): the IK follows only at the motors' no-load speeds."""
    human = _crop(bvh.load_human_bvh(fixture_file("cmu_12_01_walk.bvh")), 2.0)
    pos = human.keypoint_pos_w.copy()
    toe, ankle = bvh.KEYPOINTS.index("left_toe"), bvh.KEYPOINTS.index("left_ankle")
    mid = pos.shape[0] // 2
    foot = pos[mid : mid + 5, toe] - pos[mid : mid + 5, ankle]
    foot[:, :2] *= -1.0
    pos[mid : mid + 5, toe] = pos[mid : mid + 5, ankle] + foot
    glitched = replace(human, keypoint_pos_w=pos)

    def speed_over_limit(cfg: RetargetConfig) -> np.ndarray:
        motion, _ = retarget_human(glitched, cfg)
        return np.abs(np.diff(motion.joint_pos, axis=0)) * motion.fps / g1.JOINT_SPEED_LIMIT_RAD_S

    assert speed_over_limit(CFG).max() <= 1.02
    # Without the limit the same frames turn the knee ~1.8x faster than its motor can (what the limit fixes).
    assert speed_over_limit(RetargetConfig(progress=False, joint_speed_scale=0.0)).max() > 1.5


def test_a_human_standing_still_retargets_to_a_robot_standing_still_from_the_first_frame():
    """Every clip used to begin with the elbows swinging ~0.4 rad at up to ~10 rad/s: the first frame
    ended at a compromise with the default pose that the next frames closed. An expert's evaluation
    starts at the first frame, so that swing was a kick at every start."""
    human = _crop(bvh.load_human_bvh(fixture_file("cmu_12_01_walk.bvh")), 1.0)
    still = np.repeat(human.keypoint_pos_w[:1], human.keypoint_pos_w.shape[0], axis=0)
    motion, _ = retarget_human(replace(human, keypoint_pos_w=still), CFG)
    assert np.abs(motion.joint_vel).max() < 0.05
    assert np.abs(motion.joint_pos - motion.joint_pos[-1]).max() < 0.01


def _tilted(human: bvh.HumanMotion, slope: tuple[float, float]) -> bvh.HumanMotion:
    """The same capture on a floor z = slope . xy (a shear of the heights, as a tilted capture frame)."""
    pos = human.keypoint_pos_w.copy()
    pos[..., 2] += pos[..., :2] @ np.asarray(slope)
    return replace(human, keypoint_pos_w=pos)


def test_a_capture_on_a_tilted_floor_is_levelled_so_the_planted_soles_touch_it():
    """The CMU 12_01 walk's stance toes sink 3 cm over its 4 m (its capture floor is not level): with a
    level floor assumed, the robot's planted sole was within 1 cm of the floor in 21 % of the planted
    frames (43 % levelled). The same walk on a floor tilted one more degree: the fit finds the added
    slope along the walk (across it, over the 20 cm between the feet, a slope is barely seen, and the
    fit keeps it level) and the planted soles stay on the floor as well as on the original."""
    from omx_lib.motion.bvh import KEYPOINTS
    from omx_lib.motion.retarget import floor_slope

    level = bvh.load_human_bvh(fixture_file("cmu_12_01_walk.bvh"))
    added = np.tan(np.deg2rad(1.0)) * np.array([0.0, 1.0])  # the walk goes along y
    tilted = _tilted(level, tuple(added))

    def fitted(h: bvh.HumanMotion) -> np.ndarray:
        return floor_slope(dict(zip(KEYPOINTS, np.moveaxis(h.keypoint_pos_w, 1, 0), strict=True)), 1.0 / h.fps)

    assert np.allclose(fitted(tilted) - fitted(level), added, atol=np.tan(np.deg2rad(0.1)))
    _, q_level = retarget_human(level, CFG)
    _, q_tilted = retarget_human(tilted, CFG)
    assert q_level.planted_sole_on_floor_share >= 0.4
    assert q_tilted.planted_sole_on_floor_share >= q_level.planted_sole_on_floor_share - 0.05
    assert q_tilted.keypoint_error_mean_mm <= 1.1 * q_level.keypoint_error_mean_mm


def test_a_level_capture_is_left_level():
    """Stances on a level floor give no slope (the synthetic walk's floor is exactly level)."""
    from omx_lib.motion.bvh import KEYPOINTS
    from omx_lib.motion.retarget import floor_slope
    from omx_lib.motion.synthetic import generate

    human = bvh.human_from_clip(generate("walk"), "walk")
    raw = dict(zip(KEYPOINTS, np.moveaxis(human.keypoint_pos_w, 1, 0), strict=True))
    assert np.degrees(np.arctan(np.hypot(*floor_slope(raw, 1.0 / human.fps)))) < 0.01


def test_a_limb_stuck_on_its_joint_limits_is_solved_afresh_and_blended_into_at_motor_speeds():
    """Frame by frame, the IK wound the LAFAN1 dancer's right arm onto its shoulder-roll and elbow
    limits from ~35 s and left it there for ~30 s, the wrist up to 20 cm off, where a solve from the
    default pose reaches the targets within a millimetre. Such a frame is now solved afresh, and the
    joints blend into the fresh solution without exceeding any motor's no-load speed."""
    human = bvh.load_human_bvh(fixture_file("lafan1_dance1_subject2__bvhtools_test2.bvh"))
    clip = replace(human, keypoint_pos_w=human.keypoint_pos_w[int(33 * human.fps) : int(50 * human.fps)])
    _, stuck = retarget_human(clip, RetargetConfig(progress=False, reseed_error_m=0.0))
    motion, freed = retarget_human(clip, CFG)
    assert stuck.keypoint_error_mean_mm > 30.0  # the failure, reproduced
    assert freed.keypoint_error_mean_mm < 0.5 * stuck.keypoint_error_mean_mm
    assert "ik_reseeded" in freed.flagged_frames and "ik_reseeded" not in stuck.flagged_frames
    speed = np.abs(np.diff(motion.joint_pos, axis=0)) / motion.dt_s
    assert (speed <= g1.JOINT_SPEED_LIMIT_RAD_S * (1 + 1e-3)).all()


def _moved_keypoints(human: bvh.HumanMotion, names: tuple[str, ...], dz_m: np.ndarray) -> bvh.HumanMotion:
    pos = human.keypoint_pos_w.copy()
    for name in names:
        pos[:, bvh.KEYPOINTS.index(name), 2] += dz_m
    return replace(human, keypoint_pos_w=pos)


def _planted_sole_heights_m(human: bvh.HumanMotion, motion) -> np.ndarray:
    qpos = np.concatenate([motion.body_pos_w[:, 0], motion.body_quat_w[:, 0], motion.joint_pos], axis=1).astype(float)
    _, _, per_foot = lowest_points(qpos)
    planted = _planted_mask(human)
    return np.array([np.median(per_foot[planted[:, k], k]) for k in range(2)])


def test_a_foot_whose_markers_sit_higher_still_stands_on_the_floor():
    """Marker heights differ between a capture's feet (the CMU walk's by ~1 cm): one constant ground
    shift cannot put both stance soles on the floor. The left foot's markers 2 cm higher still: both
    soles stand on the floor, by moving the ankles, not the whole body, and with the knee targets
    following the ankles the tracking costs little (without that it rose 27 %, the knee missed)."""
    human = bvh.load_human_bvh(fixture_file("cmu_12_01_walk.bvh"))
    raised = _moved_keypoints(human, ("left_ankle", "left_toe"), np.full(human.keypoint_pos_w.shape[0], 0.02))
    motion, quality = retarget_human(raised, CFG)
    assert quality.planted_sole_on_floor_share >= 0.95
    assert np.all(_planted_sole_heights_m(raised, motion) < 0.005)
    # What this fixes: with the human's stance heights kept, the left foot stands ~3 cm up.
    kept, kept_quality = retarget_human(raised, RetargetConfig(progress=False, soles_to_floor=False))
    assert _planted_sole_heights_m(raised, kept)[0] > 0.02
    assert kept_quality.planted_sole_on_floor_share < 0.6
    assert quality.keypoint_error_mean_mm < 1.15 * kept_quality.keypoint_error_mean_mm


def test_a_capture_whose_height_drifts_keeps_its_soles_on_the_floor_and_its_posture():
    """A capture whose heights rise 3 cm and fall back over the clip (a marker set slipping; not a
    tilted floor, which the levelling takes out): the stance soles stay on the floor by moving the
    whole body with the drift (not by bending the legs 3 cm more)."""
    human = bvh.load_human_bvh(fixture_file("cmu_12_01_walk.bvh"))
    n = human.keypoint_pos_w.shape[0]
    drifted = _moved_keypoints(human, bvh.KEYPOINTS, 0.03 * np.sin(np.linspace(0.0, np.pi, n)))
    motion, quality = retarget_human(drifted, CFG)
    original, _ = retarget_human(human, CFG)
    assert quality.planted_sole_on_floor_share >= 0.95
    assert np.all(_planted_sole_heights_m(drifted, motion) < 0.005)
    # The pelvis goes where the undrifted capture's went (within 1.5 cm of the 3 cm drift).
    assert np.abs(motion.body_pos_w[:, 0, 2] - original.body_pos_w[:, 0, 2]).max() < 0.015
