"""System-identification report: ranking, accepted effects, held-out RMSE before -> after, what remains."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from omx_lib.sysid.identify import Identification


def _overall(per_joint: dict[str, float]) -> float:
    return float(np.sqrt(np.mean(np.square(list(per_joint.values())))))


def sysid_markdown(logs: list[tuple[str, bool, Identification]]) -> str:
    lines = ["# System identification: residual -> missing effect -> fitted effect", ""]
    for name, synthetic, res in logs:
        lines += [f"## `{name}`" + (" (**synthetic** bench log)" if synthetic else ""), ""]
        lines += [
            "Residual: actuator torque, measured effort minus the nominal model on the measured state; first 70 %",
            "of the log fits, the last 30 % scores (held-out).",
            "",
            "Candidate ranking (share of the training residual each effect's fitted shape explains), per loop:",
            "",
        ]
        for k, ranking in enumerate(res.ranking):
            top = ", ".join(f"{e}{'@' + j if j else ''} {s:.3f}" for e, j, s in ranking[:5])
            lines.append(f"{k + 1}. {top}")
        lines += ["", "| accepted effect | joint | parameters (95 % CI) | held-out RMSE (N m) | drop 95 % CI | BIC |"]
        lines += ["|---|---|---|---|---|---|"]
        for f in res.accepted:
            ps = ", ".join(f"{k} = {v:.4g} [{f.ci95[k][0]:.4g}, {f.ci95[k][1]:.4g}]" for k, v in f.params.items())
            lines.append(
                f"| {f.effect} | {f.joint or 'all'} | {ps} | {f.heldout_rmse_before:.3f} → {f.heldout_rmse_after:.3f} "
                f"| [{f.drop_ci95[0]:.3f}, {f.drop_ci95[1]:.3f}] | {f.bic_before:.0f} → {f.bic_after:.0f} |"
            )
        if not res.accepted:
            lines.append("| (none accepted) | | | | | |")
        lines += [
            "",
            "| joint | held-out RMSE nominal (N m) | identified | residual / noise floor | lag-1 autocorr "
            "| max corr with q, qdot, tau |",
        ]
        lines += ["|---|---|---|---|---|---|"]
        for j in res.joints:
            u = res.unexplained[j]
            corr = max(u["corr_q"], u["corr_qdot"], u["corr_tau"])
            lines.append(
                f"| {j} | {res.heldout_rmse_nominal[j]:.3f} | {res.heldout_rmse_final[j]:.3f} | {u['rmse_over_noise_floor']:.2f} "
                f"| {u['lag1_autocorr']:.2f} | {corr:.2f} |"
            )
        before, after = _overall(res.heldout_rmse_nominal), _overall(res.heldout_rmse_final)
        lines += ["", f"Overall held-out RMSE: {before:.3f} → {after:.3f} N m ({100 * (1 - after / before):.0f} % lower)."]
        structured = [j for j in res.joints if res.unexplained[j]["rmse_over_noise_floor"] > 2.0]
        lines.append(
            "Unexplained structure (residual > 2 noise floors): " + (", ".join(structured) if structured else "none") + "."
        )
        lines += ["", f"![residuals](figures/sysid_{name.removesuffix('.mcap')}.png)", ""]
    return "\n".join(lines) + "\n"


def residual_figure(res: Identification, t_s: np.ndarray, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from omx_lib.io import write_atomic

    n = len(res.joints)
    fig, axes = plt.subplots(n, 1, figsize=(9, 1.6 * n), sharex=True)
    for ax, j, i in zip(np.atleast_1d(axes), res.joints, range(n), strict=True):
        ax.plot(t_s, res.residual_nominal[:, i], lw=0.6, label="nominal model")
        ax.plot(t_s, res.residual_final[:, i], lw=0.6, label="identified")
        ax.axvline(t_s[res.train_rows], color="k", lw=0.8, ls="--")
        ax.set_ylabel(j.removesuffix("_joint"), fontsize=7)
    np.atleast_1d(axes)[0].legend(fontsize=7, loc="upper right")
    np.atleast_1d(axes)[-1].set_xlabel("time (s); dashed: start of the held-out part")
    fig.suptitle("actuator torque residual (N m), measured minus model")
    fig.tight_layout()
    write_atomic(path, lambda p: fig.savefig(p, format="png", dpi=110))
    plt.close(fig)
