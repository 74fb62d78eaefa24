"""SYNTHETIC human motion library: deterministic, procedurally generated LAFAN1-skeleton BVH clips.

Nothing here is motion capture. Every clip is computed from smooth functions of time (sinusoids,
smoothstep and minimum-jerk blends, shape-preserving cubic keyframes, ballistic flights) on a skeleton
with LAFAN1's joint names and hierarchy and adult proportions (BVH, Y-up, centimetres, 30 frames/s,
facing +Z, left side at +X). It is the pipeline's default input because no real mocap can be
downloaded; the pipeline stores the clips under data/raw/synthetic/ so they are never taken for mocap.

Catalogue: the standard set (everyday motions), the extreme set (flights, spins, rolls, fast kicks)
and `unseen_NN`, seeded random variants of the standard set for generalization tests.

Two constructions keep the body consistent with the ground:
- foot-driven motions (walk ... kick): the pelvis path and the world-frame foot placements are
  designed and the legs come from analytic two-bone IK, so stance feet neither slide nor float;
- contact-resolved motions (cartwheel, forward_roll, kip_up): every joint angle, the root's
  included, is keyframed; on each frame the lowest contact sphere of the body (feet, hands, back,
  head ...) is put on the ground and rolls there without slipping, which moves the root.
In flight (designed for jogging and jumps; emergent for the kip-up, which takes off where its support
would have to pull it down faster than gravity) the centre of mass follows a parabola under g = 9.81 m/s^2.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from omx_lib.motion import quat
from omx_lib.motion.bvh import BvhClip, BvhSkeleton, forward_kinematics

STANDARD: tuple[str, ...] = ("walk", "jog", "turn_in_place", "squat", "side_step", "arm_dance")
EXTREME: tuple[str, ...] = ("jump", "spin_jump", "kick", "cartwheel", "forward_roll", "kip_up")
_UNSEEN = "unseen_"

FPS = 30.0
_DT = 1.0 / FPS
_G = 9.81  # m/s^2
_CM_PER_M = 100.0

# (joint, parent, rest offset in cm): legs point -Y, the character faces +Z, its left is +X.
_JOINTS: tuple[tuple[str, str, tuple[float, float, float]], ...] = (
    ("Hips", "", (0.0, 0.0, 0.0)),
    ("LeftUpLeg", "Hips", (10.5, -2.0, 0.0)),
    ("LeftLeg", "LeftUpLeg", (0.0, -43.5, 0.0)),
    ("LeftFoot", "LeftLeg", (0.0, -42.4, 0.0)),
    ("LeftToe", "LeftFoot", (0.0, -6.0, 16.0)),
    ("RightUpLeg", "Hips", (-10.5, -2.0, 0.0)),
    ("RightLeg", "RightUpLeg", (0.0, -43.5, 0.0)),
    ("RightFoot", "RightLeg", (0.0, -42.4, 0.0)),
    ("RightToe", "RightFoot", (0.0, -6.0, 16.0)),
    ("Spine", "Hips", (0.0, 10.0, 0.0)),
    ("Spine1", "Spine", (0.0, 11.0, 0.0)),
    ("Spine2", "Spine1", (0.0, 11.0, 0.0)),
    ("Neck", "Spine2", (0.0, 26.0, 0.0)),
    ("Head", "Neck", (0.0, 12.0, 0.0)),
    ("LeftShoulder", "Spine2", (3.0, 20.0, 0.0)),
    ("LeftArm", "LeftShoulder", (15.0, 0.0, 0.0)),
    ("LeftForeArm", "LeftArm", (0.0, -33.0, 0.0)),
    ("LeftHand", "LeftForeArm", (0.0, -25.0, 0.0)),
    ("RightShoulder", "Spine2", (-3.0, 20.0, 0.0)),
    ("RightArm", "RightShoulder", (-15.0, 0.0, 0.0)),
    ("RightForeArm", "RightArm", (0.0, -33.0, 0.0)),
    ("RightHand", "RightForeArm", (0.0, -25.0, 0.0)),
)
_NAMES = [j[0] for j in _JOINTS]

_THIGH_M = 0.435
_SHIN_M = 0.424
_HIP_M = np.array([0.105, -0.02, 0.0])  # left hip joint in the pelvis frame; the right one mirrors x
_ANKLE_R_M = 0.08  # ankle height over the heel's ground point
_HEEL_M = np.array([0.0, -_ANKLE_R_M, 0.0])  # ground pivots in the foot frame, from the ankle
_BALL_M = np.array([0.0, -_ANKLE_R_M, 0.16])
_STAND_M = _ANKLE_R_M + _SHIN_M + _THIGH_M - _HIP_M[1] - 0.002  # pelvis height standing, knees soft, 0.957 m

# Body surface approximated by spheres around joints (radius, m): what can touch the ground.
_CONTACT_R_M = {
    "Hips": 0.10, "Spine": 0.10, "Spine1": 0.10, "Spine2": 0.10, "Neck": 0.06, "Head": 0.09,
    "LeftShoulder": 0.07, "RightShoulder": 0.07,
    "LeftUpLeg": 0.08, "LeftLeg": 0.05, "LeftFoot": 0.08, "LeftToe": 0.02,
    "RightUpLeg": 0.08, "RightLeg": 0.05, "RightFoot": 0.08, "RightToe": 0.02,
    "LeftArm": 0.05, "LeftForeArm": 0.04, "LeftHand": 0.04,
    "RightArm": 0.05, "RightForeArm": 0.04, "RightHand": 0.04,
}  # fmt: skip
# Segment masses lumped at joints (fractions of body mass), for the centre of mass in flight.
_MASS = {
    "Hips": 0.14, "Spine": 0.09, "Spine1": 0.09, "Spine2": 0.10, "Neck": 0.02, "Head": 0.07,
    "LeftUpLeg": 0.06, "LeftLeg": 0.07, "LeftFoot": 0.03, "LeftToe": 0.01,
    "RightUpLeg": 0.06, "RightLeg": 0.07, "RightFoot": 0.03, "RightToe": 0.01,
    "LeftShoulder": 0.01, "LeftArm": 0.025, "LeftForeArm": 0.02, "LeftHand": 0.01,
    "RightShoulder": 0.01, "RightArm": 0.025, "RightForeArm": 0.02, "RightHand": 0.01,
}  # fmt: skip

Track = dict[str, np.ndarray]  # joint -> (T, 3) channel values Zrotation, Yrotation, Xrotation in degrees
Key = tuple[float, dict[str, tuple[float, float, float]]]  # (time s, joint -> (z, y, x) deg)


def _skeleton() -> BvhSkeleton:
    root = ["Xposition", "Yposition", "Zposition", "Zrotation", "Yrotation", "Xrotation"]
    return BvhSkeleton(
        names=list(_NAMES),
        parents=[_NAMES.index(p) if p else -1 for _, p, _ in _JOINTS],
        offsets=np.array([o for _, _, o in _JOINTS], dtype=np.float64),
        channels=[root if not p else ["Zrotation", "Yrotation", "Xrotation"] for _, p, _ in _JOINTS],
    )


_SKELETON = _skeleton()


# ----------------------------------------------------------------------------- curves


def _times(duration_s: float) -> np.ndarray:
    return np.arange(round(duration_s * FPS)) * _DT


def _ramp(u: np.ndarray | float) -> np.ndarray:
    u = np.clip(u, 0.0, 1.0)
    return u * u * (3.0 - 2.0 * u)


def _minjerk(u: np.ndarray | float) -> np.ndarray:
    u = np.clip(u, 0.0, 1.0)
    return u**3 * (10.0 - 15.0 * u + 6.0 * u * u)


def _bump(u: np.ndarray) -> np.ndarray:
    """1 at u = 0.5, 0 with zero slope at u = 0 and 1."""
    u = np.clip(u, 0.0, 1.0)
    return 16.0 * u * u * (1.0 - u) ** 2


def _activity(t: np.ndarray, up: tuple[float, float], down: tuple[float, float]) -> np.ndarray:
    """0 -> 1 over the `up` window, back to 0 over the `down` window (s)."""
    return _ramp((t - up[0]) / (up[1] - up[0])) - _ramp((t - down[0]) / (down[1] - down[0]))


def _hermite(tk: np.ndarray, yk: np.ndarray, vk: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Cubic Hermite curve through values yk with slopes vk (per s) at times tk; held outside."""
    tk, yk, vk = (np.asarray(a, dtype=np.float64) for a in (tk, yk, vk))
    tc = np.clip(t, tk[0], tk[-1])
    i = np.clip(np.searchsorted(tk, tc, side="right") - 1, 0, len(tk) - 2)
    shape = (-1,) + (1,) * (yk.ndim - 1)
    h = (tk[i + 1] - tk[i]).reshape(shape)
    s = ((tc - tk[i]) / (tk[i + 1] - tk[i])).reshape(shape)
    s2, s3 = s * s, s * s * s
    return (
        (2 * s3 - 3 * s2 + 1) * yk[i] + (s3 - 2 * s2 + s) * h * vk[i] + (3 * s2 - 2 * s3) * yk[i + 1] + (s3 - s2) * h * vk[i + 1]
    )


def _pchip(tk: np.ndarray, yk: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Shape-preserving C1 cubic through keyframes (no overshoot, zero slope at the first and last key)."""
    tk, yk = np.asarray(tk, dtype=np.float64), np.asarray(yk, dtype=np.float64)
    shape = (-1,) + (1,) * (yk.ndim - 1)
    h = np.diff(tk).reshape(shape)
    d = np.diff(yk, axis=0) / h
    slopes = np.zeros_like(yk)
    if len(tk) > 2:
        w1, w2 = 2 * h[1:] + h[:-1], h[1:] + 2 * h[:-1]
        same = d[:-1] * d[1:] > 0
        # Weighted harmonic mean of the neighbouring secants (Fritsch-Butland); flat at local extrema.
        safe = np.where(same, d[:-1], 1.0), np.where(same, d[1:], 1.0)
        slopes[1:-1] = np.where(same, (w1 + w2) / (w1 / safe[0] + w2 / safe[1]), 0.0)
    return _hermite(tk, yk, slopes, t)


def _keyed(t: np.ndarray, keys: list[tuple[float, float]]) -> np.ndarray:
    """A scalar PCHIP curve through (time, value) keys."""
    return _pchip([k[0] for k in keys], [k[1] for k in keys], t)


def _pose_track(t: np.ndarray, keys: list[Key]) -> Track:
    """Joint channels through keyframe poses; a joint absent from a key is at rest (0, 0, 0) there."""
    names = sorted({j for _, pose in keys for j in pose}, key=lambda n: (n != "root", n))
    times = [k[0] for k in keys]
    return {j: _pchip(times, [pose.get(j, (0.0, 0.0, 0.0)) for _, pose in keys], t) for j in names}


def _both(part: str, zyx: tuple[float, float, float]) -> dict[str, tuple[float, float, float]]:
    """Left joint angles and their mirror image on the right (rotations about Y and Z change sign)."""
    z, y, x = zyx
    return {f"Left{part}": (z, y, x), f"Right{part}": (-z, -y, x)}


def _sides(
    part: str, left: tuple[float, float, float], right: tuple[float, float, float]
) -> dict[str, tuple[float, float, float]]:
    """Left angles and right angles given as the mirror images they would have on the left."""
    return {f"Left{part}": left, **{k: v for k, v in _both(part, right).items() if k.startswith("Right")}}


# ----------------------------------------------------------------------------- rotations


def _axis_rot(axis: int, angle_rad: np.ndarray) -> np.ndarray:
    angle_rad = np.asarray(angle_rad, dtype=np.float64)
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    m = np.zeros((*angle_rad.shape, 3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m[..., axis, axis] = 1.0
    m[..., i, i] = c
    m[..., j, j] = c
    m[..., i, j] = -s
    m[..., j, i] = s
    return m


def _ry(deg: np.ndarray) -> np.ndarray:
    return _axis_rot(1, np.deg2rad(deg))


def _rx(deg: np.ndarray) -> np.ndarray:
    return _axis_rot(0, np.deg2rad(deg))


def _foot_rot(yaw_deg: np.ndarray, pitch_deg: np.ndarray) -> np.ndarray:
    """Foot orientation: heading yaw, then pitch about its lateral axis (positive: toes down)."""
    return _ry(yaw_deg) @ _rx(pitch_deg)


def _soft_clip(x: np.ndarray, lo: float, hi: float, softness: float = 4.0) -> np.ndarray:
    """x kept within [lo, hi] by smooth saturation: unchanged well inside, C-infinity everywhere."""
    return lo + softness * (np.logaddexp(0.0, (x - lo) / softness) - np.logaddexp(0.0, (x - hi) / softness))


def _matrix_to_zyx(r: np.ndarray) -> np.ndarray:
    """BVH channels (z, y, x) deg with R = Rz Ry Rx, continuous along axis 0."""
    y = np.arcsin(np.clip(-r[..., 2, 0], -1.0, 1.0))
    z = np.arctan2(r[..., 1, 0], r[..., 0, 0])
    x = np.arctan2(r[..., 2, 1], r[..., 2, 2])
    return np.rad2deg(np.unwrap(np.stack([z, y, x], axis=-1), axis=0))


def _apply(r: np.ndarray, v: np.ndarray) -> np.ndarray:
    return np.einsum("...ij,...j->...i", r, v)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _frame(up: np.ndarray, lateral: np.ndarray) -> np.ndarray:
    """Rotation whose local +Y is `up` and local +X is `lateral` (made orthogonal to it)."""
    y = _unit(up)
    x = _unit(lateral - np.sum(lateral * y, axis=-1, keepdims=True) * y)
    return np.stack([x, y, np.cross(x, y)], axis=-1)


# ----------------------------------------------------------------------------- design -> clip


@dataclass
class _Design:
    """A motion before its ground pass: root (m, Y-up world), channels (deg) and flight frames."""

    root_pos: np.ndarray  # (T, 3); for contact-resolved designs only frame 0's x, z are used
    root_rot: np.ndarray  # (T, 3) Zrotation, Yrotation, Xrotation
    joints: Track
    flight: np.ndarray  # (T,) bool: nothing touches the ground; contact-resolved: the body may take off
    resolve_contacts: bool


def _clip(root_pos_m: np.ndarray, root_rot: np.ndarray, joints: Track) -> BvhClip:
    frames = np.zeros((root_pos_m.shape[0], _SKELETON.num_channels))
    frames[:, :3] = root_pos_m * _CM_PER_M
    frames[:, 3:6] = root_rot
    for name, values in joints.items():
        col = 3 + 3 * _NAMES.index(name)
        frames[:, col : col + 3] = values
    return BvhClip(_SKELETON, frames, _DT)


def _fk_m(root_pos_m: np.ndarray, d: _Design) -> tuple[np.ndarray, np.ndarray]:
    pos, rot = forward_kinematics(_clip(root_pos_m, d.root_rot, d.joints))
    return pos / _CM_PER_M, rot


def _com(pos: np.ndarray) -> np.ndarray:
    idx = [_NAMES.index(n) for n in _MASS]
    w = np.array(list(_MASS.values()))
    return np.einsum("tjk,j->tk", pos[:, idx], w / w.sum())


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) frame of each run of True."""
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1, strict=True))


def _resolve_contacts(d: _Design, pos: np.ndarray, rot: np.ndarray, com: np.ndarray) -> np.ndarray:
    """Root positions (T, 3) m keeping the lowest contact sphere on the ground, rolling without slip.

    `pos`, `rot`, `com` come from FK with the root at the origin. Inside the design's flight windows
    the body takes off wherever a ballistic centre of mass (launched with its current velocity) would
    rise above the supported height, i.e. where support would have to pull the body down faster than
    gravity, and it lands where the parabola meets the ground again.
    """
    idx = np.array([_NAMES.index(n) for n in _CONTACT_R_M])
    radius = np.array(list(_CONTACT_R_M.values()))
    clearance = pos[:, idx, 1] - radius
    lowest = np.argmin(clearance, axis=1)
    support = -clearance.min(axis=1)
    root = np.zeros_like(com)
    root[:, 1] = support
    root[0, [0, 2]] = d.root_pos[0, [0, 2]]
    t = 1
    while t < len(root):
        land = _fly(root, com, support, t) if d.flight[t] and t >= 2 else t
        if land > t:
            t = land + 1
            continue
        j, r = idx[lowest[t]], radius[lowest[t]]
        turn = quat.to_rotvec(quat.from_matrix(rot[t, j] @ rot[t - 1, j].T))
        # A sphere rolling by `turn` advances its centre by turn x (r * up): dx = -r wz, dz = r wx.
        root[t, 0] = root[t - 1, 0] + pos[t - 1, j, 0] - pos[t, j, 0] - r * turn[2]
        root[t, 2] = root[t - 1, 2] + pos[t - 1, j, 2] - pos[t, j, 2] + r * turn[0]
        t += 1
    return root


def _fly(root: np.ndarray, com: np.ndarray, support: np.ndarray, t: int) -> int:
    """Launch the centre of mass from frame t - 1 with its velocity there; fill the root along the
    parabola up to the frame where the body meets the ground, and return that frame (t: no flight)."""
    c0 = root[t - 1] + com[t - 1]
    v = (c0 - root[t - 2] - com[t - 2]) / _DT
    k = t
    while k < len(root) - 1:
        tau = (k - t + 1) * _DT
        c = c0 + v * tau - [0.0, 0.5 * _G * tau * tau, 0.0]
        if c[1] - com[k, 1] <= support[k]:
            root[k, [0, 2]] = (c - com[k])[[0, 2]]
            break
        root[k] = c - com[k]
        k += 1
    return k


def _ballistic(root: np.ndarray, com_rel: np.ndarray, flight: np.ndarray) -> np.ndarray:
    """Move the root in each designed flight so the centre of mass flies on a parabola between the
    support frames around it (`com_rel`: centre of mass relative to the root)."""
    root = root.copy()
    for first, last in _runs(flight):
        i0, i1 = first - 1, last + 1
        c0, c1 = root[i0] + com_rel[i0], root[i1] + com_rel[i1]
        dur = (i1 - i0) * _DT
        tau = (np.arange(first, last + 1) - i0) * _DT
        c = c0 + (c1 - c0) * (tau / dur)[:, None]
        vy = (c1[1] - c0[1]) / dur + 0.5 * _G * dur
        c[:, 1] = c0[1] + vy * tau - 0.5 * _G * tau**2
        root[first : last + 1] = c - com_rel[first : last + 1]
    return root


def _finish(d: _Design) -> BvhClip:
    """Apply the ground pass (contacts, flights) and write the channels into a clip."""
    pos, rot = _fk_m(np.zeros_like(d.root_pos), d)
    com_rel = _com(pos)
    if d.resolve_contacts:
        return _clip(_resolve_contacts(d, pos, rot, com_rel), d.root_rot, d.joints)
    return _clip(_ballistic(d.root_pos, com_rel, d.flight), d.root_rot, d.joints)


# ----------------------------------------------------------------------------- foot-driven motions


@dataclass
class _Foot:
    ankle: np.ndarray  # (T, 3) m, world
    rot: np.ndarray  # (T, 3, 3) world orientation of the foot
    contact: np.ndarray  # (T,) bool


def _on_pivot(pivot: np.ndarray, pivot_local: np.ndarray, yaw: np.ndarray, pitch: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Ankle and foot rotation for a foot turning about a ground point fixed in the world."""
    r = _foot_rot(yaw, pitch)
    return pivot - _apply(r, pivot_local), r


def _rolling_foot(ankle0: np.ndarray, yaw: np.ndarray, pitch: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A foot planted flat at `ankle0` that rocks on its heel (pitch < 0) or on its ball (pitch > 0)."""
    heading = _ry(yaw)
    on_heel = _on_pivot(ankle0 + _apply(heading, _HEEL_M), _HEEL_M, yaw, pitch)
    on_ball = _on_pivot(ankle0 + _apply(heading, _BALL_M), _BALL_M, yaw, pitch)
    heel = (pitch < 0)[..., None]
    return np.where(heel, on_heel[0], on_ball[0]), on_heel[1]


def _leg_ik(hip: np.ndarray, ankle: np.ndarray, foot_rot: np.ndarray, pelvis_rot: np.ndarray) -> list[np.ndarray]:
    """Hip, knee and ankle channels (T, 3 deg) reaching `ankle` with the foot at `foot_rot`.

    The knee bends toward the toes and the pelvis front; a target at or beyond full reach is
    approached along the hip-ankle line, a few millimetres short, with the knee slightly bent.
    """
    span = ankle - hip
    dist = np.linalg.norm(span, axis=-1, keepdims=True)
    axis = span / dist
    full = _THIGH_M + _SHIN_M
    # Soft limit: approaching full extension ever more slowly keeps the knee speed finite there.
    soft = 0.995 * full
    reach = np.where(dist > soft, soft + (full - soft) * (1 - np.exp(-(dist - soft) / (full - soft))), dist)
    reach = np.maximum(reach, 0.2)
    front = foot_rot[..., 2] + pelvis_rot[..., 2]
    toward = _unit(front - np.sum(front * axis, axis=-1, keepdims=True) * axis)
    cos_a = (_THIGH_M**2 + reach**2 - _SHIN_M**2) / (2 * _THIGH_M * reach)
    knee = hip + _THIGH_M * (cos_a * axis + np.sqrt(np.clip(1 - cos_a**2, 0, 1)) * toward)
    hinge = np.cross(toward, axis)
    thigh = _frame(hip - knee, hinge)
    shank = _frame(knee - (hip + reach * axis), hinge)
    local = [np.swapaxes(pelvis_rot, -1, -2) @ thigh, np.swapaxes(thigh, -1, -2) @ shank]
    local.append(np.swapaxes(shank, -1, -2) @ foot_rot)
    return [_matrix_to_zyx(r) for r in local]


def _foot_driven(
    pelvis: np.ndarray,
    yaw_deg: np.ndarray,
    pitch_deg: np.ndarray,
    feet: dict[str, _Foot],
    upper: Track,
    leg_offsets: Track | None = None,
) -> _Design:
    """A design whose legs solve IK to the feet; `leg_offsets` (deg) are added after IK (kicks).

    Feet in the air keep their ankles within a human range: toes up at most ~30 deg, down ~50 deg.
    """
    pelvis_rot = _ry(yaw_deg) @ _rx(pitch_deg)
    joints = dict(upper)
    for side, sign in (("Left", 1.0), ("Right", -1.0)):
        hip = pelvis + _apply(pelvis_rot, _HIP_M * np.array([sign, 1.0, 1.0]))
        foot = feet[side]
        for part, values in zip(("UpLeg", "Leg", "Foot"), _leg_ik(hip, foot.ankle, foot.rot, pelvis_rot), strict=True):
            joints[side + part] = values
        free = ~foot.contact
        joints[side + "Foot"][free, 2] = _soft_clip(joints[side + "Foot"][free, 2], -32.0, 50.0)
    for name, offset in (leg_offsets or {}).items():
        joints[name] = joints[name] + offset
    root_rot = np.stack([np.zeros_like(yaw_deg), yaw_deg, pitch_deg], axis=-1)
    flight = ~(feet["Left"].contact | feet["Right"].contact)
    return _Design(pelvis, root_rot, joints, flight, resolve_contacts=False)


@dataclass(frozen=True)
class _Gait:
    """How a person steps: timing, foot placement, pelvis motion and arm swing."""

    period_s: float  # stride: two steps
    duty: float  # fraction of a stride each foot is on the ground; below 0.5 there are flight phases
    half_width_m: float  # lateral distance of each ankle from the path
    foot_ahead_m: float  # flat-foot ankle ahead of the path point at mid-stance
    lift_m: float  # extra ankle height at mid-swing
    strike_deg: float  # foot pitch at touchdown (negative: toes up, rocking on the heel)
    toe_off_deg: float  # foot pitch at lift-off (positive: heel up, rocking on the ball)
    toe_out_deg: float
    pelvis_m: float  # pelvis height while moving (walking: mean; running: at touchdown and take-off)
    bob_m: float  # walking: pelvis rise at mid-stance
    sway_m: float  # pelvis shift toward the stance foot
    lean_deg: float  # pelvis pitched forward
    pelvis_yaw_deg: float  # pelvis turning with the swinging leg
    arm_swing_deg: float
    elbow_deg: float


_WALK = _Gait(1.0, 0.60, 0.09, 0.0, 0.06, -12.0, 28.0, 6.0, 0.915, 0.02, 0.025, 3.0, 5.0, 22.0, 15.0)
_JOG = _Gait(0.66, 0.38, 0.08, -0.11, 0.13, -6.0, 26.0, 5.0, 0.93, 0.0, 0.015, 8.0, 8.0, 35.0, 85.0)
_TURN = _Gait(0.80, 0.62, 0.10, 0.0, 0.05, 0.0, 15.0, 4.0, 0.93, 0.01, 0.02, 2.0, 0.0, 5.0, 15.0)
_SIDE = _Gait(0.90, 0.65, 0.15, 0.0, 0.06, 0.0, 10.0, 8.0, 0.89, 0.01, 0.0, 8.0, 0.0, 5.0, 30.0)


def _interp_rows(t: np.ndarray, values: np.ndarray, at: float) -> np.ndarray:
    return np.array([np.interp(at, t, values[:, k]) for k in range(values.shape[1])])


def _roll_spans(on: float, off: float, step_s: float) -> tuple[float, float]:
    """Durations (s) of rolling off the heel after touchdown and onto the ball before lift-off."""
    span = min(off - on, step_s)
    return 0.2 * span, 0.45 * span


def _stance_pitch(t: np.ndarray, on: float, off: float, strike: float, toe_off: float, step_s: float) -> np.ndarray:
    """Foot pitch (deg) over a stance: rolling off the heel after touchdown, onto the ball before lift-off.

    The roll onto the ball accelerates up to lift-off, so the foot leaves the ground already moving.
    """
    roll_in, roll_out = _roll_spans(on, off, step_s)
    pitch = strike * (1.0 - _ramp((t - on) / roll_in)) if strike else np.zeros_like(t)
    return pitch + (toe_off * np.clip((t - (off - roll_out)) / roll_out, 0.0, 1.0) ** 2 if toe_off else 0.0)


def _gait_foot(t: np.ndarray, stances: list[tuple[float, float]], plants: list[np.ndarray], yaws: list[float], g: _Gait) -> _Foot:
    """World track of one foot: planted during each stance, swung between consecutive stances.

    The swing starts with the velocity the foot had when it rolled off its ball and ends at rest,
    so foot position and pitch are C1 across lift-off and touchdown.
    """
    n = len(t)
    ankle, rot, contact = np.zeros((n, 3)), np.zeros((n, 3, 3)), np.zeros(n, dtype=bool)
    step_s = g.duty * g.period_s
    last = len(stances) - 1

    def planted(k: int, when: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        on, off = stances[k]
        pitch = _stance_pitch(when, on, off, g.strike_deg if k > 0 else 0.0, g.toe_off_deg if k < last else 0.0, step_s)
        return _rolling_foot(plants[k], np.full_like(when, yaws[k]), pitch)

    for k, (on, off) in enumerate(stances):
        m = (t >= on) & (t <= off)
        ankle[m], rot[m] = planted(k, t[m])
        contact[m] = True
        if k == last:
            continue
        nxt = stances[k + 1][0]
        m = (t > off) & (t < nxt)
        tau, dur = t[m] - off, nxt - off
        h = 1e-4
        (a_pre, a0), _ = planted(k, np.array([off - h, off]))
        a1 = planted(k + 1, np.array([nxt]))[0][0]
        ankle[m] = _hermite([0.0, dur], [a0, a1], [(a0 - a_pre) / h, np.zeros(3)], tau)
        ankle[m, 1] += g.lift_m * _bump(tau / dur)
        pitch_rate = 2.0 * g.toe_off_deg / _roll_spans(on, off, step_s)[1]
        mid_rate = (g.strike_deg - g.toe_off_deg) / dur
        pitch = _hermite([0.0, 0.5 * dur, dur], [g.toe_off_deg, 0.0, g.strike_deg], [pitch_rate, mid_rate, 0.0], tau)
        yaw = yaws[k] + (yaws[k + 1] - yaws[k]) * _minjerk(tau / dur)
        rot[m] = _foot_rot(yaw, pitch)
    return _Foot(ankle, rot, contact)


def _locomotion(
    t: np.ndarray,
    g: _Gait,
    velocity: np.ndarray,
    heading_deg: np.ndarray,
    activity: np.ndarray,
    steps: tuple[float, float],
    amplitude: float,
) -> _Design:
    """Stepping along a path: `velocity` (T, 2) = (leftward, forward) m/s in the heading frame.

    Steps (right foot first) start lifting at steps[0] and land until steps[1] (s); `activity`
    (0..1) fades in and out the pelvis height, bob, sway and lean and, when running, the flights.
    """
    heading = _ry(heading_deg)
    step_vel = _apply(heading, np.stack([velocity[:, 0], np.zeros(len(t)), velocity[:, 1]], axis=-1))
    path = np.concatenate([[np.zeros(3)], np.cumsum(0.5 * (step_vel[1:] + step_vel[:-1]) * _DT, axis=0)])
    run = g.duty < 0.5
    # Running eases in and out through a walking duty factor, so flights grow and shrink smoothly.
    touchdowns = np.arange(steps[0] + (1 - max(g.duty, 0.55)) * g.period_s, steps[1] + 1e-9, g.period_s / 2)
    duty = np.interp(touchdowns, t, 0.55 + (g.duty - 0.55) * activity) if run else np.full(len(touchdowns), g.duty)
    feet = {}
    for side, sign, first in (("Right", -1.0, 0), ("Left", 1.0, 1)):
        ks = range(first, len(touchdowns), 2)
        stances = [(0.0, touchdowns[first] - (1 - duty[first]) * g.period_s)]
        stances += [(touchdowns[k], touchdowns[k] + duty[k] * g.period_s) for k in ks]
        stances[-1] = (stances[-1][0], t[-1] + _DT)
        mids = [0.0] + [0.5 * (a + b) for a, b in stances[1:-1]] + [t[-1]]
        plants, yaws = [], []
        for mid in mids:
            psi = float(np.interp(mid, t, heading_deg))
            ahead = g.foot_ahead_m * float(np.interp(mid, t, activity))
            offset = _apply(_ry(psi), np.array([sign * g.half_width_m, 0.0, ahead]))
            plants.append(_interp_rows(t, path, mid) + offset + [0.0, _ANKLE_R_M, 0.0])
            yaws.append(psi + sign * g.toe_out_deg)
        feet[side] = _gait_foot(t, stances, plants, yaws, g)
    mid_right = touchdowns[0] + 0.5 * duty[0] * g.period_s
    phase = 2 * np.pi * (t - mid_right) / g.period_s
    sway = -g.sway_m * amplitude * activity * np.cos(phase)
    pelvis = path + _apply(heading, np.stack([sway, np.zeros(len(t)), np.zeros(len(t))], axis=-1))
    pelvis[:, 1] = _STAND_M + (g.pelvis_m - _STAND_M) * activity
    if run:
        pelvis[:, 1] -= _running_dips(t, touchdowns, duty, g.period_s)
    else:
        pelvis[:, 1] += g.bob_m * amplitude * activity * np.cos(2 * phase)
    return _gait_body(t, g, pelvis, heading_deg, activity, feet, amplitude)


def _running_dips(t: np.ndarray, touchdowns: np.ndarray, duty: np.ndarray, period_s: float) -> np.ndarray:
    """Pelvis lowering (m) in each running stance, matched to the vertical speed of the flight after it."""
    dip = np.zeros(len(t))
    # The last two steps are the final stances of both feet: no flight follows them.
    for on, d in zip(touchdowns[:-2], duty[:-2], strict=True):
        flight_s = period_s / 2 - d * period_s
        if flight_s <= 0:
            continue
        stance_s = d * period_s
        depth = 0.5 * _G * flight_s * stance_s / np.pi  # slope at the stance ends = take-off speed g*T/2
        m = (t >= on) & (t <= on + stance_s)
        dip[m] += depth * np.sin(np.pi * (t[m] - on) / stance_s)
    return dip


def _gait_body(
    t: np.ndarray,
    g: _Gait,
    pelvis: np.ndarray,
    heading_deg: np.ndarray,
    activity: np.ndarray,
    feet: dict[str, _Foot],
    amplitude: float,
) -> _Design:
    """Pelvis turning and arms swinging against the legs, from how far each foot is ahead of the pelvis."""
    front = _ry(heading_deg)[..., 2]
    ahead = {s: np.sum((feet[s].ankle - pelvis) * front, axis=-1) for s in feet}
    scale = max(0.1, float(np.max(np.abs(np.concatenate(list(ahead.values()))))))
    swing = {s: ahead[s] / scale for s in ahead}
    yaw_osc = -g.pelvis_yaw_deg * amplitude * 0.5 * (swing["Left"] - swing["Right"])
    arm = {"Left": -g.arm_swing_deg * amplitude * swing["Right"], "Right": -g.arm_swing_deg * amplitude * swing["Left"]}
    zero = np.zeros(len(t))
    lean = g.lean_deg * activity
    upper = {
        "Spine1": np.stack([zero, -0.5 * yaw_osc, zero], axis=-1),
        "Spine2": np.stack([zero, -0.5 * yaw_osc, zero], axis=-1),
        "Neck": np.stack([zero, zero, -0.5 * lean], axis=-1),
        "Head": np.stack([zero, zero, -0.5 * lean], axis=-1),
    }
    for side, sign in (("Left", 1.0), ("Right", -1.0)):
        elbow = -(g.elbow_deg + 0.4 * np.maximum(0.0, -arm[side])) * (0.3 + 0.7 * activity)
        upper[side + "Arm"] = np.stack([np.full(len(t), 6.0 * sign), zero, arm[side]], axis=-1)
        upper[side + "ForeArm"] = np.stack([zero, zero, elbow], axis=-1)
    yaw = heading_deg + yaw_osc
    return _foot_driven(_within_reach(pelvis, _ry(yaw) @ _rx(lean), feet), yaw, lean, feet, upper)


def _within_reach(pelvis: np.ndarray, pelvis_rot: np.ndarray, feet: dict[str, _Foot]) -> np.ndarray:
    """The pelvis lowered, smoothly, wherever a planted ankle would be beyond the soft IK limit (99.5% reach)."""
    limit = np.full(len(pelvis), np.inf)
    for side, sign in (("Left", 1.0), ("Right", -1.0)):
        hip = _apply(pelvis_rot, _HIP_M * np.array([sign, 1.0, 1.0]))
        gap = feet[side].ankle - pelvis - hip
        rise = np.sqrt(np.maximum(0.0, (0.995 * (_THIGH_M + _SHIN_M)) ** 2 - gap[:, 0] ** 2 - gap[:, 2] ** 2))
        limit = np.where(feet[side].contact, np.minimum(limit, feet[side].ankle[:, 1] + rise - hip[:, 1]), limit)
    drop = np.maximum(0.0, pelvis[:, 1] - limit)
    # A running maximum then a window of the same width keeps every required drop while rounding its corners.
    half = int(0.2 * FPS)
    drop = np.lib.stride_tricks.sliding_window_view(np.pad(drop, half), 2 * half + 1).max(axis=-1)
    window = np.hanning(2 * half + 3)[1:-1]
    drop = np.convolve(np.pad(drop, half, mode="edge"), window / window.sum(), mode="valid")
    return pelvis - np.outer(drop, [0.0, 1.0, 0.0])


def _standing_feet(t: np.ndarray, half_width_m: float, toe_out_deg: float, heading_deg: float) -> dict[str, _Foot]:
    """Both feet planted flat for the whole clip, placed about the origin and turned to `heading_deg`."""
    feet = {}
    for side, sign in (("Left", 1.0), ("Right", -1.0)):
        ankle = _apply(_ry(heading_deg), np.array([sign * half_width_m, _ANKLE_R_M, 0.0]))
        yaw = np.full(len(t), heading_deg + sign * toe_out_deg)
        a, r = _rolling_foot(np.broadcast_to(ankle, (len(t), 3)), yaw, np.zeros(len(t)))
        feet[side] = _Foot(a, r, np.ones(len(t), dtype=bool))
    return feet


def _turned(heading_deg: float, local: np.ndarray) -> np.ndarray:
    return _apply(_ry(heading_deg), local)


# ----------------------------------------------------------------------------- standard set


@dataclass(frozen=True)
class _Variation:
    """How an unseen variant departs from its standard motion (the standard set uses the defaults)."""

    speed: float = 1.0  # tempo and travel speed factor
    amplitude: float = 1.0  # range-of-motion factor
    duration_s: float | None = None  # None: the motion's own length
    heading_deg: float = 0.0  # initial facing, about the vertical
    turn_dps: float = 0.0  # heading change while moving (deg/s); turn_in_place: its sign is the direction


def _heading(t: np.ndarray, v: _Variation, activity: np.ndarray, rate_dps: float) -> np.ndarray:
    return v.heading_deg + np.concatenate([[0.0], np.cumsum(rate_dps * activity[1:] * _DT)])


def _walk(v: _Variation) -> _Design:
    """Walking at ~1.2 m/s from standing to standing, ~0.6 m steps."""
    dur = v.duration_s or 7.0
    t = _times(dur)
    speed = 1.2 * v.speed
    g = replace(_WALK, period_s=2 * 0.6 * np.sqrt(v.speed) / speed)
    act = _activity(t, (0.4, 1.4), (dur - 1.7, dur - 0.6))
    vel = np.stack([np.zeros(len(t)), speed * act], axis=-1)
    return _locomotion(t, g, vel, _heading(t, v, act, v.turn_dps), act, (0.45, dur - 0.6), v.amplitude)


def _jog(v: _Variation) -> _Design:
    """Jogging at ~2.5 m/s with short flights (duty factor 0.38), easing in from and out to standing."""
    dur = v.duration_s or 6.0
    t = _times(dur)
    speed = 2.5 * v.speed
    g = replace(_JOG, period_s=_JOG.period_s / np.sqrt(v.speed))
    act = _activity(t, (0.3, 1.6), (dur - 1.8, dur - 0.5))
    vel = np.stack([np.zeros(len(t)), speed * act], axis=-1)
    return _locomotion(t, g, vel, _heading(t, v, act, v.turn_dps), act, (0.35, dur - 0.5), v.amplitude)


def _turn_in_place(v: _Variation) -> _Design:
    """Stepping on the spot through a full turn (360 deg x amplitude), left unless turn_dps < 0."""
    dur = v.duration_s or 6.0
    t = _times(dur)
    act = _activity(t, (0.4, 1.2), (dur - 1.4, dur - 0.6))
    total = 360.0 * v.amplitude * (-1.0 if v.turn_dps < 0 else 1.0)
    heading = _heading(t, v, act, total / (np.sum(act[1:]) * _DT))
    g = replace(_TURN, period_s=_TURN.period_s / v.speed)
    return _locomotion(t, g, np.zeros((len(t), 2)), heading, act, (0.45, dur - 0.6), v.amplitude)


def _side_step(v: _Variation) -> _Design:
    """Side-stepping left ~0.8 m and back in a slightly crouched stance."""
    dur = v.duration_s or 7.0
    t = _times(dur)
    act = _activity(t, (0.4, 1.0), (dur - 1.0, dur - 0.4))
    u = np.clip((t - 0.5) / (dur - 1.1), 0.0, 1.0)
    vel = np.stack([0.42 * v.speed * np.sin(2 * np.pi * u), np.zeros(len(t))], axis=-1)
    g = replace(_SIDE, period_s=_SIDE.period_s / np.sqrt(v.speed), half_width_m=0.15 * np.sqrt(v.amplitude))
    return _locomotion(t, g, vel, _heading(t, v, act, 0.0), act, (0.45, dur - 0.5), v.amplitude)


def _squat(v: _Variation) -> _Design:
    """Bodyweight squats: pelvis down ~0.4 m (thighs near horizontal), hips back, arms forward."""
    dur = v.duration_s or 7.0
    t = _times(dur)
    rep_s, rest_s = 2.4 / v.speed, 0.35
    reps = max(1, int((dur - 1.2 + rest_s) // (rep_s + rest_s)))
    keys = [(0.0, 0.0)]
    for k in range(reps):
        s = 0.6 + k * (rep_s + rest_s)
        keys += [(s, 0.0), (s + 0.45 * rep_s, 1.0), (s + 0.55 * rep_s, 1.0), (s + rep_s, 0.0)]
    keys.append((dur, 0.0))
    q = _keyed(t, keys)
    depth = min(0.45, 0.40 * v.amplitude)
    local = np.stack([np.zeros(len(t)), _STAND_M - 0.01 - depth * q, -0.42 * depth * q], axis=-1)
    zero = np.zeros(len(t))
    upper = {
        **{f"{s}Arm": np.stack([np.full(len(t), k * 5.0), zero, -85.0 * q], axis=-1) for s, k in (("Left", 1), ("Right", -1))},
        **{f"{s}ForeArm": np.stack([zero, zero, -10.0 * q], axis=-1) for s in ("Left", "Right")},
        "Spine1": np.stack([zero, zero, -6.0 * q], axis=-1),
        "Neck": np.stack([zero, zero, -22.0 * q], axis=-1),
        "Head": np.stack([zero, zero, -10.0 * q], axis=-1),
    }
    feet = _standing_feet(t, 0.14, 12.0, v.heading_deg)
    pitch = 95.0 * depth * q
    return _foot_driven(_turned(v.heading_deg, local), np.full(len(t), v.heading_deg), pitch, feet, upper)


def _arm_dance(v: _Variation) -> _Design:
    """Dancing on the spot: knee bounce, hip sway and a sequence of arm moves (waves, circles, punches, pumps)."""
    dur = v.duration_s or 8.0
    t = _times(dur)
    beat = 2 * np.pi * 1.6 * v.speed * t  # 1.6 Hz bounce
    env = _activity(t, (0.2, 0.9), (dur - 0.9, dur - 0.2))
    a = v.amplitude
    local = np.stack(
        [
            0.05 * a * env * np.sin(beat / 2),
            _STAND_M - 0.03 - 0.02 * a * env * (0.5 - 0.5 * np.cos(beat)),
            np.zeros(len(t)),
        ],
        axis=-1,
    )
    yaw = v.heading_deg + 10.0 * a * env * np.sin(beat / 4)
    upper = _dance_arms(t, beat, env, a, dur)
    zero = np.zeros(len(t))
    upper["Neck"] = np.stack([zero, zero, 8.0 * env * np.sin(beat)], axis=-1)
    upper["Spine1"] = np.stack([4.0 * a * env * np.sin(beat / 2), -5.0 * a * env * np.sin(beat / 4), zero], axis=-1)
    feet = _standing_feet(t, 0.16, 10.0, v.heading_deg)
    return _foot_driven(_turned(v.heading_deg, local), yaw, np.zeros(len(t)), feet, upper)


def _dance_arms(t: np.ndarray, beat: np.ndarray, env: np.ndarray, a: float, dur: float) -> Track:
    """Four arm moves, each a quarter of the clip, cross-faded over 0.5 s."""
    slow = beat / 2
    moves: list[dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]] = [
        {  # alternating overhead waves
            "Arm": (95 + 55 * np.sin(slow), 0 * t, -20 + 0 * t),
            "ForeArm": (0 * t, 0 * t, -35 - 30 * np.sin(beat)),
        },
        {  # forward arm circles
            "Arm": (25 + 20 * np.cos(slow), 0 * t, -85 + 65 * np.sin(slow)),
            "ForeArm": (0 * t, 0 * t, -20 + 0 * t),
        },
        {  # punches
            "Arm": (15 + 0 * t, 0 * t, -60 - 25 * np.sin(slow)),
            "ForeArm": (0 * t, 0 * t, -70 - 55 * np.sin(slow + np.pi)),
        },
        {  # raise-the-roof pumps
            "Arm": (150 + 15 * np.sin(beat), 0 * t, -10 + 0 * t),
            "ForeArm": (0 * t, 0 * t, -60 + 40 * np.sin(beat)),
        },
    ]
    quarter = dur / 4
    out: Track = {}
    for k, move in enumerate(moves):
        w = env * _activity(t, (k * quarter - 0.25, k * quarter + 0.25), ((k + 1) * quarter - 0.25, (k + 1) * quarter + 0.25))
        if k == 0:
            w = env * (1.0 - _ramp((t - (quarter - 0.25)) / 0.5))
        if k == len(moves) - 1:
            w = env * _ramp((t - (k * quarter - 0.25)) / 0.5)
        for part, (z, y, x) in move.items():
            left = np.stack([z, y, x], axis=-1) * a * w[:, None]
            # The right arm does the move half a slow beat later, mirrored.
            lag = np.stack([np.interp(t - 1 / 1.6, t, c) for c in (z, y, x)], axis=-1) * a * w[:, None]
            out[f"Left{part}"] = out.get(f"Left{part}", 0) + left
            out[f"Right{part}"] = out.get(f"Right{part}", 0) + lag * np.array([-1.0, -1.0, 1.0])
    return out


# ----------------------------------------------------------------------------- extreme set: jumps and kicks


def _flight_s(y0: float, vy: float, y1: float) -> float:
    """Time (s) for a body leaving height y0 at vertical speed vy to come down to y1 (m)."""
    return (vy + np.sqrt(vy * vy + 2 * _G * (y0 - y1))) / _G


@dataclass(frozen=True)
class _Jump:
    """One jump from standing to standing: timing (s), pelvis heights (m), speeds (m/s), spin (deg)."""

    start_s: float
    crouch_m: float = 0.68
    takeoff_m: float = 1.03
    vy: float = 2.6
    vz: float = 0.0  # forward speed in flight
    land_m: float = 1.0
    lean_deg: float = 40.0
    spin_deg: float = 0.0  # pelvis yaw added in the air
    crouch_s: float = 0.55
    push_s: float = 0.28
    absorb_s: float = 0.28
    rise_s: float = 0.75

    @property
    def takeoff_s(self) -> float:
        return self.start_s + self.crouch_s + self.push_s

    @property
    def land_s(self) -> float:
        return self.takeoff_s + _flight_s(self.takeoff_m, self.vy, self.land_m)

    @property
    def end_s(self) -> float:
        return self.land_s + self.absorb_s + self.rise_s


def _jump_pelvis(t: np.ndarray, jumps: list[_Jump]) -> tuple[np.ndarray, np.ndarray, list[float]]:
    """Pelvis (T, 3) m and pitch (deg) through the jumps, and where (z, m) the feet land after each jump.

    Heights and forward positions are Hermite knots with the take-off velocity at take-off and the
    ballistic velocity at touchdown, so push-off, flight and landing join with continuous speed.
    """
    ky, kz, kp, feet_z = [(0.0, _STAND_M, 0.0)], [(0.0, 0.0, 0.0)], [(0.0, 0.0)], []
    z = 0.0
    for j in jumps:
        fly = j.land_s - j.takeoff_s
        back = 0.2 + 0.025 * j.vz  # hips behind the feet in the crouch keep the shins near upright
        z_to = z + 0.06 * j.vz
        z_ld = z_to + j.vz * fly
        land_feet = z_ld + 0.14 * j.vz  # feet reach forward of the pelvis when landing a long jump
        ky += [(j.start_s, _STAND_M, 0.0), (j.start_s + j.crouch_s, j.crouch_m, 0.0), (j.takeoff_s, j.takeoff_m, j.vy)]
        ky += [
            (j.land_s, j.land_m, j.vy - _G * fly),
            (j.land_s + j.absorb_s, j.crouch_m + 0.02, 0.0),
            (j.end_s, _STAND_M, 0.0),
        ]
        kz += [(j.start_s, z, 0.0), (j.start_s + j.crouch_s, z - back, 0.0), (j.takeoff_s, z_to, j.vz)]
        absorbed = land_feet - 0.18 + 0.06 * j.vz
        kz += [(j.land_s, z_ld, j.vz), (j.land_s + j.absorb_s, absorbed, 0.0), (j.end_s, land_feet, 0.0)]
        kp += [(j.start_s, 0.0), (j.start_s + j.crouch_s, j.lean_deg), (j.takeoff_s, 5.0), (j.land_s, 8.0 + 8 * j.vz)]
        kp += [(j.land_s + j.absorb_s, j.lean_deg + 5 * j.vz), (j.end_s, 0.0)]
        z = land_feet
        feet_z.append(land_feet)
    end = t[-1] + _DT
    ky.append((end, _STAND_M, 0.0))
    kz.append((end, z, 0.0))
    kp.append((end, 0.0))
    y = _hermite(*np.transpose(ky), t)
    zz = _hermite(*np.transpose(kz), t)
    return np.stack([np.zeros(len(t)), y, zz], axis=-1), _keyed(t, kp), feet_z


def _jumping_feet(
    t: np.ndarray,
    pelvis: np.ndarray,
    pelvis_yaw: np.ndarray,
    jumps: list[_Jump],
    feet_z: list[float],
    foot_yaw: np.ndarray,
    foot_pitch: np.ndarray,
    half_width_m: float = 0.12,
) -> dict[str, _Foot]:
    """Feet on their balls between jumps (yaw and pitch tracks in deg), carried by the body in the air."""
    bounds = [0.0] + [x for j in jumps for x in (j.takeoff_s, j.land_s)] + [t[-1] + _DT]
    spots = [0.0, *feet_z]
    feet = {}
    for side, sign in (("Left", 1.0), ("Right", -1.0)):
        ankle, rot = np.zeros((len(t), 3)), np.zeros((len(t), 3, 3))
        contact = np.zeros(len(t), dtype=bool)
        for k, z in enumerate(spots):
            m = (t >= bounds[2 * k]) & (t <= bounds[2 * k + 1])
            ball = np.array([sign * half_width_m, _ANKLE_R_M, z]) + _BALL_M
            ankle[m], rot[m] = _on_pivot(ball, _BALL_M, foot_yaw[m], foot_pitch[m])
            contact[m] = True
        for first, last in _runs(~contact):
            i0, i1 = first - 1, last + 1
            u = (t[first : last + 1] - t[i0]) / (t[i1] - t[i0])
            frame0, frame1 = _ry(pelvis_yaw[i0]), _ry(pelvis_yaw[i1])
            rel0 = _apply(frame0.T, ankle[i0] - pelvis[i0])
            rel1 = _apply(frame1.T, ankle[i1] - pelvis[i1])
            s = _minjerk(u)[:, None]
            rel = rel0 + (rel1 - rel0) * s + np.outer(0.12 * _bump(u), [0.0, 1.0, 0.0])
            ankle[first : last + 1] = pelvis[first : last + 1] + _apply(_ry(pelvis_yaw[first : last + 1]), rel)
            turn0, turn1 = foot_yaw[i0] - pelvis_yaw[i0], foot_yaw[i1] - pelvis_yaw[i1]  # feet relative to the pelvis
            turn = turn0 + (turn1 - turn0) * s[:, 0]
            pitch = foot_pitch[i0] + (foot_pitch[i1] - foot_pitch[i0]) * s[:, 0] + 15.0 * _bump(u)
            rot[first : last + 1] = _foot_rot(pelvis_yaw[first : last + 1] + turn, pitch)
        feet[side] = _Foot(ankle, rot, contact)
    return feet


def _jump_pitch_keys(jumps: list[_Jump]) -> list[tuple[float, float]]:
    """Foot pitch (deg): heels rise into each take-off, the feet land on their balls and roll flat."""
    keys = [(0.0, 0.0)]
    for j in jumps:
        keys += [(j.takeoff_s - 0.16, 0.0), (j.takeoff_s, 40.0), (j.land_s, 22.0), (j.land_s + 0.14, 0.0)]
    return keys


def _jump_arms(t: np.ndarray, jumps: list[_Jump], tucked: bool) -> Track:
    """Arms swing back in the crouch and up through take-off; a spinning jumper folds them in the air."""
    keys: list[Key] = [(0.0, {})]
    air = (
        {**_both("Arm", (-40.0, 0.0, -60.0)), **_both("ForeArm", (0.0, 0.0, -120.0))}
        if tucked
        else {**_both("Arm", (10.0, 0.0, -140.0)), **_both("ForeArm", (0.0, 0.0, -20.0))}
    )
    for j in jumps:
        crouch = {**_both("Arm", (8.0, 0.0, 55.0)), **_both("ForeArm", (0.0, 0.0, -10.0)), "Spine1": (0.0, 0.0, 15.0)}
        takeoff = {
            **_both("Arm", (10.0, 0.0, -150.0)),
            **_both("ForeArm", (0.0, 0.0, -15.0)),
            "Spine1": (0.0, 0.0, -5.0),
        }
        absorbed = {
            **_both("Arm", (10.0, 0.0, -60.0)),
            **_both("ForeArm", (0.0, 0.0, -20.0)),
            "Spine1": (0.0, 0.0, 15.0),
        }
        keys += [(j.start_s, {}), (j.start_s + j.crouch_s, crouch), (j.takeoff_s, takeoff)]
        keys += [(0.5 * (j.takeoff_s + j.land_s), air), (j.land_s + j.absorb_s, absorbed), (j.end_s, {})]
    keys.append((t[-1] + _DT, {}))
    return _pose_track(t, keys)


def _jump(_: _Variation) -> _Design:
    """A countermovement vertical jump (~0.35 m rise) then a standing long jump (~1 m)."""
    up = _Jump(0.8)
    broad = _Jump(
        up.end_s + 0.4,
        crouch_m=0.66,
        takeoff_m=0.98,
        vy=2.3,
        vz=2.0,
        land_m=0.90,
        lean_deg=35.0,
        push_s=0.3,
        absorb_s=0.3,
    )
    jumps = [up, broad]
    t = _times(broad.end_s + 0.6)
    pelvis, pitch, feet_z = _jump_pelvis(t, jumps)
    zero = np.zeros(len(t))
    feet = _jumping_feet(t, pelvis, zero, jumps, feet_z, zero, _keyed(t, _jump_pitch_keys(jumps)))
    upper = _jump_arms(t, jumps, tucked=False)
    upper["Neck"] = np.stack([zero, zero, -0.5 * pitch], axis=-1)
    return _foot_driven(pelvis, zero, pitch, feet, upper)


def _spin_jump(_: _Variation) -> _Design:
    """Two vertical jumps with a full turn in the air, the first to the left, the second back to the right."""
    first = _Jump(0.8, vy=2.7, spin_deg=290.0)
    second = _Jump(first.end_s + 0.5, vy=2.7, spin_deg=-290.0)
    jumps = [first, second]
    t = _times(second.end_s + 0.6)
    pelvis, pitch, feet_z = _jump_pelvis(t, jumps)
    pelvis_keys, foot_keys = [(0.0, 0.0, 0.0)], [(0.0, 0.0)]
    facing = 0.0
    for j in jumps:
        turn = np.sign(j.spin_deg)
        fly = j.land_s - j.takeoff_s
        rate = j.spin_deg / fly
        # Wind up against the turn, pivot on the balls into take-off, turn in the air, finish on the balls.
        pelvis_keys += [(j.start_s, facing, 0.0), (j.start_s + j.crouch_s, facing - 25 * turn, 0.0)]
        pelvis_keys += [(j.takeoff_s, facing + 20 * turn, rate), (j.land_s, facing + 20 * turn + j.spin_deg, rate)]
        facing += 360.0 * turn
        pelvis_keys.append((j.land_s + 0.3, facing, 0.0))
        foot_keys += [(j.takeoff_s - 0.16, facing - 360 * turn), (j.takeoff_s, facing - 340 * turn)]
        foot_keys += [(j.land_s, facing - 30 * turn), (j.land_s + 0.13, facing)]
    pelvis_keys.append((t[-1] + _DT, facing, 0.0))
    pelvis_yaw = _hermite(*np.transpose(pelvis_keys), t)
    feet = _jumping_feet(t, pelvis, pelvis_yaw, jumps, feet_z, _keyed(t, foot_keys), _keyed(t, _jump_pitch_keys(jumps)))
    upper = _jump_arms(t, jumps, tucked=True)
    zero = np.zeros(len(t))
    upper["Neck"] = np.stack([zero, zero, -0.5 * pitch], axis=-1)
    return _foot_driven(pelvis, pelvis_yaw, pitch, feet, upper)


def _kick_keys(start: float, high: bool) -> list[Key]:
    """Kicking-leg offsets (deg) added to the planted-leg IK: chamber, snap out, recoil, put down."""
    if high:  # straight-leg swing to above hip height
        return [
            (start, {}),
            (start + 0.12, {"UpLeg": (0, 0, -20), "Leg": (0, 0, 20), "Foot": (0, 0, 15)}),
            (start + 0.32, {"UpLeg": (0, 0, -105), "Leg": (0, 0, 3), "Foot": (0, 0, 35)}),
            (start + 0.38, {"UpLeg": (0, 0, -105), "Leg": (0, 0, 3), "Foot": (0, 0, 35)}),
            (start + 0.68, {"UpLeg": (0, 0, -15), "Leg": (0, 0, 25), "Foot": (0, 0, 10)}),
            (start + 0.85, {}),
        ]
    chamber = {"UpLeg": (0, 0, -85), "Leg": (0, 0, 115), "Foot": (0, 0, 25)}
    out = {"UpLeg": (0, 0, -95), "Leg": (0, 0, 5), "Foot": (0, 0, 45)}
    return [
        (start, {}),
        (start + 0.25, chamber),
        (start + 0.37, out),
        (start + 0.43, out),
        (start + 0.56, chamber),
        (start + 0.9, {}),
    ]


def _kick(_: _Variation) -> _Design:
    """Guard up, a right and a left front snap kick, then a right straight-leg high kick."""
    kicks = [(1.0, "Right", False), (3.0, "Left", False), (5.0, "Right", True)]
    t = _times(6.8)
    zero = np.zeros(len(t))
    shift_keys, pitch_keys = [(0.0, 0.0)], [(0.0, 0.0)]
    offsets: Track = {f"{s}{p}": np.zeros((len(t), 3)) for s in ("Left", "Right") for p in ("UpLeg", "Leg", "Foot")}
    lifted = {"Left": np.zeros(len(t), dtype=bool), "Right": np.zeros(len(t), dtype=bool)}
    for start, side, high in kicks:
        end = start + (0.85 if high else 0.9)
        toward = 0.07 if side == "Right" else -0.07  # weight onto the other foot
        shift_keys += [(start - 0.45, 0.0), (start, toward), (end, toward), (end + 0.4, 0.0)]
        pitch_keys += [(start, 0.0), (start + 0.3, -14.0 if high else -10.0), (end - 0.2, -6.0), (end + 0.2, 0.0)]
        keys = _kick_keys(start, high)
        keyed = _pose_track(t, [(k, {side + p: a for p, a in pose.items()}) for k, pose in keys])
        window = (t > start) & (t < end)
        for name, values in keyed.items():
            offsets[name] += np.where(window[:, None], values, 0.0)
        lifted[side] |= window
    local = np.stack([_keyed(t, shift_keys), np.full(len(t), _STAND_M - 0.03), zero], axis=-1)
    feet = _standing_feet(t, 0.13, 8.0, 0.0)
    for side in feet:
        feet[side].contact = ~lifted[side]
    guard = {**_both("Arm", (15.0, 0.0, -40.0)), **_both("ForeArm", (0.0, 0.0, -110.0)), "Neck": (0.0, 0.0, 5.0)}
    upper = _pose_track(t, [(0.0, {}), (0.6, guard), (t[-1] - 0.6, guard), (t[-1] + _DT, {})])
    return _foot_driven(local, zero, _keyed(t, pitch_keys), feet, upper, offsets)


# ----------------------------------------------------------------------------- extreme set: ground acrobatics


def _keyed_design(duration_s: float, keys: list[Key], takeoff: tuple[float, float] | None = None) -> _Design:
    """A contact-resolved design from keyframe poses ("root" is the root's rotation channels) that
    may leave the ground within the `takeoff` window (s)."""
    t = _times(duration_s)
    track = _pose_track(t, keys)
    window = np.zeros(len(t), dtype=bool) if takeoff is None else (t > takeoff[0]) & (t < takeoff[1])
    return _Design(np.zeros((len(t), 3)), track.pop("root"), track, window, resolve_contacts=True)


def _spine(zyx: tuple[float, float, float]) -> dict[str, tuple[float, float, float]]:
    """The same bend at both upper spine joints (z > 0: toward the right side, x > 0: forward)."""
    return {"Spine1": zyx, "Spine2": zyx}


def _cartwheel(_: _Variation) -> _Design:
    """Two side cartwheels to the right (foot, hand, hand, foot, foot), each 360 deg about the forward axis."""
    apart = _both("UpLeg", (8, 0, 0))
    arms_up = _both("Arm", (165, 0, 0))
    lunge = {**arms_up, **_sides("UpLeg", (25, 0, 0), (30, 0, -35)), "RightLeg": (0, 0, 60), "RightFoot": (0, 0, -15)}
    # The right hand goes down first, reaching across; the left follows over the top.
    reach = {
        **_sides("Arm", (150, 0, 0), (115, 0, 0)),
        **_sides("UpLeg", (60, 0, 0), (40, 0, -40)),
        "RightLeg": (0, 0, 60),
    }
    land = {
        **_sides("Arm", (115, 0, 0), (150, 0, 0)),
        **_sides("UpLeg", (40, 0, -40), (60, 0, 0)),
        "LeftLeg": (0, 0, 60),
    }
    rise = {**arms_up, **_sides("UpLeg", (20, 0, -20), (35, 0, 0)), "LeftLeg": (0, 0, 30)}
    keys: list[Key] = [(0.0, {"root": (0, 0, 0), **apart})]
    for k, s in enumerate((0.4, 4.0)):
        a = 360.0 * k
        keys += [
            (s, {"root": (a, 0, 0), **apart}),
            (s + 0.7, {"root": (a, 0, 0), **apart, **arms_up}),
            (s + 1.2, {"root": (a + 20, 0, 0), **lunge, **_spine((15, 0, 0))}),
            (s + 1.5, {"root": (a + 65, 0, 0), **reach, **_spine((20, 0, 0))}),
            (s + 1.85, {"root": (a + 180, 0, 0), **arms_up, **_both("UpLeg", (55, 0, 0))}),
            (s + 2.2, {"root": (a + 295, 0, 0), **land, **_spine((-20, 0, 0))}),
            (s + 2.55, {"root": (a + 340, 0, 0), **rise, **_spine((-8, 0, 0))}),
            (s + 2.9, {"root": (a + 360, 0, 0), **apart, **arms_up}),
            (s + 3.4, {"root": (a + 360, 0, 0), **apart}),
        ]
    return _keyed_design(8.0, keys)


def _forward_roll(_: _Variation) -> _Design:
    """Squat, hands down, tuck the head and roll 360 deg forward over the rounded back, back up to standing."""
    squat = {**_both("UpLeg", (8, 0, -130)), **_both("Leg", (0, 0, 130)), **_both("Foot", (0, 0, -40))}
    curled = {"Spine": (0, 0, 20), "Spine1": (0, 0, 20), "Spine2": (0, 0, 25), "Neck": (0, 0, 55), "Head": (0, 0, 30)}
    hugging = {**_both("Arm", (10, 0, -70)), **_both("ForeArm", (0, 0, -70))}
    tuck = {
        **_both("UpLeg", (8, 0, -135)),
        **_both("Leg", (0, 0, 140)),
        **_both("Foot", (0, 0, 20)),
        **curled,
        **hugging,
    }
    reach = {**_both("Arm", (10, 0, -80)), **_both("ForeArm", (0, 0, -10)), "Spine": (0, 0, 10), **_spine((0, 0, 10))}
    hands_down = {**_both("UpLeg", (8, 0, -125)), **_both("Leg", (0, 0, 115)), **_both("Foot", (0, 0, -10)), **curled}
    hands_down |= {**_both("Arm", (10, 0, -90)), **_both("ForeArm", (0, 0, -40))}
    keys: list[Key] = [
        (0.0, {"root": (0, 0, 0)}),
        (0.6, {"root": (0, 0, 0)}),
        (1.3, {"root": (0, 0, 40), **squat, **reach, "Neck": (0, 0, 10)}),
        (1.6, {"root": (0, 0, 65), **hands_down}),
        (1.9, {"root": (0, 0, 150), **tuck}),
        (2.25, {"root": (0, 0, 250), **tuck}),
        (2.6, {"root": (0, 0, 335), **squat, **reach, "Neck": (0, 0, 10)}),
        (2.95, {"root": (0, 0, 395), **squat, **reach, "Neck": (0, 0, 10)}),
        (4.0, {"root": (0, 0, 360)}),
        (5.0, {"root": (0, 0, 360)}),
    ]
    return _keyed_design(5.0, keys)


def _kip_up(_: _Variation) -> _Design:
    """From lying on the back: rock onto the shoulders, kick the legs up, spring off the hands, land in a squat."""
    hands = {**_both("Arm", (0, 0, -148)), **_both("ForeArm", (0, 0, -141))}  # palms on the floor by the ears
    curled = {"Spine": (0, 0, 10), "Spine1": (0, 0, 15), "Spine2": (0, 0, 15), "Neck": (0, 0, 30)}
    rocked = {**hands, **curled, **_both("UpLeg", (0, 0, -120)), **_both("Leg", (0, 0, 20))}
    loaded = {**hands, **curled, **_both("UpLeg", (0, 0, -130)), **_both("Leg", (0, 0, 30))}
    kick = {**_both("Arm", (0, 0, -150)), **_both("ForeArm", (0, 0, -120)), **_spine((0, 0, -5))}
    kick |= {**_both("UpLeg", (0, 0, -45)), **_both("Leg", (0, 0, 10))}
    arms_forward = {**_both("Arm", (10, 0, -60)), **_both("ForeArm", (0, 0, -20))}
    tucking = {**arms_forward, **_both("UpLeg", (8, 0, -75)), **_both("Leg", (0, 0, 80))}
    # The landing keeps folding hips and knees so the squat absorbs the fall.
    landing = {**arms_forward, **_both("UpLeg", (8, 0, -90)), **_both("Leg", (0, 0, 100)), **_both("Foot", (0, 0, -15))}
    squat = {**_both("UpLeg", (8, 0, -110)), **_both("Leg", (0, 0, 125)), **_both("Foot", (0, 0, -30))}
    deep = {**squat, **_both("UpLeg", (8, 0, -115)), **_both("Leg", (0, 0, 132)), **_both("Arm", (10, 0, -70))}
    keys: list[Key] = [
        (0.0, {"root": (0, 0, -90)}),
        (0.8, {"root": (0, 0, -90)}),
        (1.4, {"root": (0, 0, -140), **rocked}),
        (1.55, {"root": (0, 0, -145), **loaded}),
        (1.78, {"root": (0, 0, -125), **kick}),
        (2.0, {"root": (0, 0, -45), **tucking}),
        (2.2, {"root": (0, 0, -25), **landing, "Spine1": (0, 0, 10)}),
        (2.5, {"root": (0, 0, -15), **deep, **_both("ForeArm", (0, 0, -20)), "Spine1": (0, 0, 20)}),
        (2.85, {"root": (0, 0, 15), **squat, **_both("Arm", (10, 0, -70)), "Spine1": (0, 0, 10)}),
        (3.7, {"root": (0, 0, 0)}),
        (4.6, {"root": (0, 0, 0)}),
    ]
    return _keyed_design(4.6, keys, takeoff=(1.6, 2.0))


# ----------------------------------------------------------------------------- catalogue

_BUILDERS: dict[str, Callable[[_Variation], _Design]] = {
    "walk": _walk,
    "jog": _jog,
    "turn_in_place": _turn_in_place,
    "squat": _squat,
    "side_step": _side_step,
    "arm_dance": _arm_dance,
    "jump": _jump,
    "spin_jump": _spin_jump,
    "kick": _kick,
    "cartwheel": _cartwheel,
    "forward_roll": _forward_roll,
    "kip_up": _kip_up,
}


def library(num_unseen: int) -> dict[str, str]:
    """Every motion name -> its set ("standard", "extreme" or "unseen"), standard first, then extreme, unseen_00...

    `num_unseen` (>= 0) is how many seeded variants `unseen_00` .. `unseen_{n-1}` to list.
    """
    if num_unseen < 0:
        raise ValueError(f"num_unseen must be >= 0, got {num_unseen}")
    names = {n: "standard" for n in STANDARD} | {n: "extreme" for n in EXTREME}
    return names | {f"{_UNSEEN}{i:02d}": "unseen" for i in range(num_unseen)}


def _unseen(index: int, seed: int) -> tuple[str, _Variation]:
    """The standard motion an unseen variant is built on (cycling through STANDARD) and its random changes."""
    rng = np.random.default_rng([seed, index])
    variation = _Variation(
        speed=float(rng.uniform(0.85, 1.15)),
        amplitude=float(rng.uniform(0.75, 1.2)),
        duration_s=float(rng.uniform(5.0, 9.0)),
        heading_deg=float(rng.uniform(-180.0, 180.0)),
        turn_dps=float(rng.uniform(-20.0, 20.0)),
    )
    return STANDARD[index % len(STANDARD)], variation


def _parse_unseen(name: str) -> int | None:
    digits = name[len(_UNSEEN) :]
    if not name.startswith(_UNSEEN) or not digits.isdigit() or name != f"{_UNSEEN}{int(digits):02d}":
        return None
    return int(digits)


def generate(name: str, seed: int = 0) -> BvhClip:
    """The synthetic clip `name` (a catalogue or `unseen_NN` name): LAFAN1 skeleton, cm, degrees, 30 f/s.

    Root position in cm (Y up, starting at the origin facing +Z), rotations in degrees, frame time 1/30 s;
    clips last 4-10 s. `unseen_NN` is a variant of STANDARD[NN % 6] whose speed (x0.85-1.15), range of
    motion (x0.75-1.2), duration (5-9 s), initial heading and turning rate (+-20 deg/s) are drawn from
    `seed` (>= 0): the same name and seed give identical frames, another seed another clip. The standard
    and extreme motions do not depend on the seed. Raises ValueError for an unknown name or a negative seed.
    """
    if seed < 0:
        raise ValueError(f"seed must be >= 0, got {seed}")
    if name in _BUILDERS:
        return _finish(_BUILDERS[name](_Variation()))
    index = _parse_unseen(name)
    if index is None:
        raise ValueError(f"unknown synthetic motion {name!r}; known: {', '.join(_BUILDERS)}, {_UNSEEN}NN")
    base, variation = _unseen(index, seed)
    return _finish(_BUILDERS[base](variation))
