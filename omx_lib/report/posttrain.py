"""Post-training report: base policy alone vs base + residual, side by side per evaluation condition."""

from __future__ import annotations

from omx_lib.report.common import header, success_cell
from omx_lib.sim.config import POSTTRAIN_EVAL_CONDITIONS

METRICS_HEADER = (
    "| success (95 % interval) | MPJPE (mm) | Δvel (mm/frame) | Δacc (mm/frame²) | torque clipped (% substeps) "
    "| knee braking (% steps) | episodes |"
)
CONDITIONS = {name: c.label for name, c in POSTTRAIN_EVAL_CONDITIONS.items()}


def metrics_cells(m: dict) -> str:
    return (
        f"| {success_cell(m['success_rate'], int(m['episodes']))} | {m['mpjpe_mm']:.1f} | {m['dvel_mm_per_frame']:.2f} "
        f"| {m['dacc_mm_per_frame2']:.2f} "
        f"| {100 * m['torque_clipped_share']:.2f} | {100 * m['knee_braking_share']:.2f} | {m['episodes']:.0f} |"
    )


def posttrain_markdown(metrics: dict, curve: list[dict], synthetic: bool) -> str:
    flags = "+".join(k.upper() for k, on in metrics["flags"].items() if on) or "no mechanism"
    rates = [metrics[c][p]["success_rate"] for c in CONDITIONS for p in ("base", "posttrained")]
    lines = header("Actuation-aware post-training: base policy vs base + residual", synthetic, rates)
    lines += [
        f"Residual trained with {flags} (MC = motor constraints, ADR = aggressive randomization + relaxed",
        "terminations, PS = knee negative-power penalty). Both policies are evaluated on every clip of every",
        "expert motion with the same seeds, under the standard termination thresholds and, where ADR relaxes",
        "them in training, also under the relaxed ones (the paper's evaluation). Torque clipped = share",
        "of physics substeps in which the envelope cut some joint's PD torque (the policy asked for torque the",
        "motors do not have); knee braking = share of control steps with a knee braking beyond 150 W.",
        "",
        "| condition | policy " + METRICS_HEADER,
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for condition, label in CONDITIONS.items():
        for policy in ("base", "posttrained"):
            name = "base only" if policy == "base" else "base + residual"
            lines.append(f"| {label} | {name} " + metrics_cells(metrics[condition][policy]))
    if curve:
        first, last = curve[0], curve[-1]
        lines += [
            "",
            f"Training: {last['iteration']:.0f} iterations, {last['env_steps']:.0f} env steps; "
            f"mean return {first['return']:.3f} (first {first['iteration']:.0f} iterations) → {last['return']:.3f} "
            f"(last), episode {first['length_s']:.2f} → {last['length_s']:.2f} s.",
        ]
    return "\n".join(lines) + "\n"
