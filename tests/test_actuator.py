"""Actuator envelope and friction at hand-computed points, for every motor and all four quadrants."""

import itertools
import math
from dataclasses import replace

import pytest
import torch

from omx_lib.robot import g1
from omx_lib.sim.actuator import ActuatorParams, friction_torque_nm, joint_torque_nm, torque_limit_nm

# One single-motor joint per motor type, and one two-motor linkage joint (5020 x 2).
JOINT_OF_MOTOR = {
    "5020-16": "left_elbow_joint",
    "7520-14.3": "left_hip_yaw_joint",
    "7520-22.5": "left_knee_joint",
    "4010-25": "left_wrist_pitch_joint",
}
P = ActuatorParams.g1_nominal()


def _limit(joint: str, qdot: float, tau_c: float) -> float:
    j = g1.JOINT_NAMES.index(joint)
    full = torch.zeros(29)
    qd = full.clone()
    qd[j] = qdot
    tc = full.clone()
    tc[j] = tau_c
    return float(torque_limit_nm(qd, tc, P)[j])


@pytest.mark.parametrize("motor", list(JOINT_OF_MOTOR))
@pytest.mark.parametrize(("qdot_sign", "tau_sign"), [(1, 1), (-1, -1), (1, -1), (-1, 1)])
def test_envelope_in_every_quadrant(motor, qdot_sign, tau_sign):
    m = g1.MOTORS[motor]
    joint = JOINT_OF_MOTOR[motor]
    motoring = qdot_sign * tau_sign > 0
    y = m.tau_y1_nm if motoring else m.tau_y2_nm
    x1, x2 = m.v_x1_rad_s, m.v_x2_rad_s
    mid = 0.5 * (x1 + x2)
    cases = [
        (0.5 * x1, y),  # flat part
        (x1, y),  # at the knee
        (mid, y * (x2 - mid) / (x2 - x1)),  # between X1 and X2: half the ceiling
        (x1 + 0.25 * (x2 - x1), 0.75 * y),
        (x2, 0.0),  # at X2
        (1.5 * x2, 0.0),  # beyond X2
    ]
    for speed, expected in cases:
        got = _limit(joint, qdot_sign * speed, tau_sign * 10.0)
        assert got == pytest.approx(expected, abs=1e-4), (motor, speed, got, expected)


@pytest.mark.parametrize("motor", list(JOINT_OF_MOTOR))
def test_braking_ceiling_at_rest(motor):
    m = g1.MOTORS[motor]
    assert _limit(JOINT_OF_MOTOR[motor], 0.0, 5.0) == pytest.approx(m.tau_y2_nm)
    assert _limit(JOINT_OF_MOTOR[motor], 0.0, -5.0) == pytest.approx(m.tau_y2_nm)


def test_linkage_joints_see_two_motors():
    m = g1.MOTORS["5020-16"]
    assert _limit("left_ankle_pitch_joint", 1.0, 1.0) == pytest.approx(2 * m.tau_y1_nm)
    assert _limit("waist_roll_joint", 1.0, -1.0) == pytest.approx(2 * m.tau_y2_nm)
    assert _limit("waist_roll_joint", m.v_x2_rad_s, 1.0) == pytest.approx(0.0, abs=1e-4)


@pytest.mark.parametrize("motor", list(JOINT_OF_MOTOR))
def test_friction_values(motor):
    m = g1.MOTORS[motor]
    j = g1.JOINT_NAMES.index(JOINT_OF_MOTOR[motor])
    for qdot in (-3.0, -0.01, 0.0, 0.005, 2.0):
        qd = torch.zeros(29)
        qd[j] = qdot
        expected = m.mu_s_nm * math.tanh(qdot / m.v_act_rad_s) + m.mu_d_nm_s_rad * qdot
        assert float(friction_torque_nm(qd, P)[j]) == pytest.approx(expected, abs=1e-5)


def test_joint_torque_clips_then_subtracts_friction():
    kp = torch.tensor(g1.KP, dtype=torch.float32)
    kd = torch.tensor(g1.KD, dtype=torch.float32)
    j = g1.JOINT_NAMES.index("left_knee_joint")
    m = g1.MOTORS["7520-22.5"]
    q = torch.zeros(29)
    qdot = torch.zeros(29)
    qdot[j] = 16.0  # between X1 = 14.5 and X2 = 22.7
    target = torch.zeros(29)
    target[j] = 3.0  # a huge PD demand in the direction of motion: motoring, clipped
    tau = joint_torque_nm(target, q, qdot, kp, kd, P)
    ceiling = m.tau_y1_nm * (m.v_x2_rad_s - 16.0) / (m.v_x2_rad_s - m.v_x1_rad_s)
    friction = m.mu_s_nm * math.tanh(16.0 / m.v_act_rad_s) + m.mu_d_nm_s_rad * 16.0
    assert float(tau[j]) == pytest.approx(ceiling - friction, rel=1e-5)
    # Inside the envelope the PD torque passes unchanged (minus friction): a small error at rest.
    target[j] = 0.01
    qdot[j] = 0.0
    tau = joint_torque_nm(target, q, qdot, kp, kd, P)
    assert float(tau[j]) == pytest.approx(float(kp[j]) * 0.01, rel=1e-5)


def test_knee_negative_power_penalty_on_constructed_torques():
    from omx_lib.sim.mdp import negative_power_penalty

    torque = torch.tensor([[-100.0, 100.0], [-50.0, -300.0], [0.0, 0.0]])
    qdot = torch.tensor([[2.0, 2.0], [2.0, 3.0], [5.0, 5.0]])
    # Row 0: knee 0 brakes at 200 W (50 W beyond the deadband), knee 1 motors. Row 1: 100 W (inside
    # the deadband) and 900 W (750 beyond). Row 2: no torque.
    expected = torch.tensor([(50 / 500) ** 2, (750 / 500) ** 2, 0.0])
    assert torch.allclose(negative_power_penalty(torque, qdot, 150.0, 500.0), expected)


def test_friction_cap_stops_the_armature_without_reversing_it():
    """A wrist (4010 motor, the lightest armature) coasting on its friction alone, integrated with
    explicit 5 ms steps: the raw tanh friction flips the velocity's sign every step (chatter); the
    capped friction brings it to rest."""
    from omx_lib.sim.actuator import stop_cap_nm

    j = g1.JOINT_NAMES.index("left_wrist_pitch_joint")
    armature, dt = float(g1.ARMATURE[j]), 0.005

    def coast(capped: bool) -> list[float]:
        qdot, out = torch.zeros(29), []
        qdot[j] = 0.05
        for _ in range(20):
            tau = friction_torque_nm(qdot, P)
            if capped:
                cap = stop_cap_nm(qdot, torch.tensor(g1.ARMATURE, dtype=torch.float32), dt)
                tau = torch.clamp(tau, -cap, cap)
            qdot = qdot - dt * tau / armature
            out.append(float(qdot[j]))
        return out

    raw, capped = coast(False), coast(True)
    flips = sum(a * b < 0 for a, b in itertools.pairwise(raw))
    assert flips >= 15  # chatter
    assert all(v >= 0 for v in capped) and abs(capped[-1]) < 1e-6


def test_actuator_model_counts_envelope_clipping():
    from omx_lib.sim.actuator import ActuatorModel

    model = ActuatorModel(P, num_envs=2, dt_s=0.005)
    q = torch.zeros(2, 29)
    target = torch.zeros(2, 29)
    knee = g1.JOINT_NAMES.index("left_knee_joint")
    target[1, knee] = 3.0  # asks kp * 3 rad, far beyond the knee motor's ceiling
    assert g1.KP[knee] * 3.0 > 2 * g1.motor_of("left_knee_joint").tau_y2_nm
    tau = model(target, q, torch.zeros(2, 29))
    assert tau[1, knee] == pytest.approx(g1.motor_of("left_knee_joint").tau_y2_nm)  # at rest: the braking ceiling Y2
    assert model.clipped_substeps.tolist() == [0.0, 1.0] and model.substeps == 1


@pytest.mark.parametrize("identified", [False, True])
def test_warp_kernel_agrees_with_the_torch_model(identified):
    """The Warp kernel the Warp backend runs inside its graph against the torch reference, on
    Warp's CPU device: every quadrant, the taper, speeds near rest (friction capped), delayed
    targets; with `identified`, a torque gain and a position-dependent torque as well."""
    import warp as wp

    from omx_lib.sim.actuator import ActuatorModel, PositionTorque
    from omx_lib.sim.actuator_warp import WarpActuator

    gen = torch.Generator().manual_seed(0)
    n = 256
    p = P
    if identified:
        harmonics = torch.tensor([8.0, 12.0])
        sin_nm, cos_nm = torch.randn(29, 2, generator=gen), torch.randn(29, 2, generator=gen)
        q0 = torch.tensor(g1.DEFAULT_JOINT_POS, dtype=torch.float32)
        position = PositionTorque(harmonics, sin_nm, cos_nm, torch.randn(29, generator=gen), q0)
        p = replace(P, torque_gain=1 + 0.1 * torch.randn(29, generator=gen), position_torque=position)
    qpos = torch.randn(n, 36, generator=gen)
    speed = torch.where(torch.rand(n, 29, generator=gen) < 0.3, 1e-3, 40.0)  # a third near rest
    qvel = torch.cat([torch.randn(n, 6, generator=gen), speed * (2 * torch.rand(n, 29, generator=gen) - 1)], dim=1)
    # Half the worlds ask for small corrections at low speed (nothing clipped), half for up to 1 rad.
    calm = torch.rand(n, 1, generator=gen) < 0.5
    qvel[:, 6:] = torch.where(calm, 0.01 * qvel[:, 6:], qvel[:, 6:])
    offset = torch.where(calm, 0.01, 1.0)
    target_new = qpos[:, 7:] + offset * (2 * torch.rand(n, 29, generator=gen) - 1)
    target_old = qpos[:, 7:] + offset * (2 * torch.rand(n, 29, generator=gen) - 1)
    delay = torch.randint(0, 3, (n,), generator=gen, dtype=torch.int32)
    reference, kernel = ActuatorModel(p, n, 0.005), ActuatorModel(p, n, 0.005)
    wp.init()
    with wp.ScopedDevice("cpu"):
        actuator = WarpActuator(kernel, n, "cpu")
        ctrl = torch.zeros(n, 29)
        arrays = [wp.from_torch(x) for x in (target_new, target_old, delay, qpos, qvel, ctrl)]
        for substep in range(3):
            actuator.launch(*arrays[:3], substep, *arrays[3:])
            want = reference(torch.where(delay[:, None] > substep, target_old, target_new), qpos[:, 7:], qvel[:, 6:])
            assert torch.allclose(ctrl, want, rtol=1e-5, atol=1e-4), float((ctrl - want).abs().max())
    assert 0 < reference.clipped_substeps.sum() < 3 * n  # some worlds clipped, not all
    assert torch.equal(kernel.clipped_substeps, reference.clipped_substeps)
