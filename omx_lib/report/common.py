"""What every report says at its top: synthetic inputs, and when no policy succeeds."""

from __future__ import annotations

import math

SYNTHETIC_CAPTION = "Motions are from the **synthetic** default library unless their source says otherwise."


def all_fail_banner(success_rates: list[float]) -> list[str]:
    """Lines for the top of a report whose policies all fail every episode (none if any succeeds, or
    if it has no policy yet): its tracking numbers then describe falls, not tracking, and no
    comparison in it is a result."""
    if not success_rates or max(success_rates) > 0.0:
        return []
    return [
        "> **Every policy in this report fails every evaluation episode** (success 0). The tracking errors",
        "> below are those of robots that fall within the first second: they compare failures, not",
        "> tracking quality, and no ranking in this table is a result.",
        "",
    ]


def header(title: str, synthetic: bool, success_rates: list[float]) -> list[str]:
    lines = [f"# {title}", "", *all_fail_banner(success_rates)]
    return lines + ([SYNTHETIC_CAPTION, ""] if synthetic else [])


def mean_std(mean: float, std: float, digits: int) -> str:
    """A table cell "mean ± std", the mean alone where the spread is undefined (NaN: one seed)."""
    spread = "" if math.isnan(std) else f" ± {std:.{digits}f}"
    return f"{mean:.{digits}f}{spread}"
