"""Post-training ablation report (paper Table 4) from the recorded experiments (reports/ablation/*.json).

Experiments named `<variant>-seed<N>` whose params differ only in `seed` are one variant: its row
gives the mean ± standard deviation (n - 1) over their seeds."""

from __future__ import annotations

import math
import re
import statistics

from omx_lib.errors import InputError
from omx_lib.report.common import header, mean_std

CONDITION = "aggressive"
SEED_SUFFIX = re.compile(r"-seed\d+$")
# metric key, column, scale, digits
COLUMNS = (
    ("success_rate", "success (%)", 100.0, 1),
    ("mpjpe_mm", "MPJPE (mm)", 1.0, 1),
    ("dvel_mm_per_frame", "Δvel (mm/frame)", 1.0, 2),
    ("dacc_mm_per_frame2", "Δacc (mm/frame²)", 1.0, 2),
    ("torque_clipped_share", "torque clipped (% substeps)", 100.0, 2),
    ("knee_braking_share", "knee braking (% steps)", 100.0, 2),
)

Run = tuple[str, dict, dict, str]  # experiment name, posttrain params, residual metrics.json, commit


def variants(runs: list[Run]) -> dict[str, list[Run]]:
    """Runs grouped by variant (the name without its -seed<N>), in first-seen order; raises
    InputError, naming the record, where runs of one variant differ in more than the seed."""
    groups: dict[str, list[Run]] = {}
    for run in runs:
        groups.setdefault(SEED_SUFFIX.sub("", run[0]), []).append(run)
    for members in groups.values():
        first = {k: v for k, v in members[0][1].items() if k != "seed"}
        for name, params, _, _ in members[1:]:
            if {k: v for k, v in params.items() if k != "seed"} != first:
                raise InputError(f"reports/ablation/{name}.json", f"params differ from {members[0][0]}'s beyond the seed")
    return groups


def table_order(runs: list[Run]) -> list[Run]:
    """The paper's order: fewer mechanisms first, then by name."""
    return sorted(runs, key=lambda r: (sum(bool(r[1].get(k)) for k in ("mc", "adr", "ps")), r[0]))


def _cells(metrics: list[dict]) -> str:
    """The metric columns as mean ± std over `metrics` (one dict per seed), then episodes per seed."""
    cells = []
    for key, _, scale, digits in COLUMNS:
        values = [scale * m[key] for m in metrics]
        std = statistics.stdev(values) if len(values) > 1 else math.nan
        cells.append(mean_std(statistics.fmean(values), std, digits))
    episodes = sorted({f"{m['episodes']:.0f}" for m in metrics})
    return "| " + " | ".join([*cells, "/".join(episodes)]) + " |"


CPU_RECORDS = ("Each row is rendered from `reports/ablation/<experiment>.json` (written by",
               "`bash tools/ablation.sh`); the commit is the one the experiment ran on.")


def ablation_markdown(runs: list[Run], synthetic: bool, records: tuple[str, ...] = CPU_RECORDS) -> str:
    """`runs` in table order (see `variants` for the seeds' grouping); `records`: the caption's lines on
    where the rows come from."""
    rates = [m[CONDITION][p]["success_rate"] for _, _, m, _ in runs for p in ("base", "posttrained")]
    lines = header("Post-training ablation (paper Table 4)", synthetic, rates)
    lines += [
        "Every row is evaluated under the actuator model and the aggressive randomization (standard termination",
        "thresholds), on every clip of the expert motions; within one seed every variant and the base policy",
        "play the same episodes. `None` is the flow base policy alone (from the first variant with that",
        "actuator: an identified actuator is another plant, so its runs get their own base row), the others",
        "base + residual trained with the named mechanisms: MC = motor constraints (torque-speed envelope,",
        "friction), ADR = aggressive randomization + relaxed terminations, PS = knee negative-power penalty.",
        "Clipped = share of physics substeps in which the envelope cut some joint's PD torque; knee braking =",
        "share of control steps with a knee braking beyond 150 W. Each cell is the mean ± standard deviation",
        "(n - 1) over the variant's seeds (`posttrain.seed`: the residual's training and the evaluation",
        f"episodes). {records[0]}",
        *records[1:],
        "",
        "| variant | commit | seeds | " + " | ".join(c for _, c, _, _ in COLUMNS) + " | episodes per seed |",
        "|---" * (len(COLUMNS) + 4) + "|",
    ]
    based: dict[str, str] = {}  # actuator -> the cells of its last None row
    rebased = False
    for variant, members in variants(runs).items():
        params = members[0][1]
        actuator = params.get("actuator", "nominal")
        suffix = "" if actuator == "nominal" else f", {actuator} actuator"
        commits = ", ".join(dict.fromkeys(c for *_, c in members))
        seeds = ", ".join(str(p.get("seed", 0)) for _, p, _, _ in members)
        base = _cells([m[CONDITION]["base"] for _, _, m, _ in members])
        if based.get(actuator) != base:  # a variant of another base policy gets its own None row
            rebased |= actuator in based
            based[actuator] = base
            lines.append(f"| None (base only{suffix}) | {commits} | {seeds} " + base)
        flags = "+".join(k.upper() for k in ("mc", "adr", "ps") if params.get(k)) or "residual, no mechanism"
        posttrained = [m[CONDITION]["posttrained"] for _, _, m, _ in members]
        lines.append(f"| {variant} ({flags}{suffix}) | {commits} | {seeds} " + _cells(posttrained))
    if not runs:
        lines.append("| (no experiments recorded: run `bash tools/ablation.sh`) |" + " |" * (len(COLUMNS) + 3))
    if rebased:
        lines += ["", "Not every variant post-trained the same base policy (each GPU session distills its own flow "
                  "student): a variant is compared with the `None` row above it, whose base it trained on."]
    return "\n".join(lines) + "\n"
