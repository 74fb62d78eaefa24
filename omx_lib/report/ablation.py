"""Post-training ablation report (paper Table 4) from `dvc exp show --json`."""

from __future__ import annotations

from collections.abc import Iterator

from omx_lib.report.experts import SYNTHETIC_CAPTION

METRICS_FILE = "models/residual/metrics.json"


def experiments(exp_show: object, inside: bool = False) -> Iterator[tuple[str, dict, dict]]:
    """(name, posttrain params, residual metrics) of every named experiment in `dvc exp show --json`
    (the records under an "experiments" key; the baseline commits themselves are not experiments)."""
    if isinstance(exp_show, list):
        for item in exp_show:
            yield from experiments(item, inside)
    elif isinstance(exp_show, dict):
        data = exp_show.get("data")
        if inside and exp_show.get("name") and isinstance(data, dict) and METRICS_FILE in (data.get("metrics") or {}):
            params = data["params"]["params.yaml"]["data"]["posttrain"]
            yield exp_show["name"], params, data["metrics"][METRICS_FILE]["data"]
        for key, value in exp_show.items():
            if isinstance(value, list | dict):
                yield from experiments(value, inside or key == "experiments")


def _row(label: str, m: dict) -> str:
    return (
        f"| {label} | {m['success_rate']:.2f} | {m['mpjpe_mm']:.1f} | {100 * m['torque_clipped_share']:.1f} "
        f"| {100 * m['knee_braking_share']:.2f} | {m['episodes']:.0f} |"
    )


def ablation_markdown(runs: list[tuple[str, dict, dict]], synthetic: bool) -> str:
    lines = ["# Post-training ablation (paper Table 4)", ""]
    if synthetic:
        lines += [SYNTHETIC_CAPTION, ""]
    lines += [
        "Every row is evaluated under the actuator model and the aggressive randomization, on every clip of",
        "the expert motions with the same seeds; `None` is the flow base policy alone (from the first",
        "experiment's evaluation), the others base + residual trained with the named mechanisms: MC = motor",
        "constraints (torque-speed envelope, friction), ADR = aggressive randomization + relaxed terminations,",
        "PS = knee negative-power penalty. Clipped = share of physics substeps in which the envelope cut some",
        "joint's PD torque; knee braking = share of control steps with a knee braking beyond 150 W.",
        "",
        "| variant | success | MPJPE (mm) | torque clipped (% substeps) | knee braking (% steps) | episodes |",
        "|---|---|---|---|---|---|",
    ]
    if runs:
        lines.append(_row("None (base only)", runs[0][2]["base"]))
    for name, params, metrics in runs:
        flags = "+".join(k.upper() for k in ("mc", "adr", "ps") if params.get(k)) or "residual, no mechanism"
        lines.append(_row(f"{name} ({flags})", metrics["posttrained"]))
    if not runs:
        lines.append("| (no experiments: run `bash tools/ablation.sh`) | | | | | |")
    return "\n".join(lines) + "\n"
