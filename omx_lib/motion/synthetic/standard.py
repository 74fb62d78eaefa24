"""Synthetic motion library: standard set."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from omx_lib.motion.synthetic.body import _DT, _STAND_M, Track
from omx_lib.motion.synthetic.curves import _activity, _keyed, _ramp, _times
from omx_lib.motion.synthetic.design import _Design
from omx_lib.motion.synthetic.locomotion import _JOG, _SIDE, _TURN, _WALK, _foot_driven, _locomotion, _standing_feet, _turned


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
