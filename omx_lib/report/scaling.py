"""The paper's Q2 (fidelity-scalability trade-off) and Q3 (capacity scaling): tables of mean and
spread over seeds, and their figures, from reports/metrics/{scalability,capacity}/<point>.json."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

from omx_lib.io import write_atomic
from omx_lib.report.common import header, mean_std

METRIC_COLUMNS = ("success (%)", "MPJPE (mm)", "Δvel (mm/frame)", "Δacc (mm/frame²)")
METHOD_LABELS = {"flow": "flow student (DAgger)", "mlp_unified": "MLP student (DAgger)", "scratch": "from-scratch RL"}


def _mean_std(stat: dict, scale: float = 1.0, digits: int = 1) -> str:
    return mean_std(scale * stat["mean"], scale * stat["std"], digits)


def _metric_cells(stats: dict) -> str:
    """success (%) | MPJPE | Δvel | Δacc, each mean ± std over seeds."""
    return (
        f"{_mean_std(stats['success_rate'], 100.0)} | {_mean_std(stats['mpjpe_mm'])} | "
        f"{_mean_std(stats['dvel_mm_per_frame'], digits=2)} | {_mean_std(stats['dacc_mm_per_frame2'], digits=2)}"
    )


def _table(
    points: list[dict],
    lead_columns: list[str],
    lead: Callable[[dict, str], list[str]],
    trail_columns: list[str],
    trail: Callable[[dict, str], list[str]],
    parameters: bool = False,
) -> list[str]:
    """A row per point and method: the point's lead cells, the method (and its parameter count), the
    metrics (mean ± std over seeds), the trailing cells."""
    columns = [*lead_columns, "method", *(["parameters"] if parameters else []), *METRIC_COLUMNS, *trail_columns]
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for p in points:
        for method, stats in p["over_seeds"].items():
            count = [f"{round(stats['parameters']['mean']):,}"] if parameters else []
            cells = [*lead(p, method), METHOD_LABELS[method], *count, _metric_cells(stats), *trail(p, method)]
            lines.append("| " + " | ".join(cells) + " |")
    return lines


def _budget_lines(point: dict) -> list[str]:
    budget = point["budget"]
    dagger, distill = budget["distill"]["dagger"], budget["distill"]
    rows = dagger["rounds"] * dagger["steps_per_round"] * distill["num_envs"]
    return [
        f"Every run: seeds {budget['seeds']} (mean ± standard deviation over them, n − 1); students by DAgger, "
        f"{dagger['rounds']} rounds × {dagger['steps_per_round']} steps × {distill['num_envs']} worlds ({rows:,} labelled "
        f"states), {dagger['epochs']} epochs per round; from-scratch RL {budget['scratch_env_steps']:,} PPO env steps. "
        f"Evaluation: {point['evaluate']['rollouts']} rollouts per clip, Table 1's conditions (params `evaluate`).",
        "",
    ]


def _rates(points: list[dict]) -> list[float]:
    return [r["over_episodes"]["success_rate"] for p in points for r in p["runs"]]


def scalability_markdown(points: list[dict]) -> list[str]:
    """Q2: rows library size x method; `points` sorted by library size."""
    first = points[0]
    lines = [
        "## Q2: fidelity-scalability trade-off (`scalability@<size>`)",
        "",
        f"Each method trained on the first N expert motions (nested libraries), all evaluated on the same "
        f"first {len(first['eval_motions'])}: {', '.join(first['eval_motions'])}. The paper scales to its whole "
        "library and evaluates on its first 10 motions.",
        "",
        *_budget_lines(first),
    ]
    lines += _table(
        points, ["library size", "motions"], lambda p, _: [str(len(p["library"])), ", ".join(p["library"])],
        ["episodes per seed"], lambda p, m: [str(next(r["over_episodes"]["episodes"] for r in p["runs"] if r["method"] == m))],
    )  # fmt: skip
    return [*lines, "", "Figure: `reports/figures/scalability.png`.", ""]


def capacity_markdown(points: list[dict]) -> list[str]:
    """Q3: rows size x method; `points` sorted by the flow policy's parameter count."""
    first = points[0]
    lines = [
        "## Q3: capacity scaling (`capacity@<size>`)",
        "",
        f"Flow students of each size and MLP students with the same parameter count, trained on every expert "
        f"motion ({', '.join(first['library'])}) with the same data recipe and evaluated on them.",
        "",
        *_budget_lines(first),
    ]
    lines += _table(points, ["size"], lambda p, _: [p["point"]], [], lambda p, m: [], parameters=True)
    return [*lines, "", "Figure: `reports/figures/capacity.png`.", ""]


def scaling_markdown(scalability: list[dict], capacity: list[dict], synthetic: bool) -> str:
    lines = header("Scaling experiments: library size (Q2) and model capacity (Q3)", synthetic, _rates(scalability + capacity))
    lines += [
        "Small matched budgets (params `experiments`): a comparison here can flip with the budget; the spread over "
        "seeds says how far it holds at this one.",
        "",
    ]
    return "\n".join(lines + scalability_markdown(scalability) + capacity_markdown(capacity))


def _plot(ax, xs: list[float], stats: list[dict], scale: float, label: str) -> None:
    means = [scale * s["mean"] for s in stats]
    stds = [0.0 if math.isnan(s["std"]) else scale * s["std"] for s in stats]
    ax.errorbar(xs, means, yerr=stds, marker="o", capsize=3, label=label)


def scaling_figure(points: list[dict], x_of: Callable[[dict, str], float], xlabel: str, path: Path, log_x: bool = False) -> None:
    """Success and MPJPE (mean ± std over seeds) of each method against the points' x."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator, NullFormatter

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.2))
    methods = list(dict.fromkeys(m for p in points for m in p["over_seeds"]))
    for method in methods:
        mine = [p for p in points if method in p["over_seeds"]]
        xs = [x_of(p, method) for p in mine]
        _plot(axes[0], xs, [p["over_seeds"][method]["success_rate"] for p in mine], 100.0, METHOD_LABELS[method])
        _plot(axes[1], xs, [p["over_seeds"][method]["mpjpe_mm"] for p in mine], 1.0, METHOD_LABELS[method])
    axes[0].set_ylim(-3.0, 103.0)  # the whole range, so that an all-zero curve reads as failure
    for ax, ylabel in zip(axes, ("success (%)", "MPJPE (mm)"), strict=True):
        ax.set(xlabel=xlabel, ylabel=ylabel)
        if log_x:
            ax.set_xscale("log")
            ax.xaxis.set_minor_formatter(NullFormatter())
        else:
            ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    axes[0].legend()
    fig.tight_layout()
    write_atomic(path, lambda p: fig.savefig(p, format="png", dpi=120))
    plt.close(fig)
