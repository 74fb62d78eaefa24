"""Synthetic motion library: driven motions."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from omx_lib.motion.synthetic.body import _ANKLE_R_M, _BALL_M, _DT, _G, _HEEL_M, _HIP_M, _SHIN_M, _STAND_M, _THIGH_M, FPS, Track
from omx_lib.motion.synthetic.curves import _bump, _hermite, _minjerk, _ramp
from omx_lib.motion.synthetic.design import _Design
from omx_lib.motion.synthetic.rotations import _apply, _foot_rot, _frame, _matrix_to_zyx, _rx, _ry, _soft_clip, _unit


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


_WALK = _Gait(
    period_s=1.0,
    duty=0.60,
    half_width_m=0.09,
    foot_ahead_m=0.0,
    lift_m=0.06,
    strike_deg=-12.0,
    toe_off_deg=28.0,
    toe_out_deg=6.0,
    pelvis_m=0.915,
    bob_m=0.02,
    sway_m=0.025,
    lean_deg=3.0,
    pelvis_yaw_deg=5.0,
    arm_swing_deg=22.0,
    elbow_deg=15.0,
)
_JOG = _Gait(
    period_s=0.66,
    duty=0.38,
    half_width_m=0.08,
    foot_ahead_m=-0.11,
    lift_m=0.13,
    strike_deg=-6.0,
    toe_off_deg=26.0,
    toe_out_deg=5.0,
    pelvis_m=0.93,
    bob_m=0.0,
    sway_m=0.015,
    lean_deg=8.0,
    pelvis_yaw_deg=8.0,
    arm_swing_deg=35.0,
    elbow_deg=85.0,
)
_TURN = _Gait(
    period_s=0.80,
    duty=0.62,
    half_width_m=0.10,
    foot_ahead_m=0.0,
    lift_m=0.05,
    strike_deg=0.0,
    toe_off_deg=15.0,
    toe_out_deg=4.0,
    pelvis_m=0.93,
    bob_m=0.01,
    sway_m=0.02,
    lean_deg=2.0,
    pelvis_yaw_deg=0.0,
    arm_swing_deg=5.0,
    elbow_deg=15.0,
)
_SIDE = _Gait(
    period_s=0.90,
    duty=0.65,
    half_width_m=0.15,
    foot_ahead_m=0.0,
    lift_m=0.06,
    strike_deg=0.0,
    toe_off_deg=10.0,
    toe_out_deg=8.0,
    pelvis_m=0.89,
    bob_m=0.01,
    sway_m=0.0,
    lean_deg=8.0,
    pelvis_yaw_deg=0.0,
    arm_swing_deg=5.0,
    elbow_deg=30.0,
)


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
