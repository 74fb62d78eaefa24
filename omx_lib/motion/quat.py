"""Quaternion helpers on numpy arrays, scalar-first (w, x, y, z) as in MuJoCo; batched over leading axes."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import torch


def normalize(q: np.ndarray) -> np.ndarray:
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def conj(q: np.ndarray) -> np.ndarray:
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def _hamilton_table() -> np.ndarray:
    """(16, 4) table T with (a ⊗ b)_k = sum_ij a_i b_j T[4 i + j, k]."""
    t = np.zeros((4, 4, 4))
    w, x, y, z = range(4)
    for i, j, k, sign in [
        (w, w, w, 1), (x, x, w, -1), (y, y, w, -1), (z, z, w, -1),
        (w, x, x, 1), (x, w, x, 1), (y, z, x, 1), (z, y, x, -1),
        (w, y, y, 1), (x, z, y, -1), (y, w, y, 1), (z, x, y, 1),
        (w, z, z, 1), (x, y, z, 1), (y, x, z, -1), (z, w, z, 1),
    ]:  # fmt: skip
        t[i, j, k] = sign
    return t.reshape(16, 4)


_HAMILTON = _hamilton_table()
_HAMILTON_TORCH: dict = {}


def mul(a: np.ndarray | torch.Tensor, b: np.ndarray | torch.Tensor) -> np.ndarray | torch.Tensor:
    """Hamilton product a ⊗ b of numpy arrays or torch tensors (the sim's torch helpers use it too),
    as one outer product and one matrix product: a few large ops rather than dozens of small ones."""
    outer = a[..., :, None] * b[..., None, :]
    flat = outer.reshape(*outer.shape[:-2], 16)
    if isinstance(flat, np.ndarray):
        return flat @ _HAMILTON
    key = (flat.device, flat.dtype)
    if key not in _HAMILTON_TORCH:
        import torch  # only reached with tensors, so torch is already loaded

        _HAMILTON_TORCH[key] = torch.as_tensor(_HAMILTON, dtype=flat.dtype, device=flat.device)
    return flat @ _HAMILTON_TORCH[key]


def rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate vectors v (...,3) by unit quaternions q (...,4)."""
    w = q[..., :1]
    u = q[..., 1:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def from_axis_angle(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    axis = np.asarray(axis, dtype=float)
    angle = np.asarray(angle, dtype=float)
    half = 0.5 * angle[..., None]
    return np.concatenate([np.cos(half), np.sin(half) * axis], axis=-1)


def to_rotvec(q: np.ndarray) -> np.ndarray:
    """Rotation vector (axis * angle, rad) of unit quaternions, taking the short way round."""
    q = np.where(q[..., :1] < 0.0, -q, q)
    v = q[..., 1:]
    s = np.linalg.norm(v, axis=-1, keepdims=True)
    angle = 2.0 * np.arctan2(s, q[..., :1])
    # angle/s -> 2 as s -> 0 (small-angle limit), written so that s = 0 gives no division.
    scale = np.where(s > 1e-12, angle / np.maximum(s, 1e-12), 2.0)
    return v * scale


def from_rotvec(r: np.ndarray) -> np.ndarray:
    angle = np.linalg.norm(r, axis=-1, keepdims=True)
    half = 0.5 * angle
    scale = np.where(angle > 1e-12, np.sin(half) / np.maximum(angle, 1e-12), 0.5)
    return np.concatenate([np.cos(half), r * scale], axis=-1)


def from_matrix(m: np.ndarray) -> np.ndarray:
    """Unit quaternions (w >= 0) from rotation matrices (...,3,3)."""
    m = np.asarray(m, dtype=float)
    flat = m.reshape(-1, 3, 3)
    out = np.empty((flat.shape[0], 4))
    for i, r in enumerate(flat):
        tr = r[0, 0] + r[1, 1] + r[2, 2]
        if tr > 0:
            s = np.sqrt(tr + 1.0) * 2
            out[i] = [0.25 * s, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s]
        elif r[0, 0] > r[1, 1] and r[0, 0] > r[2, 2]:
            s = np.sqrt(1.0 + r[0, 0] - r[1, 1] - r[2, 2]) * 2
            out[i] = [(r[2, 1] - r[1, 2]) / s, 0.25 * s, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s]
        elif r[1, 1] > r[2, 2]:
            s = np.sqrt(1.0 + r[1, 1] - r[0, 0] - r[2, 2]) * 2
            out[i] = [(r[0, 2] - r[2, 0]) / s, (r[0, 1] + r[1, 0]) / s, 0.25 * s, (r[1, 2] + r[2, 1]) / s]
        else:
            s = np.sqrt(1.0 + r[2, 2] - r[0, 0] - r[1, 1]) * 2
            out[i] = [(r[1, 0] - r[0, 1]) / s, (r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, 0.25 * s]
    out = normalize(out)
    out = np.where(out[:, :1] < 0, -out, out)
    return out.reshape((*m.shape[:-2], 4))


def to_matrix(q: np.ndarray) -> np.ndarray:
    w, x, y, z = np.moveaxis(normalize(q), -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
        ],
        axis=-2,
    )


def make_continuous(q: np.ndarray) -> np.ndarray:
    """Flip signs along axis 0 so consecutive quaternions lie in the same hemisphere."""
    q = q.copy()
    for t in range(1, q.shape[0]):
        flip = np.sum(q[t] * q[t - 1], axis=-1) < 0
        q[t][flip] *= -1
    return q


def slerp(a: np.ndarray, b: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Spherical interpolation from a to b at fractions u (broadcast over the last axis of a, b)."""
    u = np.asarray(u, dtype=float)[..., None]
    d = np.sum(a * b, axis=-1, keepdims=True)
    b = np.where(d < 0, -b, b)
    d = np.abs(d)
    theta = np.arccos(np.clip(d, -1.0, 1.0))
    sin_t = np.sin(theta)
    small = sin_t < 1e-8
    wa = np.where(small, 1.0 - u, np.sin((1.0 - u) * theta) / np.where(small, 1.0, sin_t))
    wb = np.where(small, u, np.sin(u * theta) / np.where(small, 1.0, sin_t))
    return normalize(wa * a + wb * b)


def angular_velocity_w(q: np.ndarray, dt_s: float) -> np.ndarray:
    """World-frame angular velocity (rad/s) of a quaternion trajectory q (T,...,4), central differences."""
    t = q.shape[0]
    out = np.zeros((*q.shape[:-1], 3))
    if t < 2:
        return out
    fwd = to_rotvec(mul(q[1:], conj(q[:-1]))) / dt_s
    out[0] = fwd[0]
    out[-1] = fwd[-1]
    if t > 2:
        out[1:-1] = to_rotvec(mul(q[2:], conj(q[:-2]))) / (2.0 * dt_s)
    return out
