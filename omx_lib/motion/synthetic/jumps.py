"""Synthetic motion library: extreme set: jumps and kicks."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from omx_lib.motion.synthetic.body import _ANKLE_R_M, _BALL_M, _DT, _G, _STAND_M, Key, Track
from omx_lib.motion.synthetic.curves import _both, _bump, _hermite, _keyed, _minjerk, _pose_track, _times
from omx_lib.motion.synthetic.design import _Design, _runs
from omx_lib.motion.synthetic.locomotion import _Foot, _foot_driven, _on_pivot, _standing_feet
from omx_lib.motion.synthetic.rotations import _apply, _foot_rot, _ry
from omx_lib.motion.synthetic.standard import _Variation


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
