"""Synthetic motion library: curves."""

from __future__ import annotations

import numpy as np

from omx_lib.motion.synthetic.body import _DT, FPS, Key, Track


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
