"""Residual -> effect attribution on generated hoisted logs with effects the nominal model lacks."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from omx_lib.robot import g1
from omx_lib.sim.actuator import ActuatorParams
from omx_lib.sysid.benchlog import BenchConfig, generate_bench_log
from omx_lib.sysid.identify import REJECTION_TESTS, SEAM_ROWS, identify, implausible, judge, linear_candidate, propose
from omx_lib.sysid.plant import JOINT_GROUPS, Effects
from omx_lib.sysid.replay import replay_fixed_base
from omx_lib.sysid.sparse import position_lookup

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


def test_gains_raised_during_the_log_are_no_effect_to_find():
    """The robot's gains go to 1.2x at 2 s of 6 (a /joint_gains change, no effect injected): modelled
    with the gains of each sample, nothing is accepted; modelled with the first gains throughout, the
    change looks like a torque gain."""
    log = generate_bench_log(replace(BENCH, gain_change_s=2.0, gain_change_scale=1.2), Effects())
    assert identify(log, LEG, P).accepted == []
    first_only = replace(log, gain_change_t_s=np.zeros(0), gain_change_kp=np.zeros((0, 29)), gain_change_kd=np.zeros((0, 29)))
    assert "torque_gain" in {f.effect for f in identify(first_only, LEG, P).accepted}  # measured: g 0.13-0.18 on five joints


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


ALL = BenchConfig(group="all", duration_s=6.0, f1_hz=6.0, amplitude_rad=0.3)
FOUR = {  # (effect, joint) -> true parameters, on four joints of a 29-joint log
    ("torque_gain", "left_knee_joint"): {"g": 0.2},
    ("friction", "right_hip_pitch_joint"): {"Fc_nm": 2.0, "Fv_nm_s_rad": 0.3},
    ("encoder_bias", "left_shoulder_roll_joint"): {"b_rad": 0.03},
    ("backlash", "right_elbow_joint"): {"b_rad": 0.04},
}


@pytest.fixture(scope="module")
def four_effects_log():
    effects = Effects(
        torque_gain={"left_knee_joint": 0.2},
        coulomb_nm={"right_hip_pitch_joint": 2.0},
        viscous_nm_s_rad={"right_hip_pitch_joint": 0.3},
        encoder_bias_rad={"left_shoulder_roll_joint": 0.03},
        backlash_rad={"right_elbow_joint": 0.04},
    )
    return generate_bench_log(ALL, effects)


def test_29_joints_with_four_effects_all_found_by_the_loop_without_a_cap(four_effects_log):
    res = identify(four_effects_log, list(g1.JOINT_NAMES), P)
    found = {(f.effect, f.joint): f for f in res.accepted}
    assert set(found) == set(FOUR) and not res.cap_hit
    assert len(res.ranking) <= 4  # effects on different joints are accepted in the same round
    for key, truth in FOUR.items():
        for name, value in truth.items():
            assert found[key].params[name] == pytest.approx(value, rel=0.10), (key, name)
    for f in res.accepted:  # the reported values and intervals come from the same (final) refit
        for name, value in f.params.items():
            lo, hi = f.ci95[name]
            assert lo <= value <= hi, (f.effect, f.joint, name)
    assert all(f.why_rejected and f.rejected_by in REJECTION_TESTS for f in res.rejected)


def test_the_effect_cap_is_a_safety_limit_reported_when_hit(four_effects_log):
    res = identify(four_effects_log, list(g1.JOINT_NAMES), P, max_effects=2)
    assert len(res.accepted) == 2 and res.cap_hit


def test_29_joint_null_log_accepts_nothing():
    res = identify(generate_bench_log(ALL, Effects()), list(g1.JOINT_NAMES), P)
    assert res.accepted == [] and not res.cap_hit and len(res.ranking) == 1


def test_a_degenerate_fit_is_rejected_even_when_it_explains_the_held_out_residual():
    """Two almost collinear features: their sum is well determined (the held-out drop is real), the
    two coefficients are not, and no value of them may be reported as identified. The same effect
    with one term truly ~0 beside a well-determined one is no degenerate fit."""
    rng = np.random.default_rng(0)
    n = 4000
    x = np.sin(np.linspace(0, 60, n))
    train = np.arange(n) < 0.7 * n
    r = (x + 0.05 * rng.standard_normal(n))[:, None]

    def judged(second: np.ndarray):
        c = linear_candidate("friction", 0, ("Fc_nm", "Fv_nm_s_rad"), np.stack([x, second], -1), 0, r.shape)
        theta, pred = c.fit(r, train)
        return judge(c, theta, pred, r, train, ~train, rng, P, [KNEE], min_relative_drop=0.01, max_relative_ci_width=1.0)

    fit = judged(x + 1e-4 * rng.standard_normal(n))
    assert fit.heldout_rmse_after < 0.2 * fit.heldout_rmse_before and fit.drop_ci95[0] > 0
    assert not fit.accepted and fit.why_rejected.startswith("degenerate")
    fit = judged(np.cos(np.linspace(0, 60, n)))
    assert fit.accepted and abs(fit.params["Fv_nm_s_rad"]) < 0.01


@pytest.mark.parametrize(
    ("effect", "values", "why"),
    [
        ("torque_gain", {"g": -1.2}, "outside (0, 2)"),
        ("friction", {"Fc_nm": -50.0, "Fv_nm_s_rad": 0.0}, "negative friction"),
        ("friction", {"Fc_nm": 0.0, "Fv_nm_s_rad": -50.0}, "negative friction"),
        ("armature", {"dI_kg_m2": -1.0}, "not positive"),
        ("encoder_bias", {"b_rad": 0.5}, "beyond"),
        ("backlash", {"b_rad": 0.1995}, "end of its search range"),
        ("delay", {"d_samples": 20.0}, "end of its search range"),
    ],
)
def test_physically_implausible_values_are_named(effect, values, why):
    knee = g1.JOINT_NAMES.index(KNEE)
    assert why in implausible(effect, knee, values, P)
    assert implausible("torque_gain", knee, {"g": 0.2}, P) == ""
    assert implausible("friction", knee, {"Fc_nm": 1.0, "Fv_nm_s_rad": -0.01}, P) == ""  # less than nominal, still >= 0


def test_cogging_is_proposed_as_sin_n_q_and_no_library_effect_soaks_it_up():
    """Cogging is no library effect: the loop must accept nothing for it (a torque gain would take
    part of it on the knee), and the sparse regression names sin(n q) with the right n and amplitude."""
    cogging = {KNEE: (2.0, 8.0), "left_hip_pitch_joint": (1.0, 12.0)}
    effects = Effects(cogging_nm={j: a for j, (a, _) in cogging.items()}, cogging_periods={j: n for j, (_, n) in cogging.items()})
    res = identify(generate_bench_log(BENCH, effects), LEG, P)
    assert res.accepted == []
    assert any(f.rejected_by == "out-of-library" and f.joint == KNEE for f in res.rejected)
    proposals = {p.joint: p for p in propose(res, P)}
    assert set(proposals) == set(cogging)
    for joint, (amplitude, n) in cogging.items():
        p = proposals[joint]
        assert p.groups == [f"sin/cos({n:.0f} q)"]
        a, b = p.fit.params[f"sin({n:.0f} q)"], p.fit.params[f"cos({n:.0f} q)"]
        assert np.hypot(a, b) == pytest.approx(amplitude, rel=0.10)
        assert p.formula.startswith(f"{np.hypot(a, b):.3g} sin({n:.0f} q")
        assert p.fit.heldout_rmse_after < 0.3 * p.fit.heldout_rmse_before
    # Adopted by choice (posttrain.actuator: identified_with_proposed), the simulated actuator applies it.
    import torch

    from omx_lib.sim.actuator import ActuatorModel, identified_params, proposed_effects

    lookups = [{"joint": j, "position_lookup": position_lookup(p.fit.params)} for j, p in proposals.items()]
    velocity_term = {"joint": KNEE, "position_lookup": position_lookup({"qdot": 0.3})}  # proposed, not adoptable
    records = [{"log": "bench.mcap", "accepted_effects": [], "proposed_effects": [*lookups, velocity_term]}]
    assert [adopted for _, _, adopted in proposed_effects(records)] == [True] * len(lookups) + [False]
    q = torch.tensor(g1.DEFAULT_JOINT_POS, dtype=torch.float32).repeat(64, 1)
    for j in cogging:
        q[:, g1.JOINT_NAMES.index(j)] = torch.linspace(-0.6, 1.2, 64)
    at_rest = lambda params: ActuatorModel(params, 64, 0.005)(q, q, torch.zeros_like(q))  # noqa: E731 - the PD and friction are 0
    adopted = at_rest(identified_params(records, proposed=True)[0])
    for j, (amplitude, n) in cogging.items():
        k = g1.JOINT_NAMES.index(j)
        assert (adopted[:, k] - amplitude * torch.sin(n * q[:, k])).abs().max() < 0.1 * amplitude
    others = [k for k, j in enumerate(g1.JOINT_NAMES) if j not in cogging]
    assert adopted[:, others].abs().max() < 1e-6
    assert at_rest(identified_params(records)[0]).abs().max() < 1e-6  # not adopted unless asked
    assert position_lookup({"qdot": 0.3}) is None and position_lookup({"q - q0": -20.0})["spring_nm_rad"] == -20.0


def test_a_spring_is_proposed_in_q_and_a_null_log_proposes_nothing():
    res = identify(generate_bench_log(BENCH, Effects(spring_nm_rad={KNEE: 20.0})), LEG, P)
    (p,) = propose(res, P)
    assert p.joint == KNEE and p.groups == ["q - q0"] and p.fit.params["q - q0"] == pytest.approx(-20.0, rel=0.10)
    assert propose(identify(generate_bench_log(BENCH, Effects()), LEG, P), P) == []
    assert propose(identify(generate_bench_log(ALL, Effects()), list(g1.JOINT_NAMES), P), P) == []


def test_a_long_log_is_fitted_on_spread_windows_whose_seams_are_left_out():
    truth = Effects(torque_gain={KNEE: 0.2}, delay_samples=4)
    log = generate_bench_log(BenchConfig(duration_s=24.0, f1_hz=6.0, amplitude_rad=0.5), truth)
    part, starts = log.excerpt(6000, 1000)
    assert starts.tolist() == [0, 1000, 2000, 3000, 4000, 5000] and part.num_samples == 6000
    assert part.t_s[-1] == log.t_s[-1] and part.t_s[1000] - part.t_s[999] > 1.0  # spread to the end, with gaps
    assert log.excerpt(12000, 1000)[0] is log
    res = identify(part, LEG, P, segment_starts=starts)
    found = {(f.effect, f.joint): f.params for f in res.accepted}
    assert set(found) == {("delay", None), ("torque_gain", KNEE)} and found[("delay", None)]["d_samples"] == 4.0
    assert found[("torque_gain", KNEE)]["g"] == pytest.approx(0.2, rel=0.10)
    for start in starts[1:]:
        assert not (res.train | res.held)[start : start + SEAM_ROWS].any()
    # The replay restarts from the measured state at each window: the true plant stays at its floor.
    legs = [g1.JOINT_NAMES.index(j) for j in LEG]
    after_seams = np.concatenate([np.arange(s, s + 200) for s in starts[1:]])
    err = lambda r: float(np.sqrt(np.mean(r.position_rad[after_seams][:, legs] ** 2)))  # noqa: E731
    assert err(replay_fixed_base(part, P, truth, starts)) < 0.2 * err(replay_fixed_base(part, P, truth))
