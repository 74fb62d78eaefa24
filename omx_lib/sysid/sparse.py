"""Sparse regression of a joint's torque residual on a bank of candidate features (beyond the library).

The bank (`feature_bank`) is built from the log's own signals; forward selection adds one term
group at a time (the sin and cos of one harmonic of q together, so the phase is free), fitting on
the first part of the training rows and keeping a group only while it lowers the RMSE of the rest
of the training rows by `min_relative_drop`. `omx_lib.sysid.identify` uses it twice: as the
competitor a library effect must nearly match on its joint (so a library effect does not soak up
part of an effect the library lacks), and for the proposed new effects of what remains.
"""

from __future__ import annotations

import re

import numpy as np

HARMONICS = range(1, 31)  # sin/cos(n q), n per rad of joint angle
MAX_TERM_GROUPS = 4
SELECT_SHARE = 0.7  # of the training rows: selection fits; the rest validates each step


def feature_bank(
    q: np.ndarray, qdot: np.ndarray, command: np.ndarray, q0: float
) -> dict[str, tuple[tuple[str, ...], np.ndarray]]:
    """Term groups of one joint: name -> (term names, (T, k) features). q: measured angle (rad), qdot
    (rad/s), command: PD target (rad), q0: the default angle; e = q_target - q (rad)."""
    e = command - q
    lag = lambda x, d: np.concatenate([np.repeat(x[:1], d), x[:-d]])  # noqa: E731
    bank = {f"sin/cos({n} q)": ((f"sin({n} q)", f"cos({n} q)"), np.stack([np.sin(n * q), np.cos(n * q)], -1)) for n in HARMONICS}
    singles = {
        "q - q0": q - q0,
        "qdot": qdot,
        "sign(qdot)": np.tanh(qdot / 0.01),
        "|qdot| qdot": np.abs(qdot) * qdot,
        "q qdot": q * qdot,
        "e": e,
        "e[t-1]": lag(e, 1),
        "e[t-2]": lag(e, 2),
    }
    return bank | {name: ((name,), x[:, None]) for name, x in singles.items()}


def forward_select(
    bank: dict[str, tuple[tuple[str, ...], np.ndarray]], r: np.ndarray, fit_rows: np.ndarray, valid_rows: np.ndarray,
    min_relative_drop: float,
) -> list[str]:  # fmt: skip
    """Term groups chosen greedily by least squares on `fit_rows`, each kept only while it lowers the
    RMSE on `valid_rows` by `min_relative_drop` of itself; at most MAX_TERM_GROUPS."""
    chosen: list[str] = []
    current = rmse(r[valid_rows])
    while len(chosen) < MAX_TERM_GROUPS:
        best, best_rmse = None, current
        for name in bank:
            if name in chosen:
                continue
            x = np.concatenate([bank[g][1] for g in [*chosen, name]], axis=1)
            theta, *_ = np.linalg.lstsq(x[fit_rows], r[fit_rows], rcond=None)
            v = rmse(r[valid_rows] - x[valid_rows] @ theta)
            if v < best_rmse:
                best, best_rmse = name, v
        if best is None or best_rmse > current * (1.0 - min_relative_drop):
            break
        chosen.append(best)
        current = best_rmse
    return chosen


def selection_rows(train: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(fit rows, validation rows): the first SELECT_SHARE of the training rows, and the rest."""
    rows = np.flatnonzero(train)
    fit_rows = np.zeros_like(train)
    fit_rows[rows[: int(SELECT_SHARE * rows.size)]] = True
    return fit_rows, train & ~fit_rows


def sparse_features(bank: dict, chosen: list[str]) -> tuple[tuple[str, ...], np.ndarray]:
    """(term names, (T, k) features) of the chosen groups."""
    return tuple(t for g in chosen for t in bank[g][0]), np.concatenate([bank[g][1] for g in chosen], axis=1)


def formula(coefficients: dict[str, float]) -> str:
    """The proposed torque as a formula: a sin/cos pair of one harmonic as one phase-shifted sine."""
    parts, done = [], set()
    for term, value in coefficients.items():
        if term in done:
            continue
        if term.startswith("sin(") and (pair := "cos(" + term[4:]) in coefficients:
            amplitude, phase = float(np.hypot(value, coefficients[pair])), float(np.arctan2(coefficients[pair], value))
            parts.append((amplitude, f"sin({term[4:-1]} {'+' if phase >= 0 else '-'} {abs(phase):.2f})"))
            done.add(pair)
        else:
            parts.append((value, f"({term})" if " " in term else term))
    text = " ".join(f"{'-' if v < 0 else '+'} {abs(v):.3g} {t}" for v, t in parts)
    return text[2:] if text.startswith("+ ") else "-" + text[2:]


def position_lookup(coefficients: dict[str, float]) -> dict | None:
    """The proposed torque as a lookup in the joint angle alone, for the simulated actuator
    (`omx_lib.sim.actuator.PositionTorque`): tau(q) = sum_n a_n sin(n q) + b_n cos(n q) + k (q - q0),
    as {"harmonics": [n], "sin_nm": [a_n], "cos_nm": [b_n], "spring_nm_rad": k}; None where a term
    depends on anything but q (qdot, the PD error), which a lookup in q cannot hold."""
    out = {"harmonics": [], "sin_nm": [], "cos_nm": [], "spring_nm_rad": 0.0}
    for term, value in coefficients.items():
        if term == "q - q0":
            out["spring_nm_rad"] = float(value)
        elif (m := re.fullmatch(r"(sin|cos)\((\d+) q\)", term)) is None:
            return None
        elif m[1] == "sin":
            n = int(m[2])
            out["harmonics"].append(n)
            out["sin_nm"].append(float(value))
            out["cos_nm"].append(float(coefficients[f"cos({n} q)"]))
    return out


def rmse(x: np.ndarray) -> float:
    """Root mean square (of a residual, N m)."""
    return float(np.sqrt(np.mean(x**2)))
