"""Human keypoints -> G1 by mink differential IK (GMR style), then ground offset and quality checks.

Differences from GMR, chosen so one code path serves every known skeleton:
- orientation targets are built from keypoint geometry (hip line, shoulder line, shank, foot)
  rather than from per-skeleton rotation offsets of the BVH joint frames;
- per-body scales are measured bone by bone (G1 over human length) and the keypoints are rebuilt
  along the limbs from hips and shoulders placed where the G1 has them, instead of GMR's fixed
  root-relative table for a 1.8 m human, so subjects of any height and proportions map alike;
- foot skate is removed on the human side: while a foot is planted its ankle target is pinned
  horizontally to its median over the planted phase before IK.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import mink
import mujoco
import numpy as np
from tqdm import tqdm

from omx_lib.errors import InputError
from omx_lib.motion import quat
from omx_lib.motion.bvh import KEYPOINTS, HumanMotion
from omx_lib.motion.canonical import CANONICAL_FPS, Motion, motion_from_root_and_joints, output_times, resample
from omx_lib.robot import g1
from omx_lib.robot.geometry import collision_bodies, lowest_point_below_origin_m, lowest_point_per_body
from omx_lib.robot.model import kinematic_model

# Thigh + shank length over standing height (Drillis & Contini segment table: 0.245 + 0.246). Head
# joints sit at different heights on the skull in LAFAN1 and CMU, so the legs are the reliable ruler.
_LEG_FRACTION_OF_HEIGHT = 0.491


@dataclass(frozen=True)
class IkTarget:
    robot_body: str
    keypoint: str | None  # position target, or None for orientation only
    frame: str | None  # orientation target built by `_target_frames`, or None
    position_cost: float
    orientation_cost: float


IK_TARGETS: tuple[IkTarget, ...] = (
    IkTarget("pelvis", "pelvis", "pelvis", 100.0, 10.0),
    IkTarget("torso_link", None, "torso", 0.0, 10.0),
    IkTarget("left_knee_link", "left_knee", None, 10.0, 0.0),
    IkTarget("right_knee_link", "right_knee", None, 10.0, 0.0),
    IkTarget("left_ankle_roll_link", "left_ankle", "left_foot", 50.0, 10.0),
    IkTarget("right_ankle_roll_link", "right_ankle", "right_foot", 50.0, 10.0),
    IkTarget("left_elbow_link", "left_elbow", None, 10.0, 0.0),
    IkTarget("right_elbow_link", "right_elbow", None, 10.0, 0.0),
    IkTarget("left_wrist_yaw_link", "left_wrist", None, 10.0, 0.0),
    IkTarget("right_wrist_yaw_link", "right_wrist", None, 10.0, 0.0),
)


@dataclass(frozen=True)
class RetargetConfig:
    fps: float = CANONICAL_FPS
    first_frame_iterations: int = 200
    iterations_per_frame: int = 4
    convergence_tol: float = 1e-3  # stop iterating a frame once the task error improves less than this
    solver: str = "daqp"
    damping: float = 1e-1
    posture_cost: float = 1.0  # per-joint cost of moving away from the previous frame's angles
    contact_height_m: float = 0.03  # tolerance band above the ground for a contact
    contact_speed_m_s: float = 0.4
    max_penetration_m: float = 0.01
    progress: bool = True
    # Ready-made G1 motions (CSV, npz): "ground" puts the planted soles on the floor (a low percentile
    # of the lowest sole point over the frames where that foot is slow), "keep" leaves the file's heights.
    g1_input_heights: str = "ground"
    # Joint angles beyond the G1's limits: "clamp" (counted in the quality record) or "refuse".
    g1_input_joint_limits: str = "clamp"
    # Per-frame flags (quality record `flagged_frames`): a motion with a flag on more than this share
    # of its frames is refused with the flag and frames named (1.0: never refused).
    max_flagged_share: float = 1.0
    max_target_turn_deg: float = 30.0  # between consecutive frames: a larger turn is a target flip
    # IK joint speeds at most this multiple of each motor's no-load speed (0: unlimited), so that one
    # bad target frame cannot throw a joint across its range.
    joint_speed_scale: float = 1.0
    # A frame whose worst position target is further than this (m) is solved afresh from the default
    # pose, and the fresh solution taken where its worst error is under half (0: never).
    reseed_error_m: float = 0.05
    # Human input: planted soles onto the floor (`_soles_to_floor`); False keeps the human's stance
    # heights, scaled (a capture's marker offsets then leave a stance foot floating or sunk).
    soles_to_floor: bool = True


@dataclass
class RetargetQuality:
    keypoint_error_mean_mm: float | None
    keypoint_error_max_mm: float | None
    max_penetration_m: float
    foot_skate_mean_m_s: float
    foot_contact_ratio: float
    joint_limit_violations: int
    joint_limit_violation_max_rad: float
    human_height_m: float | None = None
    scales: dict[str, float] = field(default_factory=dict)
    # Ready-made G1 input: joint values found beyond their limits (then clamped) and the height shift applied.
    input_joint_limit_violations: int | None = None
    input_ground_shift_m: float | None = None
    # Human input: share of the foot-frames in which the human's foot is planted where the robot's
    # lowest sole point is within 1 cm of the floor.
    planted_sole_on_floor_share: float | None = None
    # Frames in which a hand's or a knee's collision geometry is within contact_height_m of the floor.
    hand_contact_frames: int = 0
    knee_contact_frames: int = 0
    # flag -> [start, stop) frame ranges: joint_on_limit, penetration; for human input also
    # target_turn (a foot/pelvis/torso target turning more than max_target_turn_deg in one frame)
    # and airborne_while_planted (the human's foot planted, the robot's sole above the contact band),
    # ik_reseeded (the frames blending into a fresh IK solve that replaced a stuck one).
    flagged_frames: dict[str, list[list[int]]] = field(default_factory=dict)

    def as_dict(self) -> dict:
        return {k: (round(v, 6) if isinstance(v, float) else v) for k, v in self.__dict__.items()}


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-9)


def _frame_from_axes(x_hint: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Rotation (T,3,3) with y along `y` and x as close to `x_hint` as orthogonality allows."""
    y = _unit(y)
    x = _unit(x_hint - np.sum(x_hint * y, axis=-1, keepdims=True) * y)
    z = np.cross(x, y)
    return np.stack([x, y, z], axis=-1)


def _frame_from_up(z_hint: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Rotation (T,3,3) with y along `y` and z as close to `z_hint` as orthogonality allows."""
    y = _unit(y)
    z = _unit(z_hint - np.sum(z_hint * y, axis=-1, keepdims=True) * y)
    x = np.cross(y, z)
    return np.stack([x, y, z], axis=-1)


def human_height_m(human: HumanMotion) -> float:
    """Standing height (m) estimated from the mean thigh + shank length over both legs and all frames."""
    legs = [
        np.linalg.norm(human.keypoint(f"{s}_hip") - human.keypoint(f"{s}_knee"), axis=-1)
        + np.linalg.norm(human.keypoint(f"{s}_knee") - human.keypoint(f"{s}_ankle"), axis=-1)
        for s in ("left", "right")
    ]
    return float(np.mean(legs) / _LEG_FRACTION_OF_HEIGHT)


# Hips and shoulders are placed in the target pelvis / torso frame where the G1's own would be, so
# that human and robot hip and shoulder widths need not agree. They are virtual joints: straight
# above the G1's knee / elbow at rest by the thigh / upper-arm length, because the G1's hip-pitch and
# shoulder-pitch origins sit ~5 cm beside and behind the knee and elbow that hang below them.
# keypoint -> (target frame, G1 body below it, G1 bodies spanning the bone).
_VIRTUAL_JOINTS: dict[str, tuple[str, str, tuple[str, str]]] = {}
# Limb bones: child keypoint -> (parent keypoint, G1 bodies whose distance is that bone's length).
_BONES: dict[str, tuple[str, tuple[str, str]]] = {}
for _side in ("left", "right"):
    _VIRTUAL_JOINTS |= {
        f"{_side}_hip": ("pelvis", f"{_side}_knee_link", (f"{_side}_hip_pitch_link", f"{_side}_knee_link")),
        f"{_side}_shoulder": ("torso", f"{_side}_elbow_link", (f"{_side}_shoulder_pitch_link", f"{_side}_elbow_link")),
    }
    _BONES |= {
        f"{_side}_knee": (f"{_side}_hip", (f"{_side}_hip_pitch_link", f"{_side}_knee_link")),
        f"{_side}_ankle": (f"{_side}_knee", (f"{_side}_knee_link", f"{_side}_ankle_roll_link")),
        f"{_side}_elbow": (f"{_side}_shoulder", (f"{_side}_shoulder_pitch_link", f"{_side}_elbow_link")),
        f"{_side}_wrist": (f"{_side}_elbow", (f"{_side}_elbow_link", f"{_side}_wrist_yaw_link")),
    }
# Keypoints that only orient a frame keep the human geometry, scaled like their parent's bone.
_SHAPE_ONLY = {"left_toe": "left_ankle", "right_toe": "right_ankle", "chest": "pelvis", "neck": "chest", "head": "neck"}
_SHAPE_SCALE_OF = {"left_toe": "left_ankle", "right_toe": "right_ankle", "chest": "root", "neck": "root", "head": "root"}


def _g1_rest_points() -> dict[str, np.ndarray]:
    model = kinematic_model()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    return {model.body(i).name: data.xpos[i].copy() for i in range(1, model.nbody)}


def _dist(points: dict[str, np.ndarray], a: str, b: str) -> float:
    return float(np.mean(np.linalg.norm(points[a] - points[b], axis=-1)))


def bone_scales(human: HumanMotion) -> dict[str, float]:
    """Per-bone scale (G1 length over human length, mean over frames), keyed by the child keypoint."""
    kp = {n: human.keypoint(n) for n in KEYPOINTS}
    g1p = _g1_rest_points()
    return {child: _dist(g1p, *bodies) / _dist(kp, parent, child) for child, (parent, bodies) in _BONES.items()}


def planar_speed_m_s(xy: np.ndarray, dt_s: float) -> np.ndarray:
    """(T,) horizontal speed (m/s) of a (T, 2) trajectory (0 for a single frame)."""
    return np.linalg.norm(np.gradient(xy, dt_s, axis=0), axis=-1) if len(xy) > 1 else np.zeros(len(xy))


def human_ground_z(raw: dict[str, np.ndarray]) -> float:
    """Floor height (m) of a mocap clip: a low percentile of the lower toe, robust to outlier frames."""
    return float(np.percentile(np.minimum(raw["left_toe"][:, 2], raw["right_toe"][:, 2]), 2.0))


# Toe stances that fit the floor plane: slower than this (m/s), for at least this many frames, and within
# this height (m) of the floor; slopes are pulled towards level with this prior standard deviation
# (a motion in place, whose stances span a few decimetres, keeps its floor level), and a fit steeper
# than the steepest plausible capture floor is not trusted (the floor is then taken as level).
_FLOOR_TOE_SPEED_M_S = 0.2
_FLOOR_STANCE_FRAMES = 5
_FLOOR_TOE_BAND_M = 0.05
_FLOOR_SLOPE_PRIOR = np.tan(np.deg2rad(1.0))
_FLOOR_HEIGHT_NOISE_M = 0.01
_FLOOR_MAX_TILT = np.tan(np.deg2rad(3.0))
_FLOOR_FIT_PASSES = 4


def floor_slope(raw: dict[str, np.ndarray], dt_s: float) -> np.ndarray:
    """(dz/dx, dz/dy) of the capture floor, from the toes' stances (ridge least squares of each
    stance's low toe height on where it stood; each pass takes the stances near the last pass's
    plane, so the far end of a tilted floor joins in). Capture floors are planes, but not always
    level in the capture frame: the CMU 12_01 walk's stance toes sink 3 cm over its 4 m."""
    slope = np.zeros(2)
    for _ in range(_FLOOR_FIT_PASSES):
        # Toe heights above the last pass's plane through the origin, and the floor as their low percentile.
        above = {side: raw[f"{side}_toe"][:, 2] - raw[f"{side}_toe"][:, :2] @ slope for side in ("left", "right")}
        floor = np.percentile(np.minimum(above["left"], above["right"]), 2.0)
        stances = []
        for side in ("left", "right"):
            toe = raw[f"{side}_toe"]
            speed = planar_speed_m_s(toe[:, :2], dt_s)
            for a, b in _segments((speed < _FLOOR_TOE_SPEED_M_S) & (above[side] - floor < _FLOOR_TOE_BAND_M)):
                if b - a >= _FLOOR_STANCE_FRAMES:
                    stances.append([*np.median(toe[a:b, :2], axis=0), np.percentile(toe[a:b, 2], 10.0)])
        if len(stances) < 3:
            return np.zeros(2)
        pts = np.array(stances)
        xy = pts[:, :2] - pts[:, :2].mean(axis=0)
        ridge = (_FLOOR_HEIGHT_NOISE_M / _FLOOR_SLOPE_PRIOR) ** 2
        slope = np.linalg.solve(xy.T @ xy + ridge * np.eye(2), xy.T @ (pts[:, 2] - pts[:, 2].mean()))
        if np.hypot(*slope) > _FLOOR_MAX_TILT:
            return np.zeros(2)
    return slope


def level_floor(raw: dict[str, np.ndarray], slope: np.ndarray) -> dict[str, np.ndarray]:
    """The keypoints rotated so that the floor plane of `slope` is level (bone lengths kept)."""
    normal = _unit(np.array([-slope[0], -slope[1], 1.0]))
    axis = np.cross(normal, [0.0, 0.0, 1.0])
    sin = np.linalg.norm(axis)
    if sin < 1e-9:
        return raw
    k = axis / sin
    skew = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    rot = np.eye(3) + sin * skew + (1.0 - normal[2]) * skew @ skew
    return {name: pos @ rot.T for name, pos in raw.items()}


def _standing_pelvis_height(raw: dict[str, np.ndarray], pelvis_frame: np.ndarray, ground_z: float) -> float:
    """The human's pelvis height above the floor when standing straight: thigh + shank + hip drop
    along the pelvis' up axis + the ankle's height above the floor in stance (its low percentile)."""
    legs, ankles, drops = [], [], []
    for side in ("left", "right"):
        hip, knee, ankle = raw[f"{side}_hip"], raw[f"{side}_knee"], raw[f"{side}_ankle"]
        legs.append(np.linalg.norm(hip - knee, axis=-1).mean() + np.linalg.norm(knee - ankle, axis=-1).mean())
        ankles.append(np.percentile(ankle[:, 2] - ground_z, 10.0))
        drops.append(np.mean(np.einsum("ti,ti->t", raw["pelvis"] - hip, pelvis_frame[:, :, 2])))
    return float(np.mean(legs) + np.mean(ankles) + np.mean(drops))


def _scaled_keypoints(
    human: HumanMotion, times_s: np.ndarray
) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray], dict[str, float]]:
    """Resample keypoints to `times_s` and rebuild them with G1 proportions on a floor at z = 0;
    also the target frames. The pelvis trajectory is scaled by the ratio of standing pelvis heights
    above the floor, so that the G1's feet reach the floor where the human's do."""
    t_in = np.arange(human.keypoint_pos_w.shape[0]) / human.fps
    raw = dict(zip(KEYPOINTS, np.moveaxis(resample(t_in, human.keypoint_pos_w, times_s), 1, 0), strict=True))
    slope = floor_slope(raw, float(times_s[1] - times_s[0]) if len(times_s) > 1 else 1.0)
    raw = level_floor(raw, slope)
    frames = _target_frames(raw)
    scales = bone_scales(human)
    g1p = _g1_rest_points()
    ground = human_ground_z(raw)
    scales["root"] = (g1p["pelvis"][2] - _sole_z_at_rest()) / _standing_pelvis_height(raw, frames["pelvis"], ground)
    out = {"pelvis": (raw["pelvis"] - np.array([0.0, 0.0, ground])) * scales["root"]}
    for k, (frame, below, bone) in _VIRTUAL_JOINTS.items():
        offset = g1p[below] - g1p["pelvis"] + np.array([0.0, 0.0, _dist(g1p, *bone)])
        out[k] = out["pelvis"] + np.einsum("tij,j->ti", frames[frame], offset)
    for k, (parent, _) in _BONES.items():
        out[k] = out[parent] + scales[k] * (raw[k] - raw[parent])
    for k, parent in _SHAPE_ONLY.items():
        out[k] = out[parent] + scales[_SHAPE_SCALE_OF[k]] * (raw[k] - raw[parent])
    return out, frames, scales


def _sole_z_at_rest() -> float:
    """Lowest foot collision point (m) of the G1 in its zero pose."""
    return float(lowest_points(kinematic_model().qpos0[None])[0][0])


def _contact_mask(foot_z: np.ndarray, foot_xy: np.ndarray, ground_z: float, dt_s: float, cfg: RetargetConfig) -> np.ndarray:
    speed = planar_speed_m_s(foot_xy, dt_s)
    return (foot_z - ground_z < cfg.contact_height_m) & (speed < cfg.contact_speed_m_s)


def _segments(mask: np.ndarray) -> list[tuple[int, int]]:
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1), strict=True))


# A planted stretch shorter than this is a foot passing slowly, not a stance.
_MIN_STANCE_FRAMES = 3


def _pin_feet(kp: dict[str, np.ndarray], dt_s: float, cfg: RetargetConfig) -> np.ndarray:
    """Pin the ankle target horizontally while the foot is planted (ankle low and slow), in place;
    returns the (T, 2) planted mask (left, right).

    Only planted frames count: during heel raise the toe stays on the floor while the ankle rises
    and moves, and pinning it there would drive the robot's toe into the floor.
    """
    ankle_rest_z = _g1_rest_points()["left_ankle_roll_link"][2] - _sole_z_at_rest()
    masks = []
    for side in ("left", "right"):
        ankle = kp[f"{side}_ankle"]
        planted = _contact_mask(ankle[:, 2], ankle[:, :2], ankle_rest_z, dt_s, cfg)
        masks.append(planted)
        for a, b in _segments(planted):
            if b - a >= _MIN_STANCE_FRAMES:
                ankle[a:b, :2] = np.median(ankle[a:b, :2], axis=0)
    return np.stack(masks, axis=1)


def _soles_to_floor(kp: dict[str, np.ndarray], frames: dict[str, np.ndarray], planted: np.ndarray) -> None:
    """Put the planted soles on the floor, in place. A stance's ankle goes to where the foot's lowest
    collision point touches z = 0 at its target orientation. Each foot's height error is taken per
    stance (the median over it), interpolated between stances; the body moves by the mean error of
    the two feet (per frame, all keypoints) and each ankle by the rest, so that the two legs share
    the difference between the human's two stance heights; each knee target follows its ankle
    (`_knee_follows`). No foot goes below the floor."""
    # Knee and ankle from the hip before any moves: the leg's thigh and shin as the human had them.
    legs = {side: (kp[f"{side}_knee"] - kp[f"{side}_hip"], kp[f"{side}_ankle"] - kp[f"{side}_hip"]) for side in ("left", "right")}
    t = np.arange(planted.shape[0])
    offsets: dict[str, np.ndarray] = {}
    stances: dict[str, np.ndarray] = {}
    touch: dict[str, np.ndarray] = {}
    for k, side in enumerate(("left", "right")):
        ankle_z = kp[f"{side}_ankle"][:, 2]
        touch[side] = -lowest_point_below_origin_m(f"{side}_ankle_roll_link", frames[f"{side}_foot"])
        segments = [(a, b) for a, b in _segments(planted[:, k]) if b - a >= _MIN_STANCE_FRAMES]
        if not segments:
            continue
        stances[side] = np.zeros(t.shape, dtype=bool)
        knots, errors = [], []
        for a, b in segments:
            stances[side][a:b] = True
            knots += [a, b - 1]
            errors += [float(np.median(touch[side][a:b] - ankle_z[a:b]))] * 2
        offsets[side] = np.interp(t, knots, errors)
    if offsets:
        body = np.mean(np.stack(list(offsets.values())), axis=0)
        for points in kp.values():
            points[:, 2] += body
        for side, offset in offsets.items():
            kp[f"{side}_ankle"][:, 2] += offset - body
    for side, stance in stances.items():
        kp[f"{side}_ankle"][stance, 2] = touch[side][stance]
    for side in ("left", "right"):
        np.maximum(kp[f"{side}_ankle"][:, 2], touch[side], out=kp[f"{side}_ankle"][:, 2])
        _knee_follows(kp, side, *legs[side], frames["pelvis"][:, :, 0])


def _knee_follows(
    kp: dict[str, np.ndarray], side: str, knee_from_hip: np.ndarray, ankle_from_hip: np.ndarray, forward: np.ndarray
) -> None:
    """Re-place the knee target, in place, after its ankle target moved relative to the hip: at the
    thigh and shin lengths it had (the leg straight where the ankle is now out of reach), in the
    plane of the hip, the new ankle and the old knee. Without it the targets ask for a leg of another
    length and the IK misses the knee by the difference. A leg that was straight bends `forward`."""
    hip, ankle = kp[f"{side}_hip"], kp[f"{side}_ankle"]
    thigh = np.linalg.norm(knee_from_hip, axis=-1)
    shin = np.linalg.norm(ankle_from_hip - knee_from_hip, axis=-1)
    axis = _unit(ankle - hip)
    reach = np.minimum(np.linalg.norm(ankle - hip, axis=-1), thigh + shin)
    along = (thigh**2 - shin**2 + reach**2) / (2.0 * reach)
    across = np.sqrt(np.maximum(thigh**2 - along**2, 0.0))
    bend = knee_from_hip + 1e-6 * forward
    bend -= np.sum(bend * axis, axis=-1, keepdims=True) * axis
    kp[f"{side}_knee"] = hip + along[:, None] * axis + across[:, None] * _unit(bend)


def _target_frames(kp: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Orientation targets (T,3,3) from keypoint geometry: x forward, y left, z up, as the G1 bodies."""
    up_spine = kp["chest"] - kp["pelvis"]
    frames = {
        "pelvis": _frame_from_up(up_spine, kp["left_hip"] - kp["right_hip"]),
        "torso": _frame_from_up(kp["neck"] - kp["chest"] + up_spine, kp["left_shoulder"] - kp["right_shoulder"]),
    }
    lateral = kp["left_hip"] - kp["right_hip"]
    for side in ("left", "right"):
        foot_dir = kp[f"{side}_toe"] - kp[f"{side}_ankle"]
        shank = kp[f"{side}_knee"] - kp[f"{side}_ankle"]
        y = _continuous_sign(_unit(np.cross(shank, foot_dir)), lateral[0])
        foot = _frame_from_axes(foot_dir, y)
        frames[f"{side}_foot"] = _sole_frame(foot, _flat_foot_pitch_rad(foot))
    return frames


def _continuous_sign(axis: np.ndarray, first_hint: np.ndarray) -> np.ndarray:
    """Signs of the (T, 3) unit axes chosen so that each is within 90 degrees of the previous frame's
    (the first of `first_hint`'s direction). Matching every frame to the hip line instead flips the
    foot's sideways axis, and its orientation target by 180 degrees, whenever the foot turns more
    than 90 degrees away from the hips (a hip yaw past ~1.5 rad)."""
    turn = np.sign(np.sum(axis[1:] * axis[:-1], axis=-1))
    signs = np.cumprod(np.concatenate([[1.0], np.where(turn == 0, 1.0, turn)]))
    if np.dot(axis[0], first_hint) < 0:
        signs = -signs
    return axis * signs[:, None]


def _target_turns_deg(frames: dict[str, np.ndarray]) -> np.ndarray:
    """(T,) largest turn of any orientation target from the previous frame (0 for the first)."""
    turns = [np.zeros(next(iter(frames.values())).shape[0])]
    for rot in frames.values():
        rel = np.einsum("tji,tjk->tik", rot[:-1], rot[1:])
        cos = np.clip((np.trace(rel, axis1=1, axis2=2) - 1.0) / 2.0, -1.0, 1.0)
        turns.append(np.concatenate([[0.0], np.rad2deg(np.arccos(cos))]))
    return np.max(np.stack(turns), axis=0)


def _flat_foot_pitch_rad(foot: np.ndarray) -> float:
    """How far the ankle->toe direction points below the sole: the toe keypoint sits lower than the
    ankle. Taken as the most common downward pitch, the median over the frames with the foot
    pitched down, which are mostly the flat-foot stance frames."""
    pitch_down = np.arcsin(np.clip(-foot[:, 2, 0], -1.0, 1.0))
    down = pitch_down[pitch_down > 0]
    return float(np.median(down)) if down.size else 0.0


def _sole_frame(foot: np.ndarray, pitch_rad: float) -> np.ndarray:
    """Pitch the foot frame's x (toe direction) up by `pitch_rad` about its own y axis."""
    c, s = np.cos(pitch_rad), np.sin(pitch_rad)
    # Rotation about local y by -pitch (right-handed: positive y rotation sends x down).
    about_y = np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])
    return foot @ about_y


# A frame that restarts the IK from the default pose (the first frame, and a stuck frame's fresh
# solve) gets `first_frame_iterations`; a fresh solve is tried at most every this many frames, and the
# joints blend into a fresh solution that is taken over this many frames before it.
_RESEED_EVERY = 10
_RESEED_BLEND = 10


def _settle(
    configuration: mink.Configuration, tasks: list, posture: mink.PostureTask, dt: float, cfg: RetargetConfig, limits: list
) -> None:
    """Iterate one frame from far away (the default pose) to its targets, a fixed number of times,
    since the error can fall slowly for a while before converging; the posture target follows each
    iteration (a damping, not a pull back to the default pose, which left it at a compromise that
    the next frames then closed: every clip began with its elbows swinging ~0.4 rad at ~10 rad/s)."""
    for _ in range(cfg.first_frame_iterations):
        posture.set_target(configuration.q)
        vel = mink.solve_ik(configuration, [*tasks, posture], dt, cfg.solver, cfg.damping, limits=limits)
        configuration.integrate_inplace(vel, dt)


def _worst_position_error_m(configuration: mink.Configuration, kp: dict[str, np.ndarray], t_idx: int) -> float:
    return max(
        float(
            np.linalg.norm(configuration.get_transform_frame_to_world(t.robot_body, "body").translation() - kp[t.keypoint][t_idx])
        )
        for t in IK_TARGETS
        if t.keypoint
    )


def _ik(
    kp: dict[str, np.ndarray], frames: dict[str, np.ndarray], cfg: RetargetConfig, source: str
) -> tuple[np.ndarray, np.ndarray]:
    """Joint trajectories (T, nq) tracking the targets frame by frame, and the (T,) mask of the
    frames blending into a fresh solve that replaced a stuck one (`cfg.reseed_error_m`)."""
    model = kinematic_model()
    configuration = mink.Configuration(model)
    tasks = [
        mink.FrameTask(t.robot_body, "body", position_cost=t.position_cost, orientation_cost=t.orientation_cost, lm_damping=1.0)
        for t in IK_TARGETS
    ]
    # A light pull towards the previous frame's joint angles: the arm targets leave the twist about
    # a straight arm free, and without this it can spin through that null space between frames.
    posture = mink.PostureTask(model, cost=cfg.posture_cost)
    limits = [mink.ConfigurationLimit(model)]
    if cfg.joint_speed_scale > 0:
        # The first frame starts from the default pose, unbounded; afterwards each frame's iterations
        # (each integrating one frame time) share the speed limit, so a frame moves a joint at most
        # speed x dt in all.
        speeds = cfg.joint_speed_scale * g1.JOINT_SPEED_LIMIT_RAD_S / cfg.iterations_per_frame
        tracking_limits = [*limits, mink.VelocityLimit(model, dict(zip(g1.JOINT_NAMES, speeds, strict=True)))]
    else:
        tracking_limits = limits
    n = next(iter(kp.values())).shape[0]

    def default_pose(t_idx: int) -> np.ndarray:
        q = model.qpos0.copy()
        q[:3] = kp["pelvis"][t_idx]
        q[3:7] = quat.from_matrix(frames["pelvis"][t_idx])
        q[7:] = g1.DEFAULT_JOINT_POS
        return q

    configuration.update(default_pose(0))
    qpos = np.empty((n, model.nq))
    dt = 1.0 / cfg.fps
    identity = np.eye(3)
    reseeded: list[int] = []
    last_try = 0
    for t_idx in tqdm(range(n), desc=f"retarget {source}", disable=not cfg.progress, leave=False, mininterval=1.0):
        for task, spec in zip(tasks, IK_TARGETS, strict=True):
            pos = kp[spec.keypoint][t_idx] if spec.keypoint else np.zeros(3)
            rot = frames[spec.frame][t_idx] if spec.frame else identity
            task.set_target(mink.SE3.from_rotation_and_translation(mink.SO3.from_matrix(rot), pos))
        if t_idx == 0:
            _settle(configuration, tasks, posture, dt, cfg, limits)
            qpos[0] = configuration.q
            continue
        posture.set_target(configuration.q)
        prev_err = np.inf
        for _ in range(cfg.iterations_per_frame):
            vel = mink.solve_ik(configuration, [*tasks, posture], dt, cfg.solver, cfg.damping, limits=tracking_limits)
            configuration.integrate_inplace(vel, dt)
            err = sum(float(np.linalg.norm(task.compute_error(configuration))) for task in tasks)
            if prev_err - err < cfg.convergence_tol:
                break
            prev_err = err
        if cfg.reseed_error_m > 0 and t_idx - last_try >= _RESEED_EVERY:
            # Frame by frame the IK can wind a limb onto its joint limits and stay there (an arm of the
            # LAFAN1 dance for 30 s, 20 cm off), where a solve from the default pose reaches the targets.
            worst = _worst_position_error_m(configuration, kp, t_idx)
            if worst > cfg.reseed_error_m:
                last_try = t_idx
                tracked = configuration.q.copy()
                configuration.update(default_pose(t_idx))
                _settle(configuration, tasks, posture, dt, cfg, limits)
                if _worst_position_error_m(configuration, kp, t_idx) < 0.5 * worst:
                    reseeded.append(t_idx)
                else:
                    configuration.update(tracked)
        qpos[t_idx] = configuration.q
    blended = np.zeros(n, bool)
    for t_idx in reseeded:
        a = max(0, t_idx - _RESEED_BLEND)
        w = np.linspace(0.0, 1.0, t_idx - a + 1)[:, None]
        qpos[a : t_idx + 1, 7:] = (1.0 - w) * qpos[a, 7:] + w * qpos[t_idx, 7:]
        blended[a : t_idx + 1] = True
    return qpos, blended


def lowest_points(qpos: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per frame: lowest foot point z, lowest point z of any collision geom, per-foot lowest z (T,2)."""
    bodies = collision_bodies()
    z = lowest_point_per_body(qpos, bodies)
    per_foot = z[:, [bodies.index(b) for b in g1.FOOT_BODIES]]
    return per_foot.min(axis=1), z.min(axis=1), per_foot


# Planted soles at or above the floor in all but this share (%) of their frames.
PLANTED_SOLE_PERCENTILE = 5.0
# Planted soles further below the median than this many median absolute deviations (at least the floor
# spread) are outliers.
_PLANTED_SOLE_OUTLIER_SPREADS = 5.0
_PLANTED_SOLE_MIN_SPREAD_M = 0.002


def planted_ground_shift_m(per_foot_z: np.ndarray, planted: np.ndarray) -> float:
    """Height shift (m) that puts the planted soles on the floor: minus a low percentile of each foot's
    lowest point over the frames where that foot is planted (`planted`, (T, 2)), so that no single
    frame decides it; minus the lowest point over the motion when no foot is ever planted."""
    heights = per_foot_z[planted]
    if not heights.size:
        return -float(per_foot_z.min())
    # A sunk stretch (far below the rest) is left out, so that it does not move the percentile either.
    median = np.median(heights)
    spread = max(float(np.median(np.abs(heights - median))), _PLANTED_SOLE_MIN_SPREAD_M)
    kept = heights[heights >= median - _PLANTED_SOLE_OUTLIER_SPREADS * spread]
    return -float(np.percentile(kept, PLANTED_SOLE_PERCENTILE))


def ground_root(qpos: np.ndarray, planted: np.ndarray, cfg: RetargetConfig) -> np.ndarray:
    """Shift the root so that the soles touch z = 0 where the human's feet are planted (`planted`,
    (T, 2) left/right), then lift the frames in which any body part would sink deeper than the
    allowed penetration (a glitch frame is lifted alone, not the whole clip with it)."""
    qpos = qpos.copy()
    _, all_z, per_foot = lowest_points(qpos)
    shift = planted_ground_shift_m(per_foot, planted)
    qpos[:, 2] += shift
    all_z += shift
    lift = np.maximum(0.0, -all_z - 0.5 * cfg.max_penetration_m)
    if lift.any():
        # Widen and smooth the lift so that it does not add a velocity spike.
        widened = np.max(np.stack([np.roll(lift, s) for s in range(-3, 4)]), axis=0)
        kernel = np.hanning(9)[1:-1]
        smooth = np.convolve(widened, kernel / kernel.sum(), mode="same")
        qpos[:, 2] += np.maximum(smooth, lift)
    return qpos


def _ranges(mask: np.ndarray) -> list[list[int]]:
    return [[int(a), int(b)] for a, b in _segments(mask)]


def quality(
    motion: Motion, cfg: RetargetConfig, keypoint_error_mm: np.ndarray | None = None, human_flags: dict | None = None
) -> RetargetQuality:
    """Quality record shared by all input kinds; keypoint error and `human_flags` (per-frame masks)
    only for IK retargets."""
    qpos = np.concatenate([motion.body_pos_w[:, 0], motion.body_quat_w[:, 0], motion.joint_pos], axis=1).astype(np.float64)
    _, all_z, per_foot = lowest_points(qpos)
    model = kinematic_model()
    lo, hi = model.jnt_range[1:, 0], model.jnt_range[1:, 1]
    over = np.maximum(motion.joint_pos - hi, lo - motion.joint_pos)
    violated = over > 1e-3
    feet = [motion.body_index(b) for b in g1.FOOT_BODIES]
    skate, contact_frames = [], 0
    for k, b in enumerate(feet):
        xy = motion.body_pos_w[:, b, :2].astype(np.float64)
        speed = planar_speed_m_s(xy, motion.dt_s)
        in_contact = per_foot[:, k] < cfg.contact_height_m
        skate.append(speed[in_contact])
        contact_frames += int(in_contact.sum())
    skate_all = np.concatenate(skate)
    limbs = lowest_point_per_body(qpos, g1.HAND_BODIES + g1.KNEE_BODIES, skip=("linkage_brace",)) < cfg.contact_height_m
    hands, knees = limbs[:, :2].any(axis=1), limbs[:, 2:].any(axis=1)
    flags = {"joint_on_limit": (over > -1e-3).any(axis=1), "penetration": all_z < -cfg.max_penetration_m}
    flags |= human_flags or {}
    return RetargetQuality(
        keypoint_error_mean_mm=None if keypoint_error_mm is None else float(keypoint_error_mm.mean()),
        keypoint_error_max_mm=None if keypoint_error_mm is None else float(keypoint_error_mm.max()),
        max_penetration_m=float(max(0.0, -all_z.min())),
        foot_skate_mean_m_s=float(skate_all.mean()) if skate_all.size else 0.0,
        foot_contact_ratio=contact_frames / (2 * motion.num_frames),
        joint_limit_violations=int(violated.sum()),
        joint_limit_violation_max_rad=float(max(0.0, over.max())),
        hand_contact_frames=int(hands.sum()),
        knee_contact_frames=int(knees.sum()),
        flagged_frames={k: _ranges(v) for k, v in flags.items() if v.any()},
    )


def _keypoint_error_mm(motion: Motion, kp: dict[str, np.ndarray], root_shift: np.ndarray) -> np.ndarray:
    """Per-frame mean distance (mm) between position-tasked robot bodies and their targets, after
    moving the targets with the same root shift the grounding applied to the robot."""
    errs = []
    for t in IK_TARGETS:
        if t.keypoint is None:
            continue
        target = kp[t.keypoint].copy()
        target[:, 2] += root_shift
        errs.append(np.linalg.norm(motion.body_pos_w[:, motion.body_index(t.robot_body)] - target, axis=-1))
    return 1000.0 * np.mean(errs, axis=0)


def retarget_human(human: HumanMotion, cfg: RetargetConfig | None = None) -> tuple[Motion, RetargetQuality]:
    """Retarget a human keypoint motion to the G1; returns the canonical motion and its quality."""
    cfg = cfg or RetargetConfig()
    _, times = output_times(human.keypoint_pos_w.shape[0], human.fps, cfg.fps)
    kp, frames, scales = _scaled_keypoints(human, times)
    planted = _pin_feet(kp, 1.0 / cfg.fps, cfg)
    if cfg.soles_to_floor:
        _soles_to_floor(kp, frames, planted)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        qpos, reseeded = _ik(kp, frames, cfg, human.source)
    grounded = ground_root(qpos, planted, cfg)
    motion = motion_from_root_and_joints(grounded[:, :3], grounded[:, 3:7], grounded[:, 7:], cfg.fps, human.source, cfg.fps)
    human_flags = {"target_turn": _target_turns_deg(frames) > cfg.max_target_turn_deg, "ik_reseeded": reseeded}
    _, _, per_foot = lowest_points(grounded)
    human_flags["airborne_while_planted"] = (planted & (per_foot > cfg.contact_height_m)).any(axis=1)
    q = quality(motion, cfg, _keypoint_error_mm(motion, kp, grounded[:, 2] - qpos[:, 2]), human_flags)
    q.human_height_m = human_height_m(human)
    on_floor = np.abs(per_foot[planted]) <= 0.01
    q.planted_sole_on_floor_share = float(on_floor.mean()) if on_floor.size else None
    q.scales = scales
    return motion, q


def condition_g1_input(motion: Motion, cfg: RetargetConfig, path: str) -> tuple[Motion, int, float]:
    """A ready-made G1 motion made trackable: joints clamped to their limits (or refused), then
    grounded so that the planted soles touch the floor. Returns the motion, the number of joint
    values found beyond their limits and the height shift applied (m)."""
    model = kinematic_model()
    lo, hi = model.jnt_range[1:, 0], model.jnt_range[1:, 1]
    over = (motion.joint_pos < lo - 1e-6) | (motion.joint_pos > hi + 1e-6)
    violations = int(over.sum())
    if violations and cfg.g1_input_joint_limits == "refuse":
        frames, joints = np.nonzero(over)
        names = sorted({g1.JOINT_NAMES[j] for j in joints})
        where = f"{', '.join(names)}; frames {frames.min()}-{frames.max()}"
        fix = "retarget.g1_input_joint_limits: clamp clamps them"
        raise InputError(path, f"{violations} joint values beyond the G1's limits ({where}); {fix}")
    qpos = np.concatenate([motion.body_pos_w[:, 0], motion.body_quat_w[:, 0], np.clip(motion.joint_pos, lo, hi)], axis=1)
    shift = 0.0
    if cfg.g1_input_heights == "ground":
        _, _, per_foot = lowest_points(qpos.astype(np.float64))
        feet = [motion.body_index(b) for b in g1.FOOT_BODIES]
        speed = np.stack([planar_speed_m_s(motion.body_pos_w[:, b, :2], motion.dt_s) for b in feet], axis=1)
        shift = planted_ground_shift_m(per_foot, speed < cfg.contact_speed_m_s)
        qpos[:, 2] += shift
    out = motion_from_root_and_joints(qpos[:, :3], qpos[:, 3:7], qpos[:, 7:], motion.fps, motion.source, motion.fps)
    return out, violations, shift
