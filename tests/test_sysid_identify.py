"""Residual -> effect attribution on generated hoisted logs with effects the nominal model lacks."""

from __future__ import annotations

import pytest

from omx_lib.sim.actuator import ActuatorParams
from omx_lib.sysid.benchlog import BenchConfig, generate_bench_log
from omx_lib.sysid.identify import identify
from omx_lib.sysid.plant import JOINT_GROUPS, Effects

P = ActuatorParams.g1_nominal()
BENCH = BenchConfig(duration_s=6.0, f1_hz=6.0, amplitude_rad=0.5)
LEG = list(JOINT_GROUPS["left_leg"])
KNEE = "left_knee_joint"

# effect injected alone -> (its name in the library, the joint it sits on, true parameters)
SINGLE = {
    "torque_gain": (Effects(torque_gain={KNEE: 0.2}), KNEE, {"g": 0.2}),
    "friction": (Effects(coulomb_nm={KNEE: 2.0}, viscous_nm_s_rad={KNEE: 0.3}), KNEE, {"Fc_nm": 2.0, "Fv_nm_s_rad": 0.3}),
    "delay": (Effects(delay_samples=4), None, {"d_samples": 4.0}),
    "encoder_bias": (Effects(encoder_bias_rad={KNEE: 0.03}), KNEE, {"b_rad": 0.03}),
    "backlash": (Effects(backlash_rad={KNEE: 0.04}), KNEE, {"b_rad": 0.04}),
    "torque_ceiling": (Effects(torque_ceiling_scale={KNEE: 0.9}), KNEE, {"s": 0.9}),
    # +50 % of the knee's reflected rotor inertia: seen in the dynamics residual only.
    "armature": (Effects(armature_kg_m2={KNEE: 0.0125}), KNEE, {"dI_kg_m2": 0.0125}),
}


@pytest.mark.parametrize("effect", list(SINGLE))
def test_each_library_effect_alone_is_ranked_first_accepted_and_recovered(effect):
    effects, joint, truth = SINGLE[effect]
    res = identify(generate_bench_log(BENCH, effects), LEG, P)
    assert res.ranking[0][0][:2] == (effect, joint)
    assert [(f.effect, f.joint) for f in res.accepted] == [(effect, joint)]
    fit = res.accepted[0]
    for name, value in truth.items():
        assert fit.params[name] == pytest.approx(value, rel=0.10), name
    assert fit.heldout_rmse_after <= 0.3 * fit.heldout_rmse_before  # held-out RMSE falls by >= 70 %
    assert fit.drop_ci95[0] > 0 and fit.bic_after < fit.bic_before


def test_two_effects_together_are_both_found():
    effects = Effects(torque_gain={KNEE: 0.2}, delay_samples=4)
    res = identify(generate_bench_log(BENCH, effects), LEG, P)
    found = {(f.effect, f.joint): f.params for f in res.accepted}
    assert set(found) == {("delay", None), ("torque_gain", KNEE)}
    assert found[("delay", None)]["d_samples"] == 4.0
    assert found[("torque_gain", KNEE)]["g"] == pytest.approx(0.2, rel=0.10)


def test_negative_control_accepts_nothing():
    res = identify(generate_bench_log(BENCH, Effects()), LEG, P)
    assert res.accepted == []
    assert all(u["rmse_over_noise_floor"] < 1.5 for u in res.unexplained["actuator"].values())
    # The dynamics residual's floor is propagated through the smoothing (measured: 0.75-1.7 floors).
    assert all(u["rmse_over_noise_floor"] < 2.0 for u in res.unexplained["dynamics"].values())


def test_an_effect_outside_the_library_is_reported_as_unexplained_structure():
    """A position-dependent spring is no library effect: nothing may claim it, and the residual
    that remains is many noise floors large, correlated with q and far from white."""
    res = identify(generate_bench_log(BENCH, Effects(spring_nm_rad={KNEE: 20.0})), LEG, P)
    assert res.accepted == []  # in particular no large gain or bias is claimed
    knee = res.unexplained["actuator"][KNEE]
    assert knee["rmse_over_noise_floor"] > 5 and knee["corr_q"] > 0.9 and knee["lag1_autocorr"] > 0.9


def test_identified_effects_fold_into_the_simulated_actuator():
    import torch

    from omx_lib.robot import g1
    from omx_lib.sim.actuator import ActuatorModel, identified_params
    from omx_lib.sim.config import EnvConfig
    from omx_lib.sim.env import make_backend

    records = [
        {
            "control_rate_hz": 500.0,
            "accepted_effects": [
                {"effect": "torque_gain", "joint": KNEE, "params": {"g": 0.2}},
                {"effect": "friction", "joint": KNEE, "params": {"Fc_nm": 1.0, "Fv_nm_s_rad": 0.5}},
                {"effect": "delay", "joint": None, "params": {"d_samples": 3.0}},
                {"effect": "armature", "joint": KNEE, "params": {"dI_kg_m2": 0.02}},
            ],
        }
    ]
    params, delay_ms = identified_params(records)
    nominal = ActuatorParams.g1_nominal()
    k = g1.JOINT_NAMES.index(KNEE)
    assert delay_ms == pytest.approx(6.0)
    assert params.mu_s_nm[k] == pytest.approx(nominal.mu_s_nm[k] + 1.0)
    assert params.mu_d_nm_s_rad[k] == pytest.approx(nominal.mu_d_nm_s_rad[k] + 0.5)
    model = ActuatorModel(params, num_envs=1, dt_s=0.005)
    target = torch.zeros(1, 29)
    target[0, k] = 0.1
    tau = model(target, torch.zeros(1, 29), torch.zeros(1, 29))
    assert float(tau[0, k]) == pytest.approx(1.2 * g1.KP[k] * 0.1, rel=1e-5)  # the gain error, at rest (no friction)
    # The armature error reaches the physics model the env steps.
    backend = make_backend(EnvConfig(num_envs=1, actuator_model=True), ActuatorModel(params, 1, 0.005))
    assert backend.model.dof_armature[6 + k] == pytest.approx(g1.ARMATURE[k] + 0.02)
    others = [i for i in range(29) if i != k]
    assert backend.model.dof_armature[6:][others] == pytest.approx(g1.ARMATURE[others])
