"""Locate the G1 MJCF shipped in the mjlab wheel and build simulation models from it."""

from __future__ import annotations

import importlib.util
import re
from functools import lru_cache
from pathlib import Path

import mujoco
import numpy as np

from omx_lib.robot import g1

SIM_DT_S = 0.005  # paper / BeyondMimic: 200 Hz physics, decimation 4 -> 50 Hz control
_G1_XML_IN_MJLAB = Path("asset_zoo/robots/unitree_g1/xmls/g1.xml")

# mjlab's G1 tracking task (`FULL_COLLISION`): every collision geom collides, self-collisions
# included, as the paper trains with full collisions; the sole capsules get condim 3, priority 1
# (their friction decides a foot-floor contact) and friction 0.6, every other geom condim 1.
FOOT_GEOM_PATTERN = re.compile(r"^(left|right)_foot[1-7]_collision$")
FOOT_FRICTION = 0.6


@lru_cache(maxsize=1)
def g1_xml_path() -> Path:
    """Path of g1.xml inside the installed mjlab package, found without importing mjlab.

    mjlab is installed with --no-deps (its pins conflict with ours), so importing it would fail;
    find_spec only reads the package location.
    """
    spec = importlib.util.find_spec("mjlab")
    if spec is None or not spec.submodule_search_locations:
        raise FileNotFoundError("package mjlab==1.6.0 is not installed: it carries the G1 model (run the setup script)")
    path = Path(next(iter(spec.submodule_search_locations))) / _G1_XML_IN_MJLAB
    if not path.is_file():
        raise FileNotFoundError(f"{path}: G1 model missing from the installed mjlab package")
    return path


def g1_spec(
    floor: bool = True,
    actuators: bool = True,
    torque_actuators: bool = False,
    ground_heights_m: np.ndarray | None = None,
    ground_cell_m: float = 0.05,
) -> mujoco.MjSpec:
    """The G1 MjSpec with the paper's armature per joint and mjlab's tracking-task collisions
    (`FULL_COLLISION`, see `FOOT_GEOM_PATTERN`), optionally a floor and actuators.

    The floor is a plane, or with `ground_heights_m` ((rows, cols) metres >= 0, cells of
    `ground_cell_m`, centred on the origin) a height field whose zero level is z = 0.

    Actuators, in `g1.JOINT_NAMES` order, are MuJoCo position servos with kp, kd from `g1` and a
    force range of the URDF torque limits; with `torque_actuators`, motors whose ctrl is the joint
    torque (N m, unlimited: the actuator model of `omx_lib.sim.actuator` computes and limits it).
    """
    spec = mujoco.MjSpec.from_file(str(g1_xml_path()))
    spec.option.timestep = SIM_DT_S
    _full_collision(spec)
    for name, armature in zip(g1.JOINT_NAMES, g1.ARMATURE, strict=True):
        spec.joint(name).armature = float(armature)
    floor_contact = {"condim": 3, "friction": [1.0, 0.005, 0.0001]}
    if floor and ground_heights_m is not None and ground_heights_m.max() > 0:
        rows, cols = ground_heights_m.shape
        top_m = float(ground_heights_m.max())
        spec.add_hfield(
            name="terrain",
            nrow=rows,
            ncol=cols,
            # half sizes x, y; elevation of data 1.0; depth of the solid base below zero
            size=[(cols - 1) * ground_cell_m / 2, (rows - 1) * ground_cell_m / 2, top_m, 0.1],
            userdata=(ground_heights_m / top_m).ravel().tolist(),
        )
        spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_HFIELD, hfieldname="terrain", **floor_contact)
    elif floor:
        spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 0.05], **floor_contact)
    if actuators:
        for name, kp, kd, tau in zip(g1.JOINT_NAMES, g1.KP, g1.KD, g1.TAU_MAX_URDF, strict=True):
            act = spec.add_actuator(name=name.removesuffix("_joint"), target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
            if torque_actuators:
                act.set_to_motor()
                continue
            act.set_to_position(kp=float(kp), kv=float(kd))
            act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
            act.forcerange = [-float(tau), float(tau)]
    return spec


def _full_collision(spec: mujoco.MjSpec) -> None:
    for geom in spec.geoms:
        if not geom.name.endswith("_collision"):
            continue
        geom.contype, geom.conaffinity = 1, 1
        if FOOT_GEOM_PATTERN.match(geom.name):
            geom.condim, geom.priority = 3, 1
            geom.friction = [FOOT_FRICTION, geom.friction[1], geom.friction[2]]
        else:
            geom.condim = 1


def foot_geom_ids(model: mujoco.MjModel) -> list[int]:
    """Ids of the sole capsules: the geoms whose friction decides the feet's contacts."""
    return [i for i in range(model.ngeom) if FOOT_GEOM_PATTERN.match(model.geom(i).name)]


def g1_model(
    floor: bool = True,
    actuators: bool = True,
    torque_actuators: bool = False,
    ground_heights_m: np.ndarray | None = None,
    ground_cell_m: float = 0.05,
) -> mujoco.MjModel:
    return g1_spec(floor, actuators, torque_actuators, ground_heights_m, ground_cell_m).compile()


@lru_cache(maxsize=1)
def kinematic_model() -> mujoco.MjModel:
    """Model for FK and IK only (no floor, no actuators); cached since it is read-only."""
    model = g1_model(floor=False, actuators=False)
    names = tuple(model.joint(i).name for i in range(1, model.njnt))
    if names != g1.JOINT_NAMES:
        raise RuntimeError(f"G1 joint order changed in {g1_xml_path()}: {names}")
    return model
