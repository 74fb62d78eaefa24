"""The G1 constants against the paper's tables, and the simulation model built from the spec."""

import math

import mujoco
import numpy as np
import pytest

from omx_lib.robot import g1
from omx_lib.robot.model import g1_model, kinematic_model

W = 2 * math.pi * 10.0


def test_joint_and_body_order_match_the_mjcf():
    model = kinematic_model()
    assert tuple(model.joint(i).name for i in range(1, model.njnt)) == g1.JOINT_NAMES
    assert tuple(model.body(i).name for i in range(1, model.nbody)) == g1.BODY_NAMES
    assert len(g1.JOINT_NAMES) == 29


@pytest.mark.parametrize(
    ("joint", "motor"),
    [
        ("left_hip_pitch_joint", "7520-22.5"),  # the paper's choice, unlike BeyondMimic's 7520-14.3
        ("right_hip_roll_joint", "7520-22.5"),
        ("left_knee_joint", "7520-22.5"),
        ("left_hip_yaw_joint", "7520-14.3"),
        ("waist_yaw_joint", "7520-14.3"),
        ("waist_roll_joint", "5020-16"),
        ("left_ankle_pitch_joint", "5020-16"),
        ("right_shoulder_yaw_joint", "5020-16"),
        ("left_elbow_joint", "5020-16"),
        ("left_wrist_roll_joint", "5020-16"),
        ("left_wrist_pitch_joint", "4010-25"),
        ("right_wrist_yaw_joint", "4010-25"),
    ],
)
def test_joint_to_motor_table(joint, motor):
    assert g1.motor_of(joint).name == motor


def test_motor_table_values():
    m = g1.MOTORS["7520-22.5"]
    assert (m.tau_y1_nm, m.tau_y2_nm, m.v_x1_rad_s, m.v_x2_rad_s) == (111.0, 131.0, 14.5, 22.7)
    assert (m.mu_s_nm, m.v_act_rad_s, m.mu_d_nm_s_rad, m.armature_kg_m2) == (2.4, 0.01, 0.24, 2.510e-02)
    assert g1.MOTORS["5020-16"].armature_kg_m2 == 3.610e-03
    assert g1.MOTORS["7520-14.3"].armature_kg_m2 == 1.018e-02
    assert g1.MOTORS["4010-25"].tau_y2_nm == 8.6


def _j(name):
    return g1.JOINT_NAMES.index(name)


def test_pd_gains_and_action_scale_by_hand():
    # kp = I w^2, kd = 2 I zeta w with w = 2 pi 10 rad/s, zeta = 2.
    hip_pitch = _j("left_hip_pitch_joint")
    assert g1.KP[hip_pitch] == pytest.approx(2.510e-02 * W**2)
    assert g1.KP[hip_pitch] == pytest.approx(99.09, abs=0.01)
    assert g1.KD[hip_pitch] == pytest.approx(2 * 2.510e-02 * 2.0 * W)
    assert g1.KP[_j("left_hip_yaw_joint")] == pytest.approx(40.19, abs=0.01)
    assert g1.KP[_j("left_elbow_joint")] == pytest.approx(14.25, abs=0.01)
    assert g1.KP[_j("left_wrist_pitch_joint")] == pytest.approx(16.78, abs=0.01)
    # Two 5020 motors drive each ankle / waist roll-pitch joint: twice the armature.
    assert g1.ARMATURE[_j("left_ankle_roll_joint")] == pytest.approx(2 * 3.610e-03)
    assert g1.KP[_j("waist_pitch_joint")] == pytest.approx(28.50, abs=0.01)
    # alpha = 0.25 tau_max / kp with the URDF torque limits.
    assert g1.ACTION_SCALE[hip_pitch] == pytest.approx(0.25 * 88.0 / g1.KP[hip_pitch])
    assert g1.ACTION_SCALE[_j("left_knee_joint")] == pytest.approx(0.25 * 139.0 / g1.KP[_j("left_knee_joint")])
    assert g1.ACTION_SCALE[_j("right_wrist_yaw_joint")] == pytest.approx(0.25 * 5.0 / g1.KP[_j("right_wrist_yaw_joint")])


def test_default_pose():
    q0 = g1.DEFAULT_JOINT_POS
    assert q0[_j("left_knee_joint")] == pytest.approx(0.669)
    assert q0[_j("right_hip_pitch_joint")] == pytest.approx(-0.312)
    assert q0[_j("left_shoulder_roll_joint")] == pytest.approx(0.2)
    assert q0[_j("right_shoulder_roll_joint")] == pytest.approx(-0.2)
    assert q0[_j("waist_yaw_joint")] == 0.0


def test_simulation_model_has_floor_actuators_and_armature():
    model = g1_model()
    assert model.opt.timestep == pytest.approx(0.005)
    assert model.nu == 29
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor") >= 0
    for i, name in enumerate(g1.JOINT_NAMES):
        assert model.joint(model.actuator_trnid[i, 0]).name == name
        assert model.actuator_gainprm[i, 0] == pytest.approx(g1.KP[i])
        assert model.actuator_biasprm[i, 2] == pytest.approx(-g1.KD[i])
        assert model.actuator_forcerange[i, 1] == pytest.approx(g1.TAU_MAX_URDF[i])
    assert np.allclose(model.dof_armature[6:], g1.ARMATURE)


def test_robot_dropped_in_default_pose_lands_on_its_feet_under_pd():
    model = g1_model()
    data = mujoco.MjData(model)
    data.qpos[2] = g1.DEFAULT_ROOT_HEIGHT_M
    data.qpos[7:] = g1.DEFAULT_JOINT_POS
    data.ctrl[:] = g1.DEFAULT_JOINT_POS
    for _ in range(60):  # 0.3 s: it lands, but with no policy it would slowly topple after that
        mujoco.mj_step(model, data)
    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")
    feet = {model.body(b).id for b in g1.FOOT_BODIES}
    touching = {int(model.geom_bodyid[c.geom2 if c.geom1 == floor else c.geom1]) for c in data.contact[: data.ncon]}
    assert touching == feet
    assert 0.70 < data.qpos[2] < 0.78
    assert np.abs(data.qpos[7:] - g1.DEFAULT_JOINT_POS).max() < 0.2


def test_collisions_are_mjlabs_full_collision_settings():
    from omx_lib.robot.model import FOOT_GEOM_PATTERN

    model = g1_model()
    collision = [i for i in range(model.ngeom) if model.geom(i).name.endswith("_collision")]
    feet = [i for i in collision if FOOT_GEOM_PATTERN.match(model.geom(i).name)]
    assert len(feet) == 14 and len(collision) > len(feet)
    for i in collision:
        assert model.geom_contype[i] == 1 and model.geom_conaffinity[i] == 1  # self-collisions included
        if i in feet:
            assert (model.geom_condim[i], model.geom_priority[i]) == (3, 1)
            assert model.geom_friction[i, 0] == pytest.approx(0.6)
        else:
            assert (model.geom_condim[i], model.geom_priority[i]) == (1, 0)
