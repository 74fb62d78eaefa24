"""Expert report: tracking metrics of each per-motion PPO expert."""

from __future__ import annotations

from omx_lib.report.common import header, success_cell


def experts_markdown(records: list[dict], synthetic: bool) -> str:
    lines = header("Tracking experts", synthetic, [r["success_rate"] for r in records])
    rollouts = sorted({r["episodes"] // max(r["clips"], 1) for r in records})
    lines += [
        "One PPO expert per motion (rsl-rl, actor/critic MLP [512, 256, 128]), evaluated on every 10 s clip of",
        f"its motion with {' / '.join(map(str, rollouts))} rollouts under the training noise and base randomization;",
        "success = the episode ran to its time-out under the training terminations. MPJPE is root-relative after",
        "torso alignment.",
        "Success: the share of episodes, and in brackets its 95 % Wilson score interval over the episodes.",
        "",
        "| motion | source | iterations | env steps | success | MPJPE (mm) | Δvel (mm/frame) | Δacc (mm/frame²) | episodes |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in records:
        lines.append(
            f"| {r['motion']} | {r.get('source', 'trained')} | {r['iterations']} | {r['env_steps']:,} "
            f"| {success_cell(r['success_rate'], r['episodes'])} | {r['mpjpe_mm']:.1f} | {r['dvel_mm_per_frame']:.2f} "
            f"| {r['dacc_mm_per_frame2']:.2f} | {r['episodes']} |"
        )
    return "\n".join(lines + _shipped_notes(records)) + "\n"


def _shipped_notes(records: list[dict]) -> list[str]:
    """Where each shipped expert was trained, and how the current env differs from its training env
    (the numbers above are measured under the current env)."""
    shipped = [r for r in records if r.get("source") == "shipped"]
    if not shipped:
        return []
    lines = ["", "Shipped experts (`models/shipped_experts/`; `expert.source: train` retrains them here):", ""]
    for r in shipped:
        changes = r.get("env_changes") or []
        differs = f" **Trained under another env**: {'; '.join(changes)}." if changes else " Trained under the current env."
        lines.append(f"- {r['motion']}: {r['shipped']}.{differs}")
    return lines
