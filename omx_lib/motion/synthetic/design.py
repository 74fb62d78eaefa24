"""Synthetic motion library: > clip."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from omx_lib.motion import quat
from omx_lib.motion.bvh import BvhClip, forward_kinematics
from omx_lib.motion.synthetic.body import _CM_PER_M, _CONTACT_R_M, _DT, _G, _MASS, _NAMES, _SKELETON, Track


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
