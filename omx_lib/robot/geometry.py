"""Where the G1's collision geometry is: the lowest point of capsules and spheres, per frame."""

from __future__ import annotations

import mujoco
import numpy as np

from omx_lib.robot.model import kinematic_model


def geom_lowest_z(model: mujoco.MjModel, data: mujoco.MjData, geom_ids: np.ndarray) -> np.ndarray:
    """Lowest world z (m) of capsule/sphere geoms after mj_kinematics."""
    half_len = np.where(model.geom_type[geom_ids] == mujoco.mjtGeom.mjGEOM_CAPSULE, model.geom_size[geom_ids, 1], 0.0)
    axis_z = data.geom_xmat[geom_ids].reshape(-1, 3, 3)[:, 2, 2]
    return data.geom_xpos[geom_ids, 2] - np.abs(axis_z) * half_len - model.geom_size[geom_ids, 0]


def lowest_point_per_body(qpos: np.ndarray, bodies: tuple[str, ...], skip: tuple[str, ...] = ()) -> np.ndarray:
    """(T, K) lowest z (m) of the collision geoms of each named body, for (T, nq) configurations:
    the point that touches the floor first, wherever it sits on the body (a hand's capsule reaches
    ~11 cm beyond the wrist link's origin). Geoms whose name contains one of `skip` are left out."""
    model = kinematic_model()
    data = mujoco.MjData(model)
    collision = np.array([i for i in np.flatnonzero(model.geom_group == 3) if not any(s in model.geom(i).name for s in skip)])
    per_body = [collision[model.geom_bodyid[collision] == model.body(b).id] for b in bodies]
    ids = np.concatenate(per_body)
    owner = np.concatenate([np.full(g.size, k) for k, g in enumerate(per_body)])
    out = np.empty((qpos.shape[0], len(bodies)))
    for t in range(qpos.shape[0]):
        data.qpos[:] = qpos[t]
        mujoco.mj_kinematics(model, data)
        z = geom_lowest_z(model, data, ids)
        out[t] = [z[owner == k].min() for k in range(len(bodies))]
    return out
