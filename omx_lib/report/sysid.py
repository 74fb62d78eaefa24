"""System-identification report: ranking, accepted effects, held-out RMSE before -> after, what remains."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from omx_lib.sysid.identify import Identification, Proposal, rejection_summary


def _overall(per_joint: dict[str, float]) -> float:
    return float(np.sqrt(np.mean(np.square(list(per_joint.values())))))


def sysid_markdown(logs: list[tuple[str, bool, Identification, list[Proposal], dict, dict]]) -> str:
    """`logs`: per log its name, whether it is synthetic, the identification, the proposed new effects,
    the replay errors and its facts (control_rate_hz, gains, truncated, dropped_samples)."""
    lines = ["# System identification: residual -> missing effect -> fitted effect", ""]
    for name, synthetic, res, proposals, replay, facts in logs:
        lines += [f"## `{name}`" + (" (**synthetic** log)" if synthetic else ""), ""]
        cut = "; **the file ends mid-record**: the samples before the cut" if facts["truncated"] else ""
        cut += f"; fitted and scored on {facts['excerpt']}" if facts.get("excerpt") else ""
        lines += [
            f"Sampled at {facts['control_rate_hz']:g} Hz (the timestamps agree with the metadata); PD gains: "
            f"{facts['gains']}; {facts['dropped_samples']} isolated NaN samples dropped{cut}.",
            "",
        ]
        lines += [
            "Residuals (N m): *actuator*, measured effort minus the nominal actuator model on the measured state;",
            "*dynamics*, measured effort minus the inverse dynamics of the measured motion (smoothed, off joint-limit",
            "contacts). First 70 % of the log fits, the last 30 % scores (held-out). An effect's held-out RMSE is",
            "that of the residual it acts on (its joint; all joints for the delay).",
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
        stop = (
            f"**stopped at the safety cap of {len(res.accepted)} effects while candidates still passed** (sysid.max_effects)"
            if res.cap_hit
            else "ran until no candidate passed"
        )
        rejected = rejection_summary(res.rejected)
        counts = ", ".join(f"{n} by the {test} test" for test, n in rejected["by_test"].items()) or "none"
        lines += ["", f"The loop {stop} ({len(res.ranking)} rounds). Candidates rejected: {counts}."]
        if rejected["notable"]:
            lines += ["", "| rejected candidate | joint | values | why |", "|---|---|---|---|"]
            for f in rejected["notable"]:
                values = ", ".join(f"{k} = {v:.4g}" for k, v in f["params"].items())
                lines.append(f"| {f['effect']} | {f['joint'] or 'all'} | {values} | {f['why']} |")
        lines += [
            "",
            "| residual | joint | held-out RMSE nominal (N m) | identified | residual / noise floor | lag-1 autocorr "
            "| max corr with the inputs |",
        ]
        lines += ["|---|---|---|---|---|---|---|"]
        structured = []
        for channel, per_joint in res.unexplained.items():
            for j in res.joints:
                u = per_joint[j]
                corr = max(v for k, v in u.items() if k.startswith("corr_"))
                lines.append(
                    f"| {channel} | {j} | {res.heldout_rmse_nominal[channel][j]:.3f} | {res.heldout_rmse_final[channel][j]:.3f} "
                    f"| {u['rmse_over_noise_floor']:.2f} | {u['lag1_autocorr']:.2f} | {corr:.2f} |"
                )
                if u["rmse_over_noise_floor"] > 2.0:
                    structured.append(f"{j} ({channel})")
        lines.append("")
        for channel in res.heldout_rmse_nominal:
            before, after = _overall(res.heldout_rmse_nominal[channel]), _overall(res.heldout_rmse_final[channel])
            lines.append(
                f"Overall held-out RMSE, {channel} residual: {before:.3f} → {after:.3f} N m "
                f"({100 * (1 - after / before):.0f} % lower)."
            )
        lines += ["", "Unexplained structure (residual > 2 noise floors): " + (", ".join(structured) or "none") + "."]
        lines += [
            "",
            "Proposed new effects (beyond the library: sparse regression of what remains on sin/cos(n q), q, qdot,",
            "sign(qdot), |qdot| qdot, q qdot and the PD error with its lags; the same held-out test as a library effect):",
            "",
        ]
        if proposals:
            lines += ["| joint | proposed torque (N m) | held-out RMSE (N m) | drop 95 % CI |", "|---|---|---|---|"]
            for p in proposals:
                f = p.fit
                lines.append(
                    f"| {p.joint} | {p.formula} | {f.heldout_rmse_before:.3f} → {f.heldout_rmse_after:.3f} "
                    f"| [{f.drop_ci95[0]:.3f}, {f.drop_ci95[1]:.3f}] |"
                )
            lines += [
                "",
                "A proposal that is a lookup in the joint angle alone joins the simulated actuator with "
                "`posttrain.actuator: identified_with_proposed`.",
                "",
                f"![proposed effects](figures/sysid_{Path(name).stem}_proposed.png)",
            ]
        else:
            lines.append("None passed.")
        pos, vel = replay["position_mrad"], replay["velocity_rad_s"]
        kind = "open loop" if "dynamics" in res.unexplained else "0.2 s windows from the measured state (floating base)"
        lines += [
            "",
            f"Replay of the logged targets ({kind}), RMS error over the studied joints:",
            "",
            "| model | position (mrad) | velocity (rad/s) |",
            "|---|---|---|",
        ]
        lines += [f"| {model} | {pos[model]:.2f} | {vel[model]:.3f} |" for model in pos]
        if "injected" in pos:
            lines.append(
                "(`injected`: the plant the synthetic log was generated with, i.e. what a perfect fit would reproduce;"
                " not a lower bound: on these short windows a fitted model can replay slightly closer than it.)"
            )
        lines += ["", f"![residuals](figures/sysid_{name.removesuffix('.mcap')}.png)", ""]
    return "\n".join(lines) + "\n"


def residual_figure(res: Identification, t_s: np.ndarray, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from omx_lib.io import write_atomic

    n = len(res.joints)
    fig, axes = plt.subplots(n, 2, figsize=(12, 1.6 * n), sharex=True, squeeze=False)
    for c, title in enumerate(("actuator torque residual (N m)", "dynamics residual (N m)")):
        for i, j in enumerate(res.joints):
            ax = axes[i, c]
            ax.plot(t_s, res.residual_nominal[:, c * n + i], lw=0.6, label="nominal model")
            ax.plot(t_s, res.residual_final[:, c * n + i], lw=0.6, label="identified")
            ax.axvline(t_s[np.flatnonzero(res.held)[0]], color="k", lw=0.8, ls="--")
            ax.set_ylabel(j.removesuffix("_joint"), fontsize=7)
        axes[0, c].set_title(title, fontsize=9)
        axes[-1, c].set_xlabel("time (s); dashed: start of the held-out part")
    axes[0, 0].legend(fontsize=7, loc="upper right")
    fig.suptitle("measured minus model")
    fig.tight_layout()
    write_atomic(path, lambda p: fig.savefig(p, format="png", dpi=110))
    plt.close(fig)


def proposal_figure(res: Identification, proposals: list[Proposal], path: Path) -> None:
    """Per proposed effect: the actuator residual the identified model leaves against the joint angle
    (held-out rows), and the torque the proposal predicts there (a placeholder panel saying so when
    none passed, so the stage's outputs are the same files every run)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from omx_lib.io import write_atomic

    fig, axes = plt.subplots(1, max(len(proposals), 1), figsize=(4.5 * max(len(proposals), 1), 3.2), squeeze=False)
    if not proposals:
        axes[0, 0].text(0.5, 0.5, "no proposed effect passed", ha="center", va="center")
        axes[0, 0].set_axis_off()
    for ax, p in zip(axes[0], proposals, strict=False):
        i = res.joints.index(p.joint)
        q = res.signals_final.q[res.held, i]
        ax.plot(q, res.residual_final[res.held, i], ".", ms=1.5, color="0.6", label="residual left by the identified model")
        ax.plot(q, p.torque_nm[res.held], ".", ms=1.5, color="C3", label="proposed")
        ax.set_title(f"{p.joint.removesuffix('_joint')}: {p.formula}", fontsize=7)
        ax.set_xlabel("q (rad)")
        ax.set_ylabel("torque (N m)")
    if proposals:
        axes[0, 0].legend(fontsize=6, loc="upper right", markerscale=6)
    fig.suptitle("proposed new effects (held-out rows)", fontsize=9)
    fig.tight_layout()
    write_atomic(path, lambda p: fig.savefig(p, format="png", dpi=110))
    plt.close(fig)
