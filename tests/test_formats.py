"""Readers of BVH, G1 CSV and BeyondMimic npz on the real fixtures, and their bad-input errors."""

import numpy as np
import pytest

from omx_lib.errors import InputError
from omx_lib.motion import bvh
from omx_lib.motion.canonical import forward_kinematics, load_canonical
from omx_lib.motion.g1_formats import ISAAC_TO_MUJOCO, read_beyondmimic_npz, read_g1_csv
from omx_lib.robot import g1
from tests.conftest import fixture_file

NPZ = "G1_Take_102.bvh_60hz.npz"
GANGNAM = "G1_gangnam_style_V01.bvh_60hz.csv"
FIGHT = "fight1_subject2.csv"
LAFAN = "lafan1_dance1_subject2__bvhtools_test2.bvh"
CMU = "cmu_12_01_walk.bvh"


def test_isaac_order_npz_is_remapped_and_fk_reproduces_its_bodies():
    path = fixture_file(NPZ)
    motion = read_beyondmimic_npz(path)
    with np.load(path) as d:
        stored_pos, stored_quat, stored_joints = d["body_pos_w"], d["body_quat_w"], d["joint_pos"]
    assert motion.fps == 50 and motion.num_frames == stored_pos.shape[0]
    # The canonical joints are the stored columns permuted from Isaac Lab to MuJoCo order.
    assert np.allclose(motion.joint_pos, stored_joints[:, ISAAC_TO_MUJOCO])
    assert motion.joint_pos[0, g1.JOINT_NAMES.index("waist_yaw_joint")] == pytest.approx(stored_joints[0, 2])
    # FK of the remapped root pose and joints reproduces the file's own body positions within 1 mm:
    # every G1 body has a stored body that it matches on all frames.
    fk_pos, _ = forward_kinematics(stored_pos[:, 0].astype(float), stored_quat[:, 0].astype(float), motion.joint_pos)
    dist = np.linalg.norm(fk_pos[:, :, None] - stored_pos[:, None], axis=-1).max(axis=0)  # (30 G1, 32 stored)
    assert dist.min(axis=1).max() < 1e-3
    # Read as MuJoCo order instead, the same check misses by centimetres: the remap is what matters.
    wrong, _ = forward_kinematics(stored_pos[:, 0].astype(float), stored_quat[:, 0].astype(float), stored_joints)
    assert np.linalg.norm(wrong[:, :, None] - stored_pos[:, None], axis=-1).max(axis=0).min(axis=1).max() > 0.05


def _write_npz(path, **arrays):
    np.savez(path, **arrays)
    return path


def test_mujoco_order_npz_is_read_as_is(tmp_path):
    csv_motion = read_g1_csv(fixture_file(GANGNAM), 60.0).slice(0, 100)
    path = _write_npz(
        tmp_path / "mujoco_order.npz",
        fps=np.array([50]),
        joint_pos=csv_motion.joint_pos,
        body_pos_w=csv_motion.body_pos_w,
        body_quat_w=csv_motion.body_quat_w,
    )
    motion = read_beyondmimic_npz(path)
    assert np.allclose(motion.joint_pos, csv_motion.joint_pos)
    assert np.allclose(motion.body_pos_w, csv_motion.body_pos_w, atol=1e-5)


def test_npz_with_unknown_joint_order_is_refused(tmp_path):
    csv_motion = read_g1_csv(fixture_file(GANGNAM), 60.0).slice(0, 50)
    shuffled = csv_motion.joint_pos[:, ::-1]
    path = _write_npz(
        tmp_path / "shuffled.npz",
        fps=np.array([50]),
        joint_pos=shuffled,
        body_pos_w=csv_motion.body_pos_w,
        body_quat_w=csv_motion.body_quat_w,
    )
    with pytest.raises(InputError, match="neither MuJoCo nor Isaac Lab"):
        read_beyondmimic_npz(path)


def test_npz_missing_keys(tmp_path):
    path = _write_npz(tmp_path / "partial.npz", fps=np.array([50]), joint_pos=np.zeros((5, 29)))
    with pytest.raises(InputError, match=r"partial\.npz: npz misses keys \['body_pos_w', 'body_quat_w'\]"):
        read_beyondmimic_npz(path)


def test_g1_csv_fixtures_convert_at_50_fps():
    gangnam = read_g1_csv(fixture_file(GANGNAM), 60.0)
    assert gangnam.fps == 50
    assert gangnam.duration_s == pytest.approx(32.4, abs=0.1)
    fight = read_g1_csv(fixture_file(FIGHT), 30.0)
    assert fight.duration_s == pytest.approx(244.9, abs=0.1)
    raw = np.loadtxt(fixture_file(FIGHT), delimiter=",", max_rows=1)
    # Row 0 at t = 0 is kept exactly; quaternion x,y,z,w became w,x,y,z.
    assert np.allclose(fight.body_pos_w[0, 0], raw[:3], atol=1e-6)
    assert np.allclose(fight.body_quat_w[0, 0], raw[[6, 3, 4, 5]] / np.linalg.norm(raw[3:7]), atol=1e-5)
    assert np.allclose(fight.joint_pos[0], raw[7:], atol=1e-6)
    # Velocities are finite differences of the positions.
    assert np.allclose(fight.joint_vel[1], (fight.joint_pos[2] - fight.joint_pos[0]) * 25.0, atol=1e-4)


def test_canonical_npz_round_trip(tmp_path):
    motion = read_g1_csv(fixture_file(GANGNAM), 60.0).slice(0, 20)
    motion.save(tmp_path / "m.npz")
    back = load_canonical(tmp_path / "m.npz")
    assert back.joint_names == g1.JOINT_NAMES and back.body_names == g1.BODY_NAMES
    assert np.array_equal(back.body_quat_w, motion.body_quat_w.astype(np.float32))


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("0,0,0.8,0,0,0,1," + ",".join(["0"] * 28) + "\n", "row 0 has 35 columns"),
        ("0,0,0.8,0,0,0,1," + ",".join(["0"] * 29) + "\n" + "0,0,nan,0,0,0,1," + ",".join(["0"] * 29) + "\n", "NaN"),
        (("0,0,0.8,0,0,0,2," + ",".join(["0"] * 29) + "\n") * 2, "non-unit root quaternion at row 0"),
        ("0,0,0.8,0,0,0,1,a" + ",0" * 28 + "\n", "non-numeric"),
    ],
)
def test_bad_g1_csv(tmp_path, content, message):
    path = tmp_path / "bad.csv"
    path.write_text(content)
    with pytest.raises(InputError, match=message) as err:
        read_g1_csv(path, 30.0)
    assert str(err.value).startswith(str(path))


def test_bvh_skeletons_units_and_rates():
    lafan = bvh.load_human_bvh(fixture_file(LAFAN))
    assert lafan.skeleton == "lafan1" and lafan.fps == 30
    # LAFAN1 is in cm, Y-up: the standing hips are about 0.9 m above the toes, on the Z axis.
    assert lafan.keypoint("pelvis")[0, 2] - lafan.keypoint("left_toe")[0, 2] == pytest.approx(0.9, abs=0.05)
    cmu = bvh.load_human_bvh(fixture_file(CMU))
    assert cmu.skeleton == "cmu" and cmu.fps == 120
    assert cmu.keypoint("pelvis")[:, 2].mean() == pytest.approx(0.9, abs=0.1)
    # The file's leading T-pose frame is dropped: no keypoint jumps more than 5 cm between frames.
    assert np.linalg.norm(np.diff(cmu.keypoint_pos_w, axis=0), axis=-1).max() < 0.05


def _under_root(clip: bvh.BvhClip, x_rotation_deg: np.ndarray, metres_per_unit: float, namespace: str) -> bvh.BvhClip:
    """The clip as another exporter might write it: under an extra root turned about X by
    `x_rotation_deg` in each frame (90: Z-up, as Blender's armatures are), in another unit, its joints
    behind a namespace."""
    sk = clip.skeleton
    joints = bvh.keypoint_joints(sk, bvh.detect_skeleton("clip", sk))
    scale = bvh.BVH_UNITS_M[bvh.file_unit("clip", bvh.leg_length(sk, joints))] / metres_per_unit
    is_position = np.array([c.endswith("position") for channels in sk.channels for c in channels])
    skeleton = bvh.BvhSkeleton(
        ["Armature", *(namespace + n for n in sk.names)],
        [-1, *(p + 1 if p >= 0 else 0 for p in sk.parents)],
        np.vstack([np.zeros(3), sk.offsets * scale]),
        [["Xrotation"], *sk.channels],
    )
    frames = np.where(is_position, clip.frames * scale, clip.frames)
    return bvh.BvhClip(skeleton, np.hstack([x_rotation_deg[:, None], frames]), clip.frame_time_s)


@pytest.mark.parametrize(("path", "unit", "namespace"), [(LAFAN, "m", "mixamorig:"), (CMU, "cm", "Armature|"), (CMU, "mm", "")])
def test_a_bvh_in_another_unit_and_up_axis_gives_the_same_keypoints(tmp_path, path, unit, namespace):
    """Unit and up axis come from the file (its leg's length, the axis it stands along), not from the
    skeleton's joint names: the real clips re-exported Z-up in another unit read as they are."""
    original = bvh.read_bvh(fixture_file(path))
    z_up = np.full(len(original.frames), 90.0)
    bvh.write_bvh(tmp_path / "reexported.bvh", _under_root(original, z_up, bvh.BVH_UNITS_M[unit], namespace))
    moved = bvh.load_human_bvh(tmp_path / "reexported.bvh")
    human = bvh.human_from_clip(original, path)
    assert (moved.unit, moved.up_axis, human.up_axis) == (unit, "+Z", "+Y")
    assert moved.skeleton == human.skeleton and moved.fps == human.fps
    # Written with 5 decimals: the same keypoints to a tenth of a millimetre.
    assert np.abs(moved.keypoint_pos_w - human.keypoint_pos_w).max() < 1e-4


_CMU_AS = {
    "bandai_namco": {"Spine1": "Chest", **{f"{s}{a}": f"{b}_{s[0]}" for s in ("Left", "Right") for a, b in (
        ("Shoulder", "Shoulder"), ("Arm", "UpperArm"), ("ForeArm", "LowerArm"), ("Hand", "Hand"), ("UpLeg", "UpperLeg"),
        ("Leg", "LowerLeg"), ("Foot", "Foot"), ("ToeBase", "Toes"))}},
    # CMU's collarbone is a Biovision file's collar, its upper arm the file's shoulder; the chest is the highest Chest<n>
    "biovision": {"Spine": "Chest", "Spine1": "Chest2", **{f"{s}{a}": f"{s}{b}" for s in ("Left", "Right") for a, b in (
        ("Shoulder", "Collar"), ("Arm", "Shoulder"), ("ForeArm", "Elbow"), ("Hand", "Wrist"), ("UpLeg", "Hip"),
        ("Leg", "Knee"), ("Foot", "Ankle"), ("ToeBase", "Toe"))}},
}  # fmt: skip


@pytest.mark.parametrize("kind", sorted(_CMU_AS))
def test_the_cmu_clip_under_another_naming_reads_the_same_keypoints(tmp_path, kind):
    """The Bandai Namco and Biovision-style namings: the CMU fixture with its joints renamed (written
    and read back as a file) is recognised as that kind and gives the CMU reading's keypoints."""
    clip = bvh.read_bvh(fixture_file(CMU))
    renamed = [_CMU_AS[kind].get(n, n) for n in clip.skeleton.names]
    sk = clip.skeleton
    path = tmp_path / f"{kind}.bvh"
    skeleton = bvh.BvhSkeleton(renamed, sk.parents, sk.offsets, sk.channels)
    bvh.write_bvh(path, bvh.BvhClip(skeleton, clip.frames, clip.frame_time_s))
    human, cmu = bvh.load_human_bvh(path), bvh.human_from_clip(clip, CMU)
    assert (human.skeleton, cmu.skeleton) == (kind, "cmu")
    assert np.abs(human.keypoint_pos_w - cmu.keypoint_pos_w).max() < 1e-4


def test_a_bvh_of_no_human_size_or_upright_along_no_axis_is_refused(tmp_path):
    clip = bvh.read_bvh(fixture_file(CMU))
    sk = clip.skeleton
    tiny = bvh.BvhClip(bvh.BvhSkeleton(sk.names, sk.parents, sk.offsets * 1e-3, sk.channels), clip.frames, clip.frame_time_s)
    with pytest.raises(InputError, match=r"no unit of .* makes it a human's"):
        bvh.human_from_clip(tiny, tmp_path / "tiny.bvh")
    # Turning head over heels once through the clip, it stands along each axis for under half of it.
    tumbling = _under_root(clip, np.linspace(0.0, 360.0, len(clip.frames)), bvh.BVH_UNITS_M["cmu"], "")
    with pytest.raises(InputError, match="upright along no axis in most frames"):
        bvh.human_from_clip(tumbling, tmp_path / "tumbling.bvh")


def test_a_given_unit_and_up_axis_replace_the_inferred_ones(tmp_path):
    """A clip whose up axis cannot be read (on the floor or tumbling for most of it) reads with the
    axis given; given the values the file implies, the keypoints are the inferred reading's."""
    clip = bvh.read_bvh(fixture_file(CMU))
    inferred = bvh.human_from_clip(clip, CMU)
    given = bvh.human_from_clip(clip, CMU, unit=inferred.unit, axis=inferred.up_axis)
    assert np.array_equal(given.keypoint_pos_w, inferred.keypoint_pos_w)
    tumbling = _under_root(clip, np.linspace(0.0, 360.0, len(clip.frames)), bvh.BVH_UNITS_M["cmu"], "")
    read = bvh.human_from_clip(tumbling, tmp_path / "tumbling.bvh", axis="+Y")
    assert (read.unit, read.up_axis) == ("cmu", "+Y")
    rise = read.keypoint("head")[:, 2] - read.keypoint("left_ankle")[:, 2]  # Z-up metres
    assert rise[0] > 1.0 and rise[len(rise) // 2] < -1.0  # upright at the start, head down halfway through
    in_metres = bvh.human_from_clip(clip, CMU, unit="m")  # a wrong unit given is taken: the body is 18x taller
    assert in_metres.keypoint("head")[:, 2].max() > 10 * inferred.keypoint("head")[:, 2].max()
    assert bvh.bvh_reading_problem("auto", "+Z") is None
    assert "unit 'furlong' is not auto or one of m, cm" in bvh.bvh_reading_problem("furlong", "auto")
    assert "up_axis 'z' is not auto" in bvh.bvh_reading_problem("auto", "z")


def test_a_unit_or_up_axis_for_a_g1_file_is_refused(tmp_path):
    from omx_lib.motion.loading import load_motion_input
    from omx_lib.motion.retarget import RetargetConfig

    path = tmp_path / "m.csv"
    path.write_text("0\n")
    with pytest.raises(InputError, match="a unit or up_axis is given for a g1_csv motion"):
        load_motion_input(path, "g1_csv", 50.0, RetargetConfig(progress=False), bvh_up_axis="+Z")


def _lines(path):
    return fixture_file(path).read_text().splitlines()


def test_truncated_bvh(tmp_path):
    lines = _lines(CMU)
    path = tmp_path / "cut.bvh"
    path.write_text("\n".join(lines[: len(lines) // 2]) + "\n")
    with pytest.raises(InputError, match="truncated BVH: header declares 524 frames"):
        bvh.read_bvh(path)
    path.write_text("\n".join(lines[:40]))
    with pytest.raises(InputError, match="truncated BVH"):
        bvh.read_bvh(path)


def test_malformed_bvh(tmp_path):
    lines = _lines(CMU)
    start = lines.index("MOTION") + 3
    bad = [*lines[:start], lines[start].replace("0", "x", 1), *lines[start + 1 :]]
    path = tmp_path / "bad.bvh"
    path.write_text("\n".join(bad))
    with pytest.raises(InputError, match="non-numeric value"):
        bvh.read_bvh(path)
    nan = [*lines[:start], "nan " + lines[start].split(" ", 1)[1], *lines[start + 1 :]]
    path.write_text("\n".join(nan))
    with pytest.raises(InputError, match="NaN or inf in frame 0"):
        bvh.read_bvh(path)
    path.write_text("HIERARCHY\nROOT Hips\n{\nOFFSET 0 0\n")
    with pytest.raises(InputError, match=r"malformed BVH|truncated BVH"):
        bvh.read_bvh(path)


def test_unknown_skeleton(tmp_path):
    text = fixture_file(CMU).read_text().replace("LeftUpLeg", "Thigh_L").replace("RightUpLeg", "Thigh_R")
    path = tmp_path / "odd.bvh"
    path.write_text(text)
    with pytest.raises(InputError, match="unknown BVH skeleton"):
        bvh.load_human_bvh(path)


def _g1_csv(tmp_path, rows: np.ndarray):
    path = tmp_path / "motion.csv"
    np.savetxt(path, rows, delimiter=",")
    return path


def _standing_rows(n: int = 100, sink_m: float = 0.0) -> np.ndarray:
    """A G1 CSV of the default pose, standing still with its soles `sink_m` below the floor."""
    from omx_lib.motion.retarget import lowest_points

    qpos = np.concatenate([[0.0, 0.0, 0.8, 1.0, 0.0, 0.0, 0.0], g1.DEFAULT_JOINT_POS])
    sole = lowest_points(qpos[None])[0][0]
    root = [0.0, 0.0, 0.8 - sole - sink_m]
    return np.tile(np.concatenate([root, [0.0, 0.0, 0.0, 1.0], g1.DEFAULT_JOINT_POS]), (n, 1))


def test_a_sunk_g1_csv_is_grounded_unless_its_heights_are_kept(tmp_path):
    from omx_lib.motion.loading import load_motion_input
    from omx_lib.motion.retarget import RetargetConfig, lowest_points

    rows = _standing_rows(sink_m=0.03)
    rows[50:, 0] += np.linspace(0, 0.5, 50)  # walks off sideways: moving frames are not planted frames
    path = _g1_csv(tmp_path, rows)
    motion, q = load_motion_input(path, "g1_csv", 50.0, RetargetConfig(progress=False))
    qpos = np.concatenate([motion.body_pos_w[:, 0], motion.body_quat_w[:, 0], motion.joint_pos], axis=1).astype(np.float64)
    sole = lowest_points(qpos)[0]
    assert q.input_ground_shift_m == pytest.approx(0.03, abs=1e-3)
    assert np.mean(np.abs(sole[:50]) < 0.01) >= 0.95
    _, qk = load_motion_input(path, "g1_csv", 50.0, RetargetConfig(progress=False, g1_input_heights="keep"))
    assert qk.input_ground_shift_m == 0.0 and qk.max_penetration_m == pytest.approx(0.03, abs=2e-3)


def test_out_of_range_g1_joints_are_clamped_and_counted_or_refused(tmp_path):
    from omx_lib.motion.loading import load_motion_input
    from omx_lib.motion.retarget import RetargetConfig
    from omx_lib.robot.model import kinematic_model

    rows = _standing_rows()
    roll = g1.JOINT_NAMES.index("left_ankle_roll_joint")
    rows[:, 7 + roll] = -0.5  # every frame beyond the +-0.262 rad ankle-roll limit, like a real spin kick
    path = _g1_csv(tmp_path, rows)
    motion, q = load_motion_input(path, "g1_csv", 50.0, RetargetConfig(progress=False))
    lo = kinematic_model().jnt_range[1 + roll, 0]
    assert q.input_joint_limit_violations == 100 and q.joint_limit_violations == 0
    assert np.allclose(motion.joint_pos[:, roll], lo)
    with pytest.raises(InputError, match=r"100 joint values beyond the G1's limits \(left_ankle_roll_joint; frames 0-99\)"):
        load_motion_input(path, "g1_csv", 50.0, RetargetConfig(progress=False, g1_input_joint_limits="refuse"))


def test_per_frame_flags_are_recorded_and_a_motion_over_the_threshold_is_refused(tmp_path):
    from omx_lib.motion.loading import load_motion_input
    from omx_lib.motion.retarget import RetargetConfig

    rows = _standing_rows()
    rows[40:60, 2] -= 0.05  # 20 frames 5 cm into the floor, kept as given
    path = _g1_csv(tmp_path, rows)
    cfg = RetargetConfig(progress=False, g1_input_heights="keep")
    _, q = load_motion_input(path, "g1_csv", 50.0, cfg)
    [(start, stop)] = q.flagged_frames["penetration"]
    assert 38 <= start <= 40 and 60 <= stop <= 62  # the resampling blends a frame at each edge
    with pytest.raises(InputError, match=r"penetration in 2\d of 100 frames \(\d\d-\d\d\), over retarget.max_flagged_share"):
        load_motion_input(path, "g1_csv", 50.0, RetargetConfig(progress=False, g1_input_heights="keep", max_flagged_share=0.1))
