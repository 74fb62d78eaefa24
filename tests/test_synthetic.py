"""Tests of the synthetic motion library: determinism, BVH round trip, ground contact and advertised features."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from omx_lib.motion import bvh, synthetic
from omx_lib.motion.bvh import KEYPOINTS, HumanMotion

CATALOGUE = (*synthetic.STANDARD, *synthetic.EXTREME)
UNSEEN = tuple(f"unseen_{i:02d}" for i in range(len(synthetic.STANDARD)))


@pytest.fixture(scope="module")
def clips() -> dict[str, bvh.BvhClip]:
    return {name: synthetic.generate(name) for name in (*CATALOGUE, *UNSEEN)}


@pytest.fixture(scope="module")
def files(clips: dict[str, bvh.BvhClip], tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    root = tmp_path_factory.mktemp("synthetic")
    paths = {}
    for name, clip in clips.items():
        paths[name] = root / f"{name}.bvh"
        bvh.write_bvh(paths[name], clip)
    return paths


@pytest.fixture(scope="module")
def motions(files: dict[str, Path]) -> dict[str, HumanMotion]:
    return {name: bvh.load_human_bvh(path) for name, path in files.items()}


def kp(motion: HumanMotion, name: str) -> np.ndarray:
    return motion.keypoint(name)


def feet_z(motion: HumanMotion) -> np.ndarray:
    """(T, 4) heights of both ankles and toes, m."""
    return np.stack([kp(motion, f"{s}_{p}")[:, 2] for s in ("left", "right") for p in ("ankle", "toe")], axis=-1)


def airborne(motion: HumanMotion, margin_m: float = 0.05) -> np.ndarray:
    """Frames where every ankle and toe is `margin_m` above its height in the (standing) first frame."""
    z = feet_z(motion)
    return np.all(z > z[0] + margin_m, axis=-1)


def trunk_angle_deg(motion: HumanMotion, horizontal: int) -> np.ndarray:
    """Unwrapped angle (deg) of the pelvis->neck vector in the plane of world axis `horizontal` and up."""
    v = kp(motion, "neck") - kp(motion, "pelvis")
    return np.rad2deg(np.unwrap(np.arctan2(v[:, horizontal], v[:, 2])))


def pelvis_angular_speed(motion: HumanMotion) -> np.ndarray:
    """Angular speed (rad/s) of a pelvis frame built from the hip axis and the pelvis->chest direction."""
    across = kp(motion, "left_hip") - kp(motion, "right_hip")
    up = kp(motion, "chest") - kp(motion, "pelvis")
    x = across / np.linalg.norm(across, axis=-1, keepdims=True)
    z = up - np.sum(up * x, axis=-1, keepdims=True) * x
    z /= np.linalg.norm(z, axis=-1, keepdims=True)
    r = np.stack([x, np.cross(z, x), z], axis=-1)
    rel = np.einsum("tji,tjk->tik", r[:-1], r[1:])
    cos = np.clip((np.trace(rel, axis1=1, axis2=2) - 1) / 2, -1.0, 1.0)
    return np.arccos(cos) * motion.fps


def test_library_lists_sets_in_order() -> None:
    lib = synthetic.library(3)
    assert list(lib) == [*synthetic.STANDARD, *synthetic.EXTREME, "unseen_00", "unseen_01", "unseen_02"]
    assert {lib[n] for n in synthetic.STANDARD} == {"standard"}
    assert {lib[n] for n in synthetic.EXTREME} == {"extreme"}
    assert lib["unseen_02"] == "unseen"
    assert list(synthetic.library(0)) == list(CATALOGUE)
    with pytest.raises(ValueError):
        synthetic.library(-1)


@pytest.mark.parametrize("name", ["backflip", "unseen_", "unseen_1", "unseen_x1", "Walk"])
def test_unknown_names_are_rejected(name: str) -> None:
    with pytest.raises(ValueError, match="unknown synthetic motion"):
        synthetic.generate(name)


def test_negative_seed_is_rejected() -> None:
    with pytest.raises(ValueError, match="seed"):
        synthetic.generate("unseen_00", seed=-1)


def test_generation_is_deterministic(clips: dict[str, bvh.BvhClip]) -> None:
    for name in ("walk", "cartwheel", "unseen_01"):
        again = synthetic.generate(name)
        np.testing.assert_array_equal(again.frames, clips[name].frames)
    np.testing.assert_array_equal(synthetic.generate("unseen_03", seed=7).frames, synthetic.generate("unseen_03", seed=7).frames)
    # The catalogue motions are fixed; only unseen variants depend on the seed.
    np.testing.assert_array_equal(synthetic.generate("kick", seed=5).frames, clips["kick"].frames)


@pytest.mark.parametrize("name", UNSEEN[:3])
def test_unseen_seeds_give_different_clips(name: str) -> None:
    a, b = synthetic.generate(name, seed=0).frames, synthetic.generate(name, seed=1).frames
    assert a.shape != b.shape or not np.allclose(a, b)


def test_unseen_variants_differ_from_their_base(clips: dict[str, bvh.BvhClip]) -> None:
    for base, variant in zip(synthetic.STANDARD, UNSEEN, strict=True):
        a, b = clips[base].frames, clips[variant].frames
        assert a.shape != b.shape or not np.allclose(a, b), variant


@pytest.mark.parametrize("name", [*CATALOGUE, *UNSEEN])
def test_round_trip_and_lafan1_skeleton(
    name: str, clips: dict[str, bvh.BvhClip], files: dict[str, Path], motions: dict[str, HumanMotion]
) -> None:
    clip = clips[name]
    back = bvh.read_bvh(files[name])
    assert back.skeleton.names == clip.skeleton.names
    assert back.skeleton.parents == clip.skeleton.parents
    assert back.skeleton.channels[0] == ["Xposition", "Yposition", "Zposition", "Zrotation", "Yrotation", "Xrotation"]
    assert all(c == ["Zrotation", "Yrotation", "Xrotation"] for c in back.skeleton.channels[1:])
    np.testing.assert_allclose(back.frames, clip.frames, atol=1e-4)
    assert back.frame_time_s == pytest.approx(1.0 / 30.0)
    assert bvh.detect_skeleton(files[name], back.skeleton).name == "lafan1"
    motion = motions[name]
    assert motion.skeleton == "lafan1"
    assert motion.keypoint_pos_w.shape == (clip.frames.shape[0], len(KEYPOINTS), 3)
    assert np.all(np.isfinite(motion.keypoint_pos_w))


@pytest.mark.parametrize("name", [*CATALOGUE, *UNSEEN])
def test_duration_and_adult_size(name: str, motions: dict[str, HumanMotion]) -> None:
    motion = motions[name]
    assert 4.0 <= motion.keypoint_pos_w.shape[0] / motion.fps <= 10.0
    if name != "kip_up":  # starts lying down
        height = kp(motion, "head")[0, 2] - min(kp(motion, "left_toe")[0, 2], kp(motion, "right_toe")[0, 2])
        assert 1.55 < height < 1.75  # head joint, not the top of the head


# Flexion (Xrotation, deg) limits of a flexible adult: knees bend one way, elbows the other.
JOINT_RANGES = {"Leg": (-1.0, 150.0), "ForeArm": (-150.0, 1.0), "UpLeg": (-140.0, 30.0), "Foot": (-45.0, 55.0)}


@pytest.mark.parametrize("name", [*CATALOGUE, *UNSEEN])
def test_joint_angles_stay_in_human_range(name: str, clips: dict[str, bvh.BvhClip]) -> None:
    clip = clips[name]
    for part, (lo, hi) in JOINT_RANGES.items():
        for side in ("Left", "Right"):
            col = 3 + 3 * clip.skeleton.names.index(side + part) + 2
            flexion = clip.frames[:, col]
            assert lo <= flexion.min() and flexion.max() <= hi, (side + part, flexion.min(), flexion.max())
    assert np.abs(np.diff(clip.frames[:, 3:], axis=0)).max() < 90.0  # no wrap-around jumps between frames


@pytest.mark.parametrize("name", [*CATALOGUE, *UNSEEN])
def test_nothing_goes_below_the_ground(name: str, motions: dict[str, HumanMotion]) -> None:
    assert motions[name].keypoint_pos_w[..., 2].min() > -0.01


_SUPPORTED_UNSEEN = [u for i, u in enumerate(UNSEEN) if synthetic.STANDARD[i % len(synthetic.STANDARD)] != "jog"]


@pytest.mark.parametrize("name", ["walk", "turn_in_place", "squat", "side_step", "arm_dance", "kick", *_SUPPORTED_UNSEEN])
def test_always_supported_motions_touch_the_ground_every_frame(name: str, motions: dict[str, HumanMotion]) -> None:
    """Jogs (and unseen jog variants) have flight phases, so they are not in this list."""
    lowest = motions[name].keypoint_pos_w[..., 2].min(axis=1)
    assert lowest.max() < 0.03  # a toe (2 cm above its contact) or a planted ankle is always down


@pytest.mark.parametrize("name", synthetic.STANDARD)
def test_standard_motions_have_no_jumps(name: str, motions: dict[str, HumanMotion]) -> None:
    up = airborne(motions[name], margin_m=0.03)
    if name != "jog":
        assert not np.any(up)
        return
    edges = np.diff(np.concatenate([[0], up.astype(int), [0]]))
    longest = (np.flatnonzero(edges == -1) - np.flatnonzero(edges == 1)).max()
    assert longest <= 4 and up.mean() < 0.15  # jogging flights are short


def test_walk_speed_and_planted_feet(motions: dict[str, HumanMotion]) -> None:
    walk = motions["walk"]
    pelvis = kp(walk, "pelvis")
    mid = slice(int(2.0 * walk.fps), int(4.5 * walk.fps))
    speed = np.linalg.norm(np.diff(pelvis[mid, :2], axis=0), axis=-1).mean() * walk.fps
    assert 1.0 < speed < 1.4
    stances = 0
    for part, grounded_below_m in (("toe", 0.03), ("ankle", 0.09)):  # 1 cm above their flat-foot heights
        for side in ("left", "right"):
            p = kp(walk, f"{side}_{part}")
            down = np.concatenate([[False], p[:, 2] < grounded_below_m, [False]])
            edges = np.diff(down.astype(int))
            for a, b in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1), strict=True):
                slide = np.linalg.norm(p[a:b, :2] - p[a, :2], axis=-1).max()
                assert slide < 0.03, (side, part, a / walk.fps, slide)
                stances += 1
    assert stances >= 16


def test_jog_is_fast_and_has_short_flights(clips: dict[str, bvh.BvhClip], motions: dict[str, HumanMotion]) -> None:
    jog = motions["jog"]
    pelvis = kp(jog, "pelvis")
    mid = slice(int(2.0 * jog.fps), int(4.0 * jog.fps))
    assert 2.2 < np.linalg.norm(np.diff(pelvis[mid, :2], axis=0), axis=-1).mean() * jog.fps < 2.8
    lowest = jog.keypoint_pos_w[..., 2].min(axis=1)
    assert np.mean(lowest > 0.025) > 0.05  # both feet off the ground, briefly, each step


@pytest.mark.parametrize("name", ["jump", "spin_jump"])
def test_jumps_leave_the_ground(name: str, motions: dict[str, HumanMotion]) -> None:
    up = airborne(motions[name])
    assert up.sum() >= 10
    rise = kp(motions[name], "pelvis")[:, 2].max() - kp(motions[name], "pelvis")[0, 2]
    assert rise > 0.25


def test_spin_jump_turns_a_full_circle_in_the_air(motions: dict[str, HumanMotion]) -> None:
    motion = motions["spin_jump"]
    across = kp(motion, "left_hip") - kp(motion, "right_hip")
    yaw = np.rad2deg(np.unwrap(np.arctan2(across[:, 1], across[:, 0])))
    assert yaw.max() - yaw.min() >= 300
    up = airborne(motion)
    first_flight = np.flatnonzero(up)[: up.sum() // 2]
    assert abs(yaw[first_flight[-1]] - yaw[first_flight[0]]) > 200  # most of the turn happens in flight


def test_cartwheel_wheels_over_the_hands(motions: dict[str, HumanMotion]) -> None:
    motion = motions["cartwheel"]
    # The character faces -Y in Z-up coordinates; a cartwheel turns the trunk in the x-z plane.
    turned = trunk_angle_deg(motion, horizontal=0)
    assert abs(turned[-1] - turned[0]) >= 300
    inverted = (kp(motion, "neck")[:, 2] - kp(motion, "pelvis")[:, 2]) < -0.3
    assert inverted.sum() >= 5
    hands = np.minimum(kp(motion, "left_wrist")[:, 2], kp(motion, "right_wrist")[:, 2])
    assert hands[inverted].max() < 0.06  # upside down means standing on the hands
    assert kp(motion, "pelvis")[-1, 2] > 0.85


def test_cartwheel_support_hand_does_not_slide(motions: dict[str, HumanMotion]) -> None:
    motion = motions["cartwheel"]
    lowest = np.argmin(motion.keypoint_pos_w[..., 2], axis=1)
    for side in ("left", "right"):
        k = KEYPOINTS.index(f"{side}_wrist")
        on = (lowest == k) & (motion.keypoint_pos_w[:, k, 2] < 0.05)
        both = on[1:] & on[:-1]
        step = np.linalg.norm(np.diff(motion.keypoint_pos_w[:, k, :2], axis=0), axis=-1)[both]
        assert both.sum() >= 5
        assert step.max() < 0.015  # a planted hand only rolls (4 cm radius), it does not skid


def test_forward_roll_rolls_low_over_the_back(motions: dict[str, HumanMotion]) -> None:
    motion = motions["forward_roll"]
    pitched = trunk_angle_deg(motion, horizontal=1)
    assert abs(pitched[-1] - pitched[0]) >= 300
    inverted = (kp(motion, "neck")[:, 2] - kp(motion, "pelvis")[:, 2]) < 0
    assert kp(motion, "pelvis")[inverted, 2].max() < 0.8
    assert kp(motion, "pelvis")[:, 2].min() < 0.2
    assert kp(motion, "pelvis")[-1, 2] > 0.85


def test_kip_up_goes_from_lying_to_standing_through_a_flight(motions: dict[str, HumanMotion]) -> None:
    motion = motions["kip_up"]
    pelvis = kp(motion, "pelvis")[:, 2]
    assert pelvis[0] < 0.35
    assert abs(kp(motion, "head")[0, 2] - pelvis[0]) < 0.1  # lying flat, head at pelvis height
    assert pelvis[-1] > 0.8
    lowest = motion.keypoint_pos_w[..., 2].min(axis=1)
    assert lowest.max() > 0.1  # the whole body leaves the ground during the kip


def test_kick_reaches_high(motions: dict[str, HumanMotion]) -> None:
    motion = motions["kick"]
    top = max(kp(motion, "left_ankle")[:, 2].max(), kp(motion, "right_ankle")[:, 2].max())
    assert top > 0.9


def test_extreme_set_is_clearly_harder(motions: dict[str, HumanMotion]) -> None:
    def mean_over(names: tuple[str, ...], score) -> float:
        return float(np.mean([score(motions[n]) for n in names]))

    scores = {
        "base angular speed": lambda m: pelvis_angular_speed(m).max(),
        "pelvis vertical speed": lambda m: np.abs(np.diff(kp(m, "pelvis")[:, 2])).max() * m.fps,
        "airborne ratio": lambda m: airborne(m, margin_m=0.03).mean(),
    }
    for axis, score in scores.items():
        standard, extreme = mean_over(synthetic.STANDARD, score), mean_over(synthetic.EXTREME, score)
        assert extreme > 2.0 * standard + 1e-3, (axis, standard, extreme)
