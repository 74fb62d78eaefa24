"""Difficulty report: a markdown table per motion and per set, and the standard-vs-extreme radar."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from omx_lib.motion.difficulty import SCORE_AXES, SCORE_LABELS

SYNTHETIC_NOTE = (
    "Motions under `data/raw/synthetic/` are **synthetic**: procedurally generated LAFAN1-skeleton BVH "
    "(`omx_lib/motion/synthetic.py`), not motion capture."
)


def set_means(records: list[dict]) -> dict[str, np.ndarray]:
    sets: dict[str, list[np.ndarray]] = {}
    for r in records:
        sets.setdefault(r["set"], []).append(np.array([r["scores"][k] for k in SCORE_AXES]))
    return {s: np.mean(v, axis=0) for s, v in sets.items()}


def difficulty_markdown(records: list[dict], synthetic: bool) -> str:
    head = "| " + " | ".join(SCORE_LABELS[k] for k in SCORE_AXES) + " |"
    rule = "|---" * (len(SCORE_AXES) + 2) + "|"
    lines = ["# Motion difficulty", ""]
    if synthetic:
        lines += [SYNTHETIC_NOTE, ""]
    lines += [
        'Six scores of the paper\'s appendix ("Motion Complexity Metrics"), each clamped to [0, 1]:',
        "ang = max torso angular speed / 20 rad/s, v = max joint speed / 20 rad/s, a = max joint acceleration / 200 rad/s²,",
        "com = max CoM vertical speed / 2 m/s, air = airborne ratio, sw = contact switches per second / 10.",
        "One glitch frame decides a peak, so the per-motion table adds robust companions: v p99 and a p99 = the",
        "99th percentile of joint speed and acceleration with the same divisors, and the glitch frames (peak",
        "joint acceleration above 3x the motion's 99th percentile and 200 rad/s²). The radar shows the paper's scores.",
        "",
        "## Per set (mean over motions)",
        "",
        "| set | motions " + head,
        rule,
    ]
    means = set_means(records)
    counts = {s: sum(r["set"] == s for r in records) for s in means}
    for s, v in means.items():
        lines.append(f"| {s} | {counts[s]} | " + " | ".join(f"{x:.3f}" for x in v) + " |")
    lines += ["", "## Per motion", "", "| motion | set " + head + " v p99 | a p99 | glitch frames |", rule + "---|---|---|"]
    for r in records:
        robust = [f"{r['scores'].get(k, float('nan')):.3f}" for k in ("v_p99", "a_p99")]
        robust.append(str(len(r["metrics"].get("glitch_frames", []))))
        cells = [f"{r['scores'][k]:.3f}" for k in SCORE_AXES] + robust
        lines.append(f"| {r['motion']} | {r['set']} | " + " | ".join(cells) + " |")
    lines += ["", "![difficulty radar](figures/difficulty_radar.png)", ""]
    return "\n".join(lines)


def radar_figure(records: list[dict], path: Path, title: str) -> None:
    """Mean score per set on a radar, like the paper's Fig. 1a; saved as PNG at `path`."""
    means = set_means(records)
    angles = np.linspace(0, 2 * np.pi, len(SCORE_AXES), endpoint=False)
    fig = plt.figure(figsize=(5.5, 5.5))
    ax = fig.add_subplot(polar=True)
    for s, v in means.items():
        ax.plot(np.r_[angles, angles[:1]], np.r_[v, v[:1]], label=f"{s} (n={sum(r['set'] == s for r in records)})")
        ax.fill(np.r_[angles, angles[:1]], np.r_[v, v[:1]], alpha=0.15)
    ax.set_xticks(angles, [SCORE_LABELS[k] for k in SCORE_AXES], fontsize=8)
    ax.set_ylim(0, 1)
    ax.set_rlabel_position(30)  # between the first two axes, clear of their labels
    ax.set_title(title, fontsize=10)
    ax.legend(loc="lower left", bbox_to_anchor=(-0.15, -0.15), fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
