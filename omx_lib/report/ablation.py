"""Post-training ablation report (paper Table 4) from `dvc exp show --json`."""

from __future__ import annotations

from collections.abc import Iterator

from omx_lib.report.experts import SYNTHETIC_CAPTION
from omx_lib.report.posttrain import METRICS_HEADER, metrics_cells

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


CONDITION = "aggressive"


def ablation_markdown(runs: list[tuple[str, dict, dict]], synthetic: bool) -> str:
    lines = ["# Post-training ablation (paper Table 4)", ""]
    if synthetic:
        lines += [SYNTHETIC_CAPTION, ""]
    lines += [
        "Every row is evaluated under the actuator model and the aggressive randomization (standard termination",
        "thresholds), on every clip of the expert motions with the same seeds; `None` is the flow base policy",
        "alone (from the first experiment with that actuator: an identified actuator is another plant, so its",
        "runs get their own base row), the others base + residual trained with the named mechanisms: MC = motor",
        "constraints (torque-speed envelope, friction), ADR = aggressive randomization + relaxed terminations,",
        "PS = knee negative-power penalty. Clipped = share of physics substeps in which the envelope cut some",
        "joint's PD torque; knee braking = share of control steps with a knee braking beyond 150 W.",
        "",
        "| variant " + METRICS_HEADER,
        "|---|---|---|---|---|---|---|---|",
    ]
    based: set[str] = set()
    for name, params, metrics in runs:
        actuator = params.get("actuator", "nominal")
        suffix = "" if actuator == "nominal" else f", {actuator} actuator"
        if actuator not in based:
            based.add(actuator)
            lines.append(f"| None (base only{suffix}) " + metrics_cells(metrics[CONDITION]["base"]))
        flags = "+".join(k.upper() for k in ("mc", "adr", "ps") if params.get(k)) or "residual, no mechanism"
        lines.append(f"| {name} ({flags}{suffix}) " + metrics_cells(metrics[CONDITION]["posttrained"]))
    if not runs:
        lines.append("| (no experiments: run `bash tools/ablation.sh`) | | | | | | | |")
    return "\n".join(lines) + "\n"
