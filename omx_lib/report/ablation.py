"""Post-training ablation report (paper Table 4) from the recorded experiments (reports/ablation/*.json)."""

from __future__ import annotations

from omx_lib.report.common import header
from omx_lib.report.posttrain import METRICS_HEADER, metrics_cells

CONDITION = "aggressive"


def ablation_markdown(runs: list[tuple[str, dict, dict, str]], synthetic: bool) -> str:
    """`runs`: (experiment name, posttrain params, residual metrics.json, commit), in table order."""
    rates = [m[CONDITION][p]["success_rate"] for _, _, m, _ in runs for p in ("base", "posttrained")]
    lines = header("Post-training ablation (paper Table 4)", synthetic, rates)
    lines += [
        "Every row is evaluated under the actuator model and the aggressive randomization (standard termination",
        "thresholds), on every clip of the expert motions with the same seeds; `None` is the flow base policy",
        "alone (from the first experiment with that actuator: an identified actuator is another plant, so its",
        "runs get their own base row), the others base + residual trained with the named mechanisms: MC = motor",
        "constraints (torque-speed envelope, friction), ADR = aggressive randomization + relaxed terminations,",
        "PS = knee negative-power penalty. Clipped = share of physics substeps in which the envelope cut some",
        "joint's PD torque; knee braking = share of control steps with a knee braking beyond 150 W. Each row is",
        "rendered from `reports/ablation/<experiment>.json` (written by `bash tools/ablation.sh`); the commit is",
        "the one the experiment ran on.",
        "",
        "| variant | commit " + METRICS_HEADER,
        "|---|---|---|---|---|---|---|---|---|",
    ]
    based: set[str] = set()
    for name, params, metrics, commit in runs:
        actuator = params.get("actuator", "nominal")
        suffix = "" if actuator == "nominal" else f", {actuator} actuator"
        if actuator not in based:
            based.add(actuator)
            lines.append(f"| None (base only{suffix}) | {commit} " + metrics_cells(metrics[CONDITION]["base"]))
        flags = "+".join(k.upper() for k in ("mc", "adr", "ps") if params.get(k)) or "residual, no mechanism"
        lines.append(f"| {name} ({flags}{suffix}) | {commit} " + metrics_cells(metrics[CONDITION]["posttrained"]))
    if not runs:
        lines.append("| (no experiments recorded: run `bash tools/ablation.sh`) | | | | | | | | |")
    return "\n".join(lines) + "\n"
