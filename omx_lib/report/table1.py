"""Table 1 (paper Sec. "Scalable high-fidelity tracking"): the four methods on the three test sets,
the paper's own numbers beside them as reference rows."""

from __future__ import annotations

import math

from omx_lib.eval.test_sets import TEST_SETS
from omx_lib.report.common import header, success_interval

# The paper's Table 1 (LaFAN1+XtremeMotion / XtremeMotion / unseen AMASS clips): MPJPE (mm), Δvel,
# Δacc, success (%); the unseen set has MPJPE and success only.
PAPER_TABLE1: dict[str, dict[str, tuple[float, ...]]] = {
    "From-scratch RL": {"full": (47.95, 10.03, 3.27, 82.95), "extreme": (54.19, 14.04, 4.04, 79.45), "unseen": (56.87, 85.29)},
    "Specialist→Unified MLP": {
        "full": (33.35, 6.70, 2.11, 94.91),
        "extreme": (43.43, 11.38, 2.51, 89.22),
        "unseen": (58.94, 85.95),
    },
    "OmniXtreme (pretrain only)": {
        "full": (32.65, 6.34, 2.04, 97.17),
        "extreme": (37.11, 10.46, 2.39, 95.16),
        "unseen": (56.25, 89.23),
    },
    "OmniXtreme (pretrain + post-train)": {
        "full": (30.93, 6.19, 2.13, 98.54),
        "extreme": (36.17, 9.94, 2.58, 95.64),
        "unseen": (56.05, 89.54),
    },
}
SET_TITLES = {
    "full": "full (all training motions)",
    "extreme": "extreme (training motions of set extreme)",
    "unseen": "unseen (held out)",
}


def _fmt(v: float | None, digits: int) -> str:
    return "–" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def _cells(agg: dict | None, unseen: bool) -> list[str]:
    if agg is None:
        return ["–"] * (2 if unseen else 4)
    low, high = success_interval(agg["success_rate"], agg["episodes"])
    count = f"{round(agg['success_rate'] * agg['episodes'])}/{agg['episodes']}"
    succ = _fmt(100.0 * agg["success_rate"], 1) + f" ({count}; {100 * low:.0f}-{100 * high:.0f})"
    if unseen:
        return [_fmt(agg["mpjpe_mm"], 2), succ]
    return [_fmt(agg["mpjpe_mm"], 2), _fmt(agg["dvel_mm_per_frame"], 2), _fmt(agg["dacc_mm_per_frame2"], 2), succ]


def table1_markdown(evals: dict[str, dict], scratch_budget: dict, synthetic: bool, videos: list[str]) -> str:
    """`evals`: policy -> reports/metrics/<policy>.json; `scratch_budget`: models/scratch/metrics.json."""
    rates = [
        e["sets"][s]["over_episodes"]["success_rate"] for e in evals.values() for s in TEST_SETS if e["sets"][s]["over_episodes"]
    ]
    lines = header("Table 1: scalable tracking on three test sets", synthetic, rates)
    first = next(iter(evals.values()))
    sets = {s: first["sets"][s]["motions"] for s in TEST_SETS}
    ev = first["evaluate"]
    condition = "the actuator model" if ev["actuator_model"] else "ideal PD servos"
    lines += [
        f"Every method in the same conditions: {ev['rollouts']} rollouts of every 10 s clip of each motion, seed {ev['seed']},",
        f"the training observation noise and base randomization, the paper's termination thresholds, {condition};",
        "every episode counts. Metrics are averaged over the set's episodes (the paper's protocol); success is",
        "the share of episodes that reached the clip's end (successes/episodes; its 95 % Wilson interval in %:",
        "two methods whose intervals do not overlap differ beyond the noise of this many episodes).",
        "Each method is one training run (one seed), so the intervals leave out the spread over training seeds:",
        "`bash tools/students_seeds.sh` measures the students' over DAgger seeds (`reports/students_over_seeds.md`);",
        "for chains run on a GPU, `tools/seeds_report.py` compares their published runs (`reports/gpu_students_over_seeds.md`).",
        "Per-episode rows: `reports/metrics/<policy>.parquet`.",
        "",
    ]
    for s in TEST_SETS:
        lines.append(
            f"- **{SET_TITLES[s]}**: {', '.join(sets[s]) if sets[s] else 'no motion (an empty set: its columns show –)'}"
        )
    budget, experts = scratch_budget["env_steps"], scratch_budget["experts_env_steps"]
    lines += [
        "",
        f"The from-scratch baseline trained for {budget:,} env steps over all training motions at once; the experts the",
        f"students learned from trained for {experts:,} in all ({budget / max(experts, 1):.2%} of it"
        + (": not the paper's matched budget, so its row is no comparison)." if budget < experts else ")."),
        "",
        "| method | full MPJPE | Δvel | Δacc | Succ. (%) | extreme MPJPE | Δvel | Δacc | Succ. (%) | unseen MPJPE | Succ. (%) |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for e in evals.values():
        cells = [c for s in TEST_SETS for c in _cells(e["sets"][s]["over_episodes"], s == "unseen")]
        lines.append(f"| {e['method']} | " + " | ".join(cells) + " |")
    for method, paper in PAPER_TABLE1.items():
        cells = [_fmt(v, 2) for s in TEST_SETS for v in paper[s]]
        lines.append(f"| *paper: {method}* | " + " | ".join(cells) + " |")
    lines += [
        "",
        "Rows in italics are the paper's Table 1 (its LaFAN1 + XtremeMotion library, H100-scale training): reference",
        "values, not measured here. Units: MPJPE mm, Δvel mm/frame, Δacc mm/frame².",
        "",
        "## Per motion",
        "",
        "| motion | set | " + " | ".join(e["method"] for e in evals.values()) + " |",
        "|---|---|" + "---|" * len(evals),
    ]
    for m in dict.fromkeys(sets["full"] + sets["unseen"]):
        label = "unseen" if m in sets["unseen"] else ("extreme" if m in sets["extreme"] else "full")
        cells = [f"{e['motions'][m]['success_rate']:.0%} / {e['motions'][m]['mpjpe_mm']:.1f} mm" for e in evals.values()]
        lines.append(f"| {m} | {label} | " + " | ".join(cells) + " |")
    lines += ["", "Cells: success / MPJPE over the motion's episodes."]
    if videos:
        lines += ["", "## Rollout videos", ""] + [f"- [{v}](videos/{v})" for v in videos]
    return "\n".join(lines) + "\n"
