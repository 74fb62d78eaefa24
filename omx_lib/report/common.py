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


def success_interval(success_rate: float, episodes: int, z: float = 1.96) -> tuple[float, float]:
    """Wilson score interval (95 % for z = 1.96) of a success rate measured over `episodes`
    episodes: 10/10 alone does not show a rate above 0.95 (its lower bound is 0.72)."""
    if episodes == 0:
        return float("nan"), float("nan")
    p, n = success_rate, episodes
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def success_cell(success_rate: float, episodes: int) -> str:
    """A table cell "rate (low-high)": the rate and its 95 % Wilson interval."""
    low, high = success_interval(success_rate, episodes)
    return f"{success_rate:.2f} ({low:.2f}-{high:.2f})"


def mean_std(mean: float, std: float, digits: int) -> str:
    """A table cell "mean ± std", the mean alone where the spread is undefined (NaN: one seed)."""
    spread = "" if math.isnan(std) else f" ± {std:.{digits}f}"
    return f"{mean:.{digits}f}{spread}"
