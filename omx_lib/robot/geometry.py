"""Where the G1's collision geometry is: the lowest point of capsules and spheres, per frame."""

from __future__ import annotations

import mujoco
import numpy as np

from omx_lib.robot.model import kinematic_model


def _capsule_lowest_z(model: mujoco.MjModel, geom_ids: np.ndarray, center_z: np.ndarray, axis_z: np.ndarray) -> np.ndarray:
    """Lowest z of capsule/sphere geoms whose centres sit at `center_z` with their axes' world z
    component `axis_z` (a sphere has no half length)."""
    half_len = np.where(model.geom_type[geom_ids] == mujoco.mjtGeom.mjGEOM_CAPSULE, model.geom_size[geom_ids, 1], 0.0)
    return center_z - np.abs(axis_z) * half_len - model.geom_size[geom_ids, 0]


def geom_lowest_z(model: mujoco.MjModel, data: mujoco.MjData, geom_ids: np.ndarray) -> np.ndarray:
    """Lowest world z (m) of capsule/sphere geoms after mj_kinematics."""
    axis_z = data.geom_xmat[geom_ids].reshape(-1, 3, 3)[:, 2, 2]
    return _capsule_lowest_z(model, geom_ids, data.geom_xpos[geom_ids, 2], axis_z)


def lowest_point_below_origin_m(body: str, rot_w: np.ndarray) -> np.ndarray:
    """(T,) height (m, negative below) of a body's lowest collision point relative to the body's
    origin, for the body at (T, 3, 3) world orientations `rot_w`: where the origin must sit for
    that point to touch z = 0 is minus this."""
    model = kinematic_model()
    ids = np.array([i for i in np.flatnonzero(model.geom_group == 3) if model.geom_bodyid[i] == model.body(body).id])
    axes = np.empty((len(ids), 3))
    for row, i in enumerate(ids):
        mat = np.empty(9)
        mujoco.mju_quat2Mat(mat, model.geom_quat[i])
        axes[row] = mat.reshape(3, 3)[:, 2]
    up = rot_w[:, 2, :]  # world z in the body frame
    lowest = _capsule_lowest_z(model, ids, up @ model.geom_pos[ids].T, up @ axes.T)
    return lowest.min(axis=1)


def collision_bodies() -> tuple[str, ...]:
    """The bodies that own collision geoms, in model order."""
    model = kinematic_model()
    owners = sorted({int(model.geom_bodyid[i]) for i in np.flatnonzero(model.geom_group == 3)})
    return tuple(model.body(b).name for b in owners)


def lowest_point_per_body(qpos: np.ndarray, bodies: tuple[str, ...], skip: tuple[str, ...] = ()) -> np.ndarray:
    """(T, K) lowest z (m) of the collision geoms of each named body, for (T, nq) configurations:
    the point that touches the floor first, wherever it sits on the body (a hand's capsule reaches
    ~11 cm beyond the wrist link's origin). Geoms whose name contains one of `skip` are left out."""
    model = kinematic_model()
    data = mujoco.MjData(model)
    collision = [i for i in np.flatnonzero(model.geom_group == 3) if not any(s in model.geom(i).name for s in skip)]
    per_body = [[i for i in collision if model.geom_bodyid[i] == model.body(b).id] for b in bodies]
    ids = np.array([i for geoms in per_body for i in geoms])
    starts = np.cumsum([0] + [len(geoms) for geoms in per_body[:-1]])
    out = np.empty((qpos.shape[0], len(bodies)))
    for t in range(qpos.shape[0]):
        data.qpos[:] = qpos[t]
        mujoco.mj_kinematics(model, data)
        out[t] = np.minimum.reduceat(geom_lowest_z(model, data, ids), starts)
    return out
