"""Synthetic motion library: rotations."""

from __future__ import annotations

import numpy as np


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
