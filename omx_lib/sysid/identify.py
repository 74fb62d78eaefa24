"""Residual -> missing effect -> fitted effect, on a hoisted log.

Two residuals per joint are examined side by side (one matrix, T x 2J, both in N m):
- actuator: r = effort - tau_nominal(command, q_measured, qdot_measured), the measured state fed in;
- dynamics: effort - inverse dynamics of the measured motion (`omx_lib.sysid.replay`), blind to
  the actuator and showing what the rigid-body model lacks.
Each library effect
predicts a shape of r from the log's own signals; its diagnostic is how much of r that shape
explains on the training part (the first `train_share` of the log). The best-ranked candidates of
each group of residual columns are fitted (linear least squares; delay, backlash and ceiling by
1-D search), scored on the held-out rest of the columns they act on, and accepted only if they
pass `judge` (practical drop, BIC, drop interval above zero, physical bounds, a non-degenerate
fit). Accepted effects are folded into the model and the loop repeats until none passes.
What remains is reported in multiples of the torque noise floor, with its lag-1 autocorrelation
and its correlation with q, qdot and tau (structure a white residual would not have).

| effect | r predicted by the effect | parameter |
|---|---|---|
| torque gain error | g * clip(tau_c) | g |
| Coulomb + viscous friction | -(Fc tanh(qdot / 0.01) + Fv qdot) | Fc, Fv |
| command delay | tau with the target d samples late - tau | d (all joints) |
| encoder bias | kp * b | b |
| backlash / deadband | -kp sign(e) min(abs(e), b/2), e = q_tar - q | b |
| lower torque ceiling | clip to (1 - s) L - clip to L | s |
| armature error (dynamics residual) | dI * qddot | dI |

A fit's held-out RMSE before/after, its drop interval and its BIC are those of the residual
columns the effect acts on (its joint, or every actuator column for the delay), so an effect on
one joint of 29 is judged as it would be on a one-joint log.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
import torch

from omx_lib.robot import g1
from omx_lib.robot.model import SIM_DT_S
from omx_lib.sim.actuator import ActuatorParams, friction_torque_nm, stop_cap_nm, torque_limit_nm
from omx_lib.sysid.mcap_log import JointLog
from omx_lib.sysid.plant import Effects
from omx_lib.sysid.replay import SMOOTHING_SAMPLES, dynamics_noise_floor, dynamics_residual, noise_floor
from omx_lib.sysid.sparse import feature_bank, formula, forward_select, rmse, selection_rows, sparse_features

EFFECT_NAMES = ("torque_gain", "friction", "delay", "encoder_bias", "backlash", "torque_ceiling", "armature")
MAX_DELAY_SAMPLES = 20
FRICTION_FIT_MIN_CAP_NM = 5.0
BACKLASH_GRID_RAD = np.arange(0.0, 0.2, 0.0005)
CEILING_GRID = np.arange(0.0, 0.95, 0.01)
SEAM_ROWS = MAX_DELAY_SAMPLES + SMOOTHING_SAMPLES  # after a segment start: the delay search and the smoothing reach back
MAX_ENCODER_BIAS_RAD = 0.2  # a calibration error larger than this is a wrong joint zero, not a bias
# Effects that change residual columns beyond their own group: the delay every actuator column, an
# encoder bias the dynamics residual of every joint (gravity at the corrected q). Each is accepted
# alone in its round, so no other fit of that round is judged on a residual it has changed.
ALONE_IN_ROUND = ("delay", "encoder_bias")
REJECTION_TESTS = ("practical drop", "BIC", "drop interval", "implausible", "degenerate", "out-of-library")
KEEP_BESIDE_SPARSE = 0.5


@dataclass
class Signals:
    """The log's signals as the nominal model sees them (T, J) for the joints under study."""

    joints: list[int]
    command: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    effort: np.ndarray
    kp: np.ndarray  # (T, J) the log's PD gains of the studied joints, at each sample
    kd: np.ndarray
    dt_s: float  # the step the actuator model's friction cap is taken over (see `signals`)
    qacc: np.ndarray  # smoothed, as the dynamics residual used it
    dynamics: np.ndarray  # dynamics residual, 0 on the rows where it does not hold
    dynamics_valid: np.ndarray  # (T,)

    def residual(self, params: ActuatorParams) -> np.ndarray:
        """(T, 2J): the actuator torque residual of the nominal model, then the dynamics residual."""
        return np.concatenate([self.effort - nominal_torque(self, params)[0], self.dynamics], axis=1)


def nominal_torque(s: Signals, params: ActuatorParams, command: np.ndarray | None = None):
    """The nominal actuator's net torque on the measured state, (T, J); also tau_c and the limit."""
    cmd = s.command if command is None else command
    j = s.joints
    tau_c = s.kp * (cmd - s.q) - s.kd * s.qdot
    full = lambda x: torch.from_numpy(_embed(x, j)).float()  # noqa: E731
    limit = torque_limit_nm(full(s.qdot), full(tau_c), params).double().numpy()[:, j]
    cap = stop_cap_nm(full(s.qdot), torch.tensor(g1.ARMATURE, dtype=torch.float32), s.dt_s).double().numpy()[:, j]
    friction = np.clip(friction_torque_nm(full(s.qdot), params).double().numpy()[:, j], -cap, cap)
    return np.clip(tau_c, -limit, limit) - friction, tau_c, limit


def _embed(x: np.ndarray, joints: list[int]) -> np.ndarray:
    out = np.zeros((x.shape[0], g1.NUM_JOINTS))
    out[:, joints] = x
    return out


@dataclass
class Candidate:
    """One effect on one joint (index into Signals.joints), or on all joints (the delay)."""

    effect: str
    joint: int | None
    names: tuple[str, ...]
    # (residual (T, 2J), training rows) -> (parameters, the residual the effect predicts (T, 2J))
    fit: Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]
    columns: list[int] = field(default_factory=list)  # residual columns it acts on
    features: np.ndarray | None = None  # (T, k) of a linear effect: its torque is features @ parameters


def linear_candidate(effect: str, i: int, names: tuple[str, ...], features: np.ndarray, column: int,
                      shape: tuple[int, int], rows: np.ndarray | None = None) -> Candidate:  # fmt: skip
    return Candidate(effect, i, names, _linear(features, column, shape, rows), [column], features)


def _linear(features: np.ndarray, i: int, shape: tuple[int, int], rows: np.ndarray | None = None):
    """Least squares of column i of the residual on `features` (T, k) over the training rows
    (and `rows`, where the effect's linear form holds)."""

    def fit(r: np.ndarray, train: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        use = train if rows is None else train & rows
        theta, *_ = np.linalg.lstsq(features[use], r[use, i], rcond=None)
        pred = np.zeros(shape)
        pred[:, i] = features @ theta
        return theta, pred

    return fit


def candidates(s: Signals, params: ActuatorParams) -> list[Candidate]:
    tau, tau_c, limit = nominal_torque(s, params)
    clipped = np.clip(tau_c, -limit, limit)
    err = s.command - s.q
    nj = len(s.joints)
    shape = (tau.shape[0], 2 * nj)
    qacc = s.qacc * s.dynamics_valid[:, None]
    out = []
    for i, jj in enumerate(s.joints):
        kp = s.kp[:, i]
        friction = np.stack([-np.tanh(s.qdot[:, i] / 0.01), -s.qdot[:, i]], -1)
        # Near rest the stop cap bounds friction (see omx_lib.sim.actuator): fit where it does not.
        free = g1.ARMATURE[jj] * np.abs(s.qdot[:, i]) / s.dt_s > FRICTION_FIT_MIN_CAP_NM
        out += [
            linear_candidate("torque_gain", i, ("g",), clipped[:, i : i + 1], i, shape),
            linear_candidate("friction", i, ("Fc_nm", "Fv_nm_s_rad"), friction, i, shape, rows=free),
            linear_candidate("encoder_bias", i, ("b_rad",), kp[:, None], i, shape),
            Candidate("backlash", i, ("b_rad",), _backlash_fit(err[:, i], kp, i), [i]),
            Candidate("torque_ceiling", i, ("s",), _ceiling_fit(tau_c, limit, i), [i]),
        ]
        if s.dynamics_valid.any():  # a floating-base log has no dynamics residual to fit it on
            out.append(linear_candidate("armature", i, ("dI_kg_m2",), qacc[:, i : i + 1], nj + i, shape, s.dynamics_valid))
    out.append(Candidate("delay", None, ("d_samples",), _delay_fit(s, params, tau), columns=list(range(nj))))
    return out


def _grid_fit(i: int, grid: np.ndarray, predict: Callable[[float], np.ndarray]):
    """1-D search: the parameter on `grid` whose predicted column-i residual fits the training rows best."""

    def fit(r: np.ndarray, train: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        sse = [float(np.sum((r[train, i] - predict(v)[train]) ** 2)) for v in grid]
        best = float(grid[int(np.argmin(sse))])
        pred = np.zeros_like(r)
        pred[:, i] = predict(best)
        return np.array([best]), pred

    return fit


def _backlash_fit(err: np.ndarray, kp: np.ndarray, i: int):
    # Inside a play of +-b/2 the motor sees no error: r = -kp sign(e) min(|e|, b/2).
    return _grid_fit(i, BACKLASH_GRID_RAD, lambda b: -kp * np.sign(err) * np.minimum(np.abs(err), b / 2))


def _ceiling_fit(tau_c: np.ndarray, limit: np.ndarray, i: int):
    base = np.clip(tau_c[:, i], -limit[:, i], limit[:, i])

    def predict(scale: float) -> np.ndarray:
        lower = (1 - scale) * limit[:, i]
        return np.clip(tau_c[:, i], -lower, lower) - base

    return _grid_fit(i, CEILING_GRID, predict)


def _delay_fit(s: Signals, params: ActuatorParams, tau: np.ndarray):
    preds: dict[int, np.ndarray] = {}  # the torque change of each delay, computed once per signal set

    def predicted(d: int) -> np.ndarray:
        if d not in preds:
            change = nominal_torque(_delayed(s, d), params)[0] - tau
            preds[d] = np.concatenate([change, np.zeros_like(change)], axis=1)
        return preds[d]

    def fit(r: np.ndarray, train: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        sse = [float(np.sum((r[train] - predicted(d)[train]) ** 2)) for d in range(MAX_DELAY_SAMPLES + 1)]
        d = int(np.argmin(sse))
        return np.array([float(d)]), predicted(d)

    return fit


@dataclass
class Fit:
    effect: str
    joint: str | None
    params: dict[str, float]
    ci95: dict[str, tuple[float, float]]
    heldout_rmse_before: float
    heldout_rmse_after: float
    drop_ci95: tuple[float, float]
    bic_before: float
    bic_after: float
    accepted: bool
    diagnostic: float = 0.0
    why_rejected: str = ""
    rejected_by: str = ""  # the test that failed: one of REJECTION_TESTS


@dataclass
class Identification:
    accepted: list[Fit] = field(default_factory=list)
    ranking: list[list[tuple[str, str | None, float]]] = field(default_factory=list)  # per loop: (effect, joint, score)
    rejected: list[Fit] = field(default_factory=list)
    # per residual ("actuator", "dynamics"), per joint
    heldout_rmse_nominal: dict[str, dict[str, float]] = field(default_factory=dict)
    heldout_rmse_final: dict[str, dict[str, float]] = field(default_factory=dict)
    unexplained: dict[str, dict[str, dict[str, float]]] = field(default_factory=dict)
    joints: list[str] = field(default_factory=list)
    residual_nominal: np.ndarray | None = None  # (T, 2J) residuals of the nominal model
    residual_final: np.ndarray | None = None  # (T, 2J) after the accepted effects
    train: np.ndarray | None = None  # (T,) rows fitted
    held: np.ndarray | None = None  # (T,) rows scored (the held-out part)
    cap_hit: bool = False  # the loop stopped at max_effects while candidates still passed
    signals_final: Signals | None = None  # the signals the final model saw (the accepted delay applied)


RESIDUALS = ("actuator", "dynamics")


def signals(log: JointLog, joints: list[str]) -> Signals:
    index = [log.joint_names.index(j) for j in joints]
    model_index = [g1.JOINT_NAMES.index(j) for j in joints]
    f = lambda x: np.asarray(x[:, index], np.float64)  # noqa: E731
    return Signals(
        # The friction cap of `omx_lib.sim.actuator` belongs to the physics step: the log's own
        # step for hoisted logs simulated at the log rate, the 5 ms physics for slower (on-ground) logs.
        model_index, f(log.command_position), f(log.position), f(log.velocity), f(log.effort),
        *(g[:, index] for g in log.gains()), min(1.0 / log.control_rate_hz, SIM_DT_S),
        **_dynamics(log, index),
    )  # fmt: skip


def _dynamics(log: JointLog, index: list[int], encoder_bias_rad: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """The dynamics fields of `Signals`; with the accepted encoder biases taken out of q first (a
    biased q puts gravity-torque errors into the inverse dynamics that no armature explains).
    Floating-base logs have no dynamics residual (the contact forces are not measured): all rows
    invalid, and only the actuator residual is examined."""
    if log.base_mode != "fixed":
        zeros = np.zeros((log.num_samples, len(index)))
        return {"qacc": zeros, "dynamics": zeros, "dynamics_valid": np.zeros(log.num_samples, dtype=bool)}
    if encoder_bias_rad is not None:
        log = replace(log, position=log.position - encoder_bias_rad.astype(log.position.dtype))
    dyn = dynamics_residual(log)
    dynamics = dyn.torque_nm[:, index] * dyn.valid[:, None]
    return {"qacc": dyn.qacc_rad_s2[:, index], "dynamics": dynamics, "dynamics_valid": dyn.valid}


def _per_joint(r: np.ndarray, rows: np.ndarray, names: list[str], channels: tuple[str, ...]) -> dict[str, dict[str, float]]:
    nj = len(names)
    return {ch: {nm: rmse(r[rows, k * nj + i]) for i, nm in enumerate(names)} for k, ch in enumerate(channels)}


def rejection_summary(rejected: list[Fit]) -> dict:
    """Rejected candidates for the record: how many per failed test, and each one rejected for
    anything but a held-out drop too small to matter (the many noise-level candidates of a long
    joint list)."""
    return {
        "by_test": {t: n for t in REJECTION_TESTS if (n := sum(f.rejected_by == t for f in rejected))},
        "notable": [
            {"effect": f.effect, "joint": f.joint, "params": f.params, "test": f.rejected_by, "why": f.why_rejected}
            for f in rejected
            if f.rejected_by != "practical drop"
        ],
    }


def effects_from_fits(fits: list[Fit]) -> Effects:
    """The accepted fits as plant effects (`omx_lib.sysid.benchlog.Effects`), e.g. to replay a log
    through the identified model."""
    per_joint: dict[str, dict[str, float]] = {}
    delay = 0
    for f in fits:
        if f.effect == "delay":
            delay = int(f.params["d_samples"])
            continue
        for name, value in _EFFECT_FIELDS[f.effect](f.params).items():
            per_joint.setdefault(name, {})[f.joint] = value
    return Effects(delay_samples=delay, **per_joint)


_EFFECT_FIELDS: dict[str, Callable[[dict[str, float]], dict[str, float]]] = {
    "torque_gain": lambda p: {"torque_gain": p["g"]},
    "friction": lambda p: {"coulomb_nm": p["Fc_nm"], "viscous_nm_s_rad": p["Fv_nm_s_rad"]},
    "encoder_bias": lambda p: {"encoder_bias_rad": p["b_rad"]},
    "backlash": lambda p: {"backlash_rad": p["b_rad"]},
    "torque_ceiling": lambda p: {"torque_ceiling_scale": p["s"]},
    "armature": lambda p: {"armature_kg_m2": p["dI_kg_m2"]},
}


def _bic(r: np.ndarray, k: int) -> float:
    n = r.size
    return float(n * np.log(np.mean(r**2)) + k * np.log(n))


def _drop_ci(before: np.ndarray, after: np.ndarray, rng: np.random.Generator, blocks: int = 40, draws: int = 200):
    """95 % interval of RMSE(before) - RMSE(after) under a moving-block bootstrap of the held-out rows."""
    edges = np.linspace(0, before.shape[0], blocks + 1).astype(int)
    drops = []
    for _ in range(draws):
        pick = rng.integers(0, blocks, blocks)
        rows = np.concatenate([np.arange(edges[b], edges[b + 1]) for b in pick])
        drops.append(rmse(before[rows]) - rmse(after[rows]))
    return float(np.percentile(drops, 2.5)), float(np.percentile(drops, 97.5))


def _delayed(s: Signals, d: int) -> Signals:
    if d == 0:
        return s
    late = np.concatenate([np.repeat(s.command[:1], d, axis=0), s.command[: s.command.shape[0] - d]])
    return replace(s, command=late)


def _backfit(pool: dict, keys: list, r_base: np.ndarray, train: np.ndarray, passes: int = 3) -> dict:
    """Jointly refit the accepted additive effects (Gauss-Seidel over them): key -> (theta, pred)."""
    fits = {k: (None, np.zeros_like(r_base)) for k in keys}
    for _ in range(passes if len(keys) > 1 else 1):
        for k in keys:
            others = sum((fits[o][1] for o in keys if o != k), np.zeros_like(r_base))
            fits[k] = pool[k].fit(r_base - others, train)
    return fits


def identify(
    log: JointLog,
    joints: list[str],
    params: ActuatorParams,
    train_share: float = 0.7,
    top_k: int = 3,
    max_effects: int = 100,
    seed: int = 0,
    min_relative_drop: float = 0.01,
    max_relative_ci_width: float = 1.0,
    segment_starts: np.ndarray | None = None,
) -> Identification:
    """Residual -> effect loop until no candidate passes (`max_effects` only as a safety cap,
    reported in `cap_hit`). Each round refits the accepted effects jointly, ranks the rest, and
    tries, for every group of residual columns (a joint's actuator column, its dynamics column, or
    all actuator columns for the delay), its best `top_k` candidates: the first that passes
    (`judge`) is accepted, so effects on different joints are found in the same round. A delay
    is accepted alone in its round (it changes every column). The accepted additive effects are
    finally refitted jointly and their intervals bootstrapped over that whole refit; one that is
    then implausible is dropped and the rest refitted again. `segment_starts`: rows where the log
    does not continue the previous sample (`JointLog.excerpt` windows); the SEAM_ROWS after each
    are neither fitted nor scored (delays, lags and the smoothed acceleration reach across it)."""
    n = log.num_samples
    usable = np.ones(n, dtype=bool)
    for start in np.asarray(segment_starts if segment_starts is not None else [], int).tolist():
        if start > 0:
            usable[start : start + SEAM_ROWS] = False
            usable[max(start - SMOOTHING_SAMPLES // 2, 0) : start] = False  # the smoothing's reach backwards

    def dynamics_of(bias_rad: np.ndarray | None = None) -> dict[str, np.ndarray]:
        d = _dynamics(log, [log.joint_names.index(j) for j in joints], bias_rad)
        return d | {"dynamics_valid": d["dynamics_valid"] & usable, "dynamics": d["dynamics"] * usable[:, None]}

    s0 = replace(signals(log, joints), **dynamics_of())
    train = (np.arange(n) < int(train_share * n)) & usable
    held = (np.arange(n) >= int(train_share * n)) & usable
    rng = np.random.default_rng(seed)
    names = [g1.JOINT_NAMES[j] for j in s0.joints]
    r0 = s0.residual(params)
    channels = RESIDUALS if s0.dynamics_valid.any() else RESIDUALS[:1]
    out = Identification(heldout_rmse_nominal=_per_joint(r0, held, names, channels), joints=names)
    out.residual_nominal, out.train, out.held = r0, train, held
    delay, additive = 0, []
    bias = np.zeros(len(log.joint_names))  # accepted encoder biases, model joint order
    chosen: dict[tuple, Fit] = {}
    thresholds = dict(min_relative_drop=min_relative_drop, max_relative_ci_width=max_relative_ci_width)

    def current():
        s = _delayed(s0, delay)
        pool = {(c.effect, c.joint): c for c in candidates(s, params)}
        r_base = s.residual(params)
        fits = _backfit(pool, additive, r_base, train)
        return pool, fits, r_base, r_base - sum((f[1] for f in fits.values()), np.zeros_like(r_base))

    while True:
        pool, _, _, r = current()
        scored = []
        for key, c in pool.items():
            if key in chosen or (c.effect == "delay" and delay):
                continue
            theta, pred = c.fit(r, train)
            explained = 1.0 - np.sum((r[train] - pred[train]) ** 2) / max(np.sum(r[train] ** 2), 1e-12)
            # Only the columns it acts on are kept: a full (T, 2J) prediction per candidate would be
            # ~175 residual-sized arrays on a 29-joint log.
            scored.append((float(explained), key, c, theta, pred[:, c.columns]))
        scored.sort(key=lambda x: -x[0])
        out.ranking.append(
            [(c.effect, None if c.joint is None else names[c.joint], round(e, 4)) for e, _, c, _, _ in scored[:10]]
        )
        groups: dict[tuple[int, ...], list] = {}
        for item in scored:  # best first within each group, groups in the order of their best
            groups.setdefault(tuple(item[2].columns), []).append(item)
        passed: list[tuple[tuple, Candidate, Fit]] = []
        s_now = _delayed(s0, delay)
        for columns, items in groups.items():
            bank = joint_bank(s_now, columns[0]) if len(columns) == 1 and columns[0] < len(names) else None
            for explained, key, c, theta, block in items[:top_k]:
                pred = np.zeros_like(r)
                pred[:, c.columns] = block
                fit = judge(c, theta, pred, r, train, held, rng, params, names, **thresholds, bank=bank)
                fit.diagnostic = explained
                if fit.accepted:
                    passed.append((key, c, fit))
                    break
                out.rejected.append(fit)
            if passed and passed[-1][1].effect in ALONE_IN_ROUND:
                passed = passed[-1:]
                break
        if not passed:
            break
        for key, c, fit in passed:
            if len(out.accepted) == max_effects:
                out.cap_hit = True
                break
            chosen[key] = fit
            out.accepted.append(fit)
            if c.effect == "delay":
                delay = int(fit.params["d_samples"])
            else:
                additive.append(key)
            if c.effect == "encoder_bias":
                bias[s0.joints[c.joint]] = fit.params["b_rad"]
                s0 = replace(s0, **dynamics_of(bias))
        if out.cap_hit:
            break
    # The final model: each additive effect judged again against the residual of all the others
    # (jointly refitted), the reported values and intervals those of that joint refit; one that no
    # longer passes is dropped and the rest refitted, until all pass.
    while True:
        pool, fits, r_base, r = current()
        intervals = _refit_intervals(pool, additive, r_base, train, rng)
        dropped = []
        for key in additive:
            theta, pred = fits[key]
            i = pool[key].columns[0]
            bank = joint_bank(_delayed(s0, delay), i) if i < len(names) else None
            again = judge(pool[key], theta, pred, r + pred, train, held, rng, params, names, **thresholds, bank=bank)
            fit = chosen[key]
            fit.params, fit.ci95 = again.params, intervals[key]
            if not again.accepted:
                fit.accepted, fit.rejected_by = False, again.rejected_by
                fit.why_rejected = f"after the joint refit with the other accepted effects: {again.why_rejected}"
                dropped.append(key)
        if not dropped:
            break
        for key in dropped:
            additive.remove(key)
            out.accepted.remove(chosen[key])
            out.rejected.append(chosen.pop(key))
            if key[0] == "encoder_bias":
                bias[s0.joints[key[1]]] = 0.0
                s0 = replace(s0, **dynamics_of(bias))
    out.heldout_rmse_final = _per_joint(r, held, names, channels)
    out.residual_final, out.signals_final = r, _delayed(s0, delay)
    out.unexplained = characterise_residual(log, s0, params, r, names, channels, usable)
    return out


def judge(
    c: Candidate,
    theta: np.ndarray,
    pred: np.ndarray,
    r: np.ndarray,
    train: np.ndarray,
    held: np.ndarray,
    rng: np.random.Generator,
    params: ActuatorParams,
    names: list[str],
    min_relative_drop: float,
    max_relative_ci_width: float,
    bank: dict | None = None,
) -> Fit:
    """Accept a candidate fit only if, on the residual columns it acts on: the held-out RMSE drops by
    at least `min_relative_drop` of itself (on thousands of samples a 0.1 % gain is "significant"
    but not an effect), the BIC improves, the 95 % block-bootstrap interval of the held-out drop
    lies above zero, the values are physically plausible, and no parameter's 95 % interval is wide
    against the effect (`_degenerate`: e.g. two friction terms trading off against each other).
    With the joint's sparse-regression `bank` (omx_lib.sysid.sparse), a library effect must also keep
    KEEP_BESIDE_SPARSE of its size when fitted beside the out-of-library terms that what it leaves
    still calls for (else it was soaking up part of an effect the library lacks).
    The cheap tests run first; `rejected_by` names the first that failed, `why_rejected` says how."""
    after = r - pred
    cols = c.columns
    before_h, after_h = r[held][:, cols], after[held][:, cols]
    fit = Fit(
        effect=c.effect,
        joint=None if c.joint is None else names[c.joint],
        params=dict(zip(c.names, map(float, theta), strict=True)),
        ci95={},
        heldout_rmse_before=rmse(before_h),
        heldout_rmse_after=rmse(after_h),
        drop_ci95=(0.0, 0.0),
        bic_before=_bic(r[train][:, cols], 0),
        bic_after=_bic(after[train][:, cols], len(c.names)),
        accepted=False,
    )
    drop = fit.heldout_rmse_before - fit.heldout_rmse_after
    if drop <= min_relative_drop * fit.heldout_rmse_before:
        why = f"held-out drop {drop:.3g} N m is below {100 * min_relative_drop:g} % of the RMSE"
        return _rejected(fit, "practical drop", why)
    if fit.bic_after >= fit.bic_before:
        return _rejected(fit, "BIC", "the BIC does not improve")
    fit.drop_ci95 = _drop_ci(before_h, after_h, rng)
    if fit.drop_ci95[0] <= 0:
        return _rejected(fit, "drop interval", "the held-out drop's 95 % interval reaches 0")
    fit.ci95 = _param_ci(c, r, train, rng)
    model_joint = None if c.joint is None else g1.JOINT_NAMES.index(names[c.joint])
    if why := implausible(c.effect, model_joint, fit.params, params):
        return _rejected(fit, "implausible", why)
    if why := _degenerate(c, fit, pred, held, max_relative_ci_width):
        return _rejected(fit, "degenerate", why)
    if bank is not None and (why := _beside_sparse(bank, cols[0], r, pred, train, min_relative_drop)):
        return _rejected(fit, "out-of-library", why)
    fit.accepted = True
    return fit


def _beside_sparse(bank: dict, i: int, r: np.ndarray, pred: np.ndarray, train: np.ndarray, min_relative_drop: float) -> str:
    """Why a library effect predicting `pred` on column i is a stand-in for an out-of-library effect
    ('' if it is not): the terms that column i still calls for once it is fitted, fitted together
    with it, leave it less than KEEP_BESIDE_SPARSE of its size."""
    fit_rows, valid_rows = selection_rows(train)
    chosen = forward_select(bank, r[:, i] - pred[:, i], fit_rows, valid_rows, min_relative_drop)
    if not chosen:
        return ""
    _, x = sparse_features(bank, chosen)
    both = np.concatenate([pred[:, i : i + 1], x], axis=1)
    keep = float(np.linalg.lstsq(both[train], r[train, i], rcond=None)[0][0])
    if keep >= KEEP_BESIDE_SPARSE:
        return ""
    return f"fitted beside {', '.join(chosen)} (out of the library) it keeps {100 * keep:.0f} % of its size"


def joint_bank(s: Signals, i: int) -> dict:
    """The sparse-regression feature bank of studied joint i."""
    return feature_bank(s.q[:, i], s.qdot[:, i], s.command[:, i], float(g1.DEFAULT_JOINT_POS[s.joints[i]]))


@dataclass
class Proposal:
    """A proposed new effect: sparse terms beyond the library that pass the acceptance test."""

    joint: str
    formula: str  # e.g. "2.01 sin(8 q -0.03)": torque in N m, q in rad
    groups: list[str]  # the selected term groups, in selection order
    fit: Fit  # coefficients (params), intervals, held-out RMSE before/after, drop interval
    torque_nm: np.ndarray  # (T,) the torque it proposes, on every row of the log


def propose(
    res: Identification, params: ActuatorParams, min_relative_drop: float = 0.01, max_relative_ci_width: float = 1.0,
    seed: int = 0,
) -> list[Proposal]:  # fmt: skip
    """Proposed new effects on the actuator residual that the identification `res` leaves, per joint,
    on the same training / held-out rows (omx_lib.sysid.sparse)."""
    s, r, train = res.signals_final, res.residual_final, res.train
    fit_rows, valid_rows = selection_rows(train)
    rng = np.random.default_rng(seed)
    out = []
    for i, joint in enumerate(res.joints):
        bank = joint_bank(s, i)
        chosen = forward_select(bank, r[:, i], fit_rows, valid_rows, min_relative_drop)
        if not chosen:
            continue
        terms, features = sparse_features(bank, chosen)
        c = linear_candidate("proposed", i, terms, features, i, r.shape)
        theta, pred = c.fit(r, train)
        fit = judge(c, theta, pred, r, train, res.held, rng, params, res.joints, min_relative_drop, max_relative_ci_width)
        if fit.accepted:
            out.append(Proposal(joint, formula(fit.params), chosen, fit, pred[:, i]))
    return out


def _rejected(fit: Fit, test: str, why: str) -> Fit:
    fit.rejected_by, fit.why_rejected = test, why
    return fit


def _degenerate(c: Candidate, fit: Fit, pred: np.ndarray, held: np.ndarray, max_relative_ci_width: float) -> str:
    """Why `fit` is degenerate ('' if not): a parameter whose 95 % interval is wide against the effect
    is not determined by the log. For a linear effect "wide" is in torque: the interval's width times
    the RMS of the parameter's feature, against the RMS of the torque the whole effect predicts (so a
    term that is truly ~0 beside a well-determined one passes); otherwise against the value."""
    size = rmse(pred[held][:, c.columns])
    for k, (name, value) in enumerate(fit.params.items()):
        lo, hi = fit.ci95[name]
        if c.features is not None:
            spread, against = (hi - lo) * rmse(c.features[held, k]), size
        else:
            spread, against = hi - lo, abs(value)
        if spread > max_relative_ci_width * against:
            return (
                f"degenerate: {name} = {value:.3g} with a 95 % interval [{lo:.3g}, {hi:.3g}], "
                f"too wide for the effect (x{spread / max(against, 1e-12):.2g} > {max_relative_ci_width:g})"
            )
    return ""


def implausible(effect: str, joint: int | None, values: dict[str, float], params: ActuatorParams) -> str:
    """Why fitted `values` of `effect` on model joint `joint` are not physical ('' if they are): the
    identified model must keep friction and armature non-negative, a gain within (0, 2), a bias of a
    calibration's size, and a grid-searched value inside its search range."""
    if effect == "torque_gain" and not -1.0 < values["g"] < 1.0:
        return f"torque gain 1 + g = {1 + values['g']:.3g} outside (0, 2)"
    if effect == "friction":
        coulomb = float(params.mu_s_nm[joint]) + values["Fc_nm"]
        viscous = float(params.mu_d_nm_s_rad[joint]) + values["Fv_nm_s_rad"]
        if coulomb < 0 or viscous < 0:
            return f"negative friction: Coulomb {coulomb:.3g} N m, viscous {viscous:.3g} N m s/rad with the nominal"
    if effect == "armature" and g1.ARMATURE[joint] + values["dI_kg_m2"] <= 0:
        return f"armature {g1.ARMATURE[joint] + values['dI_kg_m2']:.3g} kg m^2 with the nominal is not positive"
    if effect == "encoder_bias" and abs(values["b_rad"]) > MAX_ENCODER_BIAS_RAD:
        return f"encoder bias {values['b_rad']:.3g} rad beyond +-{MAX_ENCODER_BIAS_RAD} rad"
    edges = {"backlash": ("b_rad", BACKLASH_GRID_RAD), "torque_ceiling": ("s", CEILING_GRID)}
    edges["delay"] = ("d_samples", np.arange(MAX_DELAY_SAMPLES + 1))
    if effect in edges:
        name, grid = edges[effect]
        if values[name] >= grid[-1]:
            return f"{name} = {values[name]:.4g} at the end of its search range"
    return ""


def _refit_intervals(pool: dict, keys: list, r_base: np.ndarray, train: np.ndarray, rng: np.random.Generator,
                     blocks: int = 20, draws: int = 50) -> dict:  # fmt: skip
    """95 % interval of every parameter of the accepted additive effects, by a block bootstrap of
    the whole joint refit (`_backfit` on resampled training blocks): key -> {name: (lo, hi)}."""
    thetas: dict = {k: [] for k in keys}
    for mask in _block_masks(train, rng, blocks, draws):
        for k, (theta, _) in _backfit(pool, keys, r_base, mask).items():
            thetas[k].append(theta)
    return {k: _percentiles(np.array(thetas[k]), pool[k].names) for k in keys}


def _block_masks(train: np.ndarray, rng: np.random.Generator, blocks: int, draws: int):
    """Training masks of `blocks` blocks drawn with replacement, `draws` times."""
    rows = np.flatnonzero(train)
    edges = np.linspace(0, rows.size, blocks + 1).astype(int)
    for _ in range(draws):
        pick = rng.integers(0, blocks, blocks)
        mask = np.zeros_like(train)
        mask[np.concatenate([rows[edges[b] : edges[b + 1]] for b in pick])] = True
        yield mask


def _percentiles(t: np.ndarray, names: tuple[str, ...]) -> dict[str, tuple[float, float]]:
    return {nm: (float(np.percentile(t[:, k], 2.5)), float(np.percentile(t[:, k], 97.5))) for k, nm in enumerate(names)}


def characterise_residual(
    log: JointLog, s: Signals, params: ActuatorParams, r: np.ndarray, names: list[str], channels: tuple[str, ...],
    usable: np.ndarray,
) -> dict[str, dict[str, dict[str, float]]]:  # fmt: skip
    """What the accepted effects leave unexplained, per residual channel and joint: RMSE over the
    channel's noise floor, lag-1 autocorrelation, and |correlation| with the inputs (q, qdot, the
    nominal torque; qacc for the dynamics channel). Structure above the floor is an effect the
    library lacks. `usable`: the rows away from segment seams."""
    nj = len(names)
    # The actuator residual's white part, from its own second differences (the effort itself is not
    # smooth enough at on-ground control rates for that estimate).
    floors = {"actuator": noise_floor(r[usable, :nj])}
    if "dynamics" in channels:
        floors["dynamics"] = dynamics_noise_floor(log)[s.joints]
    inputs = {"actuator": {"q": s.q, "qdot": s.qdot, "tau": nominal_torque(s, params)[0]}, "dynamics": {"qacc": s.qacc}}
    valid = {"actuator": usable, "dynamics": s.dynamics_valid}
    unexplained: dict[str, dict[str, dict[str, float]]] = {}
    for k, ch in enumerate(channels):
        unexplained[ch] = {}
        for i, nm in enumerate(names):
            rows = valid[ch]
            x = r[rows, k * nj + i]
            ac1 = float(np.corrcoef(x[:-1], x[1:])[0, 1]) if np.std(x) > 0 else 0.0
            corr = {
                f"corr_{name}": abs(float(np.corrcoef(x, v[rows, i])[0, 1])) if np.std(v[rows, i]) > 0 and np.std(x) > 0 else 0.0
                for name, v in inputs[ch].items()
            }
            unexplained[ch][nm] = {"rmse_over_noise_floor": rmse(x) / max(float(floors[ch][i]), 1e-9), "lag1_autocorr": ac1}
            unexplained[ch][nm] |= corr
    return unexplained


def _param_ci(c: Candidate, r: np.ndarray, train: np.ndarray, rng: np.random.Generator, blocks: int = 20, draws: int = 50):
    """95 % block-bootstrap interval of each parameter, refitting on resampled training blocks."""
    thetas = [c.fit(r, mask)[0] for mask in _block_masks(train, rng, blocks, draws)]
    return _percentiles(np.array(thetas), c.names)
