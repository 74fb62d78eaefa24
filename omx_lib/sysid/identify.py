"""Residual -> missing effect -> fitted effect, on a hoisted log.

Two residuals per joint are examined side by side (one matrix, T x 2J, both in N m):
- actuator: r = effort - tau_nominal(command, q_measured, qdot_measured), the measured state fed in;
- dynamics: effort - inverse dynamics of the measured motion (`omx_lib.sysid.replay`), blind to
  the actuator and showing what the rigid-body model lacks.
Each library effect
predicts a shape of r from the log's own signals; its diagnostic is how much of r that shape
explains on the training part (the first `train_share` of the log). The best-ranked candidates
are fitted (linear least squares; delay, backlash and ceiling by 1-D search), scored on the
held-out rest, and accepted only if the 95 % block-bootstrap interval of the held-out RMSE drop
lies above zero, the drop is at least `min_relative_drop` of the RMSE, and the BIC improves.
Accepted effects are folded into the model and the loop repeats until none passes.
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

A fit's held-out RMSE before/after is that of the residual columns the effect acts on (its joint,
or every actuator column for the delay); the acceptance interval, the practical threshold and the
BIC are on the whole residual.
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
from omx_lib.sysid.replay import dynamics_noise_floor, dynamics_residual, noise_floor

EFFECT_NAMES = ("torque_gain", "friction", "delay", "encoder_bias", "backlash", "torque_ceiling", "armature")
MAX_DELAY_SAMPLES = 20
FRICTION_FIT_MIN_CAP_NM = 5.0


@dataclass
class Signals:
    """The log's signals as the nominal model sees them (T, J) for the joints under study."""

    joints: list[int]
    command: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    effort: np.ndarray
    kp: np.ndarray  # (J,) the log's PD gains of the studied joints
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
        kp = s.kp[i]
        friction = np.stack([-np.tanh(s.qdot[:, i] / 0.01), -s.qdot[:, i]], -1)
        # Near rest the stop cap bounds friction (see omx_lib.sim.actuator): fit where it does not.
        free = g1.ARMATURE[jj] * np.abs(s.qdot[:, i]) / s.dt_s > FRICTION_FIT_MIN_CAP_NM
        out += [
            Candidate("torque_gain", i, ("g",), _linear(clipped[:, i : i + 1], i, shape)),
            Candidate("friction", i, ("Fc_nm", "Fv_nm_s_rad"), _linear(friction, i, shape, rows=free)),
            Candidate("encoder_bias", i, ("b_rad",), _linear(np.full((shape[0], 1), kp), i, shape)),
            Candidate("backlash", i, ("b_rad",), _backlash_fit(err[:, i], kp, i)),
            Candidate("torque_ceiling", i, ("s",), _ceiling_fit(tau_c, limit, i)),
        ]
        for c in out[-5:]:
            c.columns = [i]
        dyn = _linear(qacc[:, i : i + 1], nj + i, shape, rows=s.dynamics_valid)
        out.append(Candidate("armature", i, ("dI_kg_m2",), dyn, columns=[nj + i]))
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


def _backlash_fit(err: np.ndarray, kp: float, i: int):
    # Inside a play of +-b/2 the motor sees no error: r = -kp sign(e) min(|e|, b/2).
    return _grid_fit(i, np.arange(0.0, 0.2, 0.0005), lambda b: -kp * np.sign(err) * np.minimum(np.abs(err), b / 2))


def _ceiling_fit(tau_c: np.ndarray, limit: np.ndarray, i: int):
    base = np.clip(tau_c[:, i], -limit[:, i], limit[:, i])

    def predict(scale: float) -> np.ndarray:
        lower = (1 - scale) * limit[:, i]
        return np.clip(tau_c[:, i], -lower, lower) - base

    return _grid_fit(i, np.arange(0.0, 0.95, 0.01), predict)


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
    train_rows: int = 0


RESIDUALS = ("actuator", "dynamics")


def signals(log: JointLog, joints: list[str]) -> Signals:
    index = [log.joint_names.index(j) for j in joints]
    model_index = [g1.JOINT_NAMES.index(j) for j in joints]
    f = lambda x: np.asarray(x[:, index], np.float64)  # noqa: E731
    return Signals(
        # The friction cap of `omx_lib.sim.actuator` belongs to the physics step: the log's own
        # step for hoisted logs simulated at the log rate, the 5 ms physics for slower (on-ground) logs.
        model_index, f(log.command_position), f(log.position), f(log.velocity), f(log.effort),
        *(g[index] for g in log.gains()), min(1.0 / log.control_rate_hz, SIM_DT_S),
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
    return {ch: {nm: _rmse(r[rows, k * nj + i]) for i, nm in enumerate(names)} for k, ch in enumerate(channels)}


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


def _rmse(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(x**2)))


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
        drops.append(_rmse(before[rows]) - _rmse(after[rows]))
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
    max_effects: int = 6,
    seed: int = 0,
    min_relative_drop: float = 0.01,
) -> Identification:
    """Greedy residual -> effect loop on the actuator torque residual of `joints`: each round
    refits the accepted effects jointly, ranks the rest, and accepts the first of the top
    `top_k` that passes the held-out test."""
    s0 = signals(log, joints)
    n = s0.q.shape[0]
    train = np.arange(n) < int(train_share * n)
    held = ~train
    rng = np.random.default_rng(seed)
    names = [g1.JOINT_NAMES[j] for j in s0.joints]
    r0 = s0.residual(params)
    channels = RESIDUALS if s0.dynamics_valid.any() else RESIDUALS[:1]
    out = Identification(heldout_rmse_nominal=_per_joint(r0, held, names, channels), joints=names)
    out.residual_nominal, out.train_rows = r0, int(train.sum())
    delay, additive, k_total = 0, [], 0
    bias = np.zeros(len(log.joint_names))  # accepted encoder biases, model joint order
    chosen: dict[tuple, Fit] = {}

    def current():
        s = _delayed(s0, delay)
        pool = {(c.effect, c.joint): c for c in candidates(s, params)}
        r_base = s.residual(params)
        fits = _backfit(pool, additive, r_base, train)
        return pool, fits, r_base - sum((f[1] for f in fits.values()), np.zeros_like(r_base))

    for _ in range(max_effects):
        pool, fits, r = current()
        scored = []
        for key, c in pool.items():
            if key in chosen or (c.effect == "delay" and delay):
                continue
            theta, pred = c.fit(r, train)
            explained = 1.0 - np.sum((r[train] - pred[train]) ** 2) / max(np.sum(r[train] ** 2), 1e-12)
            scored.append((float(explained), key, c, theta, pred))
        scored.sort(key=lambda x: -x[0])
        out.ranking.append(
            [(c.effect, None if c.joint is None else names[c.joint], round(e, 4)) for e, _, c, _, _ in scored[:10]]
        )
        accepted = None
        for explained, key, c, theta, pred in scored[:top_k]:
            after = r - pred
            lo, hi = _drop_ci(r[held], after[held], rng)
            fit = Fit(
                effect=c.effect,
                joint=None if c.joint is None else names[c.joint],
                params=dict(zip(c.names, map(float, theta), strict=True)),
                ci95=_param_ci(c, r, train, rng),
                heldout_rmse_before=_rmse(r[held][:, c.columns]),
                heldout_rmse_after=_rmse(after[held][:, c.columns]),
                drop_ci95=(lo, hi),
                bic_before=_bic(r[train], k_total),
                bic_after=_bic(after[train], k_total + len(c.names)),
                accepted=False,
                diagnostic=explained,
            )
            drop = _rmse(r[held]) - _rmse(after[held])
            # Beyond its interval clearing zero and the BIC, the drop must be a practical one: on
            # thousands of samples a 0.1 % improvement is "significant" but not an effect.
            relevant = drop > min_relative_drop * _rmse(r[held])
            fit.accepted = lo > 0 and relevant and fit.bic_after < fit.bic_before
            if fit.accepted:
                accepted = (key, c, fit)
                break
            out.rejected.append(fit)
        if accepted is None:
            break
        key, c, fit = accepted
        chosen[key] = fit
        out.accepted.append(fit)
        k_total += len(c.names)
        if c.effect == "delay":
            delay = int(fit.params["d_samples"])
        else:
            additive.append(key)
        if c.effect == "encoder_bias":
            bias[s0.joints[c.joint]] = fit.params["b_rad"]
            s0 = replace(s0, **_dynamics(log, [log.joint_names.index(j) for j in joints], bias))
    # Report the jointly refitted values of the additive effects.
    _, fits, r = current()
    for key in additive:
        chosen[key].params = dict(zip(chosen[key].params, map(float, fits[key][0]), strict=True))
    out.heldout_rmse_final = _per_joint(r, held, names, channels)
    out.residual_final = r
    out.unexplained = characterise_residual(log, s0, params, r, names, channels)
    return out


def characterise_residual(
    log: JointLog, s: Signals, params: ActuatorParams, r: np.ndarray, names: list[str], channels: tuple[str, ...]
) -> dict[str, dict[str, dict[str, float]]]:
    """What the accepted effects leave unexplained, per residual channel and joint: RMSE over the
    channel's noise floor, lag-1 autocorrelation, and |correlation| with the inputs (q, qdot, the
    nominal torque; qacc for the dynamics channel). Structure above the floor is an effect the
    library lacks."""
    n, nj = s.q.shape[0], len(names)
    # The actuator residual's white part, from its own second differences (the effort itself is not
    # smooth enough at on-ground control rates for that estimate).
    floors = {"actuator": noise_floor(r[:, :nj])}
    if "dynamics" in channels:
        floors["dynamics"] = dynamics_noise_floor(log)[s.joints]
    inputs = {"actuator": {"q": s.q, "qdot": s.qdot, "tau": nominal_torque(s, params)[0]}, "dynamics": {"qacc": s.qacc}}
    valid = {"actuator": np.ones(n, dtype=bool), "dynamics": s.dynamics_valid}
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
            unexplained[ch][nm] = {"rmse_over_noise_floor": _rmse(x) / max(float(floors[ch][i]), 1e-9), "lag1_autocorr": ac1}
            unexplained[ch][nm] |= corr
    return unexplained


def _param_ci(c: Candidate, r: np.ndarray, train: np.ndarray, rng: np.random.Generator, blocks: int = 20, draws: int = 50):
    """95 % block-bootstrap interval of each parameter, refitting on resampled training blocks."""
    rows = np.flatnonzero(train)
    edges = np.linspace(0, rows.size, blocks + 1).astype(int)
    thetas = []
    for _ in range(draws):
        pick = rng.integers(0, blocks, blocks)
        mask = np.zeros_like(train)
        mask[np.concatenate([rows[edges[b] : edges[b + 1]] for b in pick])] = True
        thetas.append(c.fit(r, mask)[0])
    t = np.array(thetas)
    return {nm: (float(np.percentile(t[:, k], 2.5)), float(np.percentile(t[:, k], 97.5))) for k, nm in enumerate(c.names)}
