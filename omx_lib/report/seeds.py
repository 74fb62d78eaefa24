"""Table 1's students over DAgger seeds: each student's success and MPJPE on the three test sets as
the mean and spread over the runs of one configuration (runs that differ beyond `dagger.seed` are
separate rows), with every seed's own count, so a reader sees whether an ordering holds across seeds;
and the reruns of a seed beside its first run."""

from __future__ import annotations

import statistics
from dataclasses import dataclass

from omx_lib.report.common import header, mean_std
from omx_lib.report.table1 import SET_TITLES

SETS = ("full", "extreme", "unseen")
STUDENTS = ("mlp_unified", "flow")  # the policies a run's metrics/<student>.json hold


@dataclass(frozen=True)
class StudentRun:
    """One student's evaluation in one published chain run."""

    folder: str  # where the run was published (its README says where and when it ran)
    method: str  # Table 1's name of the method
    seed: int  # dagger.seed
    config: tuple[tuple[str, object], ...]  # the params its stages read, but dagger.seed (sorted)
    sets: dict  # reports/metrics/<policy>.json's "sets"


def group_runs(runs: list[StudentRun]) -> list[list[StudentRun]]:
    """Runs of one method and configuration, in first-seen order; each group's seeds in order."""
    groups: dict[tuple, list[StudentRun]] = {}
    for run in runs:
        groups.setdefault((run.method, run.config), []).append(run)
    return [sorted(g, key=lambda r: r.seed) for g in groups.values()]


def _differences(group: list[StudentRun], groups: list[list[StudentRun]]) -> str:
    """The group's params that another group of its method sets otherwise (empty where there is none)."""
    mine = dict(group[0].config)
    others = [dict(g[0].config) for g in groups if g[0].method == group[0].method and g is not group]
    keys = sorted({k for o in others for k in {*o, *mine} if o.get(k, "(unset)") != mine.get(k, "(unset)")})
    return ", ".join(f"`{k}: {mine.get(k, '(unset)')}`" for k in keys)


def _over_seeds(values: list[float]) -> str:
    """mean ± standard deviation (n - 1); the mean alone for one seed."""
    return mean_std(statistics.fmean(values), statistics.stdev(values) if len(values) > 1 else float("nan"), 1)


def _empty(group: list[StudentRun], set_name: str) -> bool:
    """Whether the set has no motion in the group's runs (the default library has no extreme expert)."""
    return any(g.sets[set_name]["over_episodes"] is None for g in group)


def _successes(stats: dict) -> str:
    """successes/episodes of one run's set."""
    return f"{round(stats['success_rate'] * stats['episodes'])}/{stats['episodes']}"


def _success(group: list[StudentRun], set_name: str) -> str:
    """Success (%) mean ± std over seeds, then each seed's successes/episodes; – for an empty set."""
    if _empty(group, set_name):
        return "–"
    stats = [g.sets[set_name]["over_episodes"] for g in group]
    counts = ", ".join(_successes(s) for s in stats)
    return f"{_over_seeds([100.0 * s['success_rate'] for s in stats])} ({counts})"


def _mpjpe(group: list[StudentRun], set_name: str) -> str:
    if _empty(group, set_name):
        return "–"
    return _over_seeds([g.sets[set_name]["over_episodes"]["mpjpe_mm"] for g in group])


def _overlap_lines(groups: list[list[StudentRun]]) -> list[str]:
    """Per set, whether the success ranges over seeds of the largest groups of two methods overlap."""
    by_method: dict[str, list[StudentRun]] = {}
    for g in groups:
        if len(g) > len(by_method.get(g[0].method, [])):
            by_method[g[0].method] = g
    if len(by_method) != 2:
        return []
    (a, ga), (b, gb) = by_method.items()
    lines = []
    for s in SETS:
        if _empty(ga, s) or _empty(gb, s):
            lines.append(f"- {SET_TITLES[s]}: no motion (an empty set).")
            continue
        ra, rb = ([r.sets[s]["over_episodes"]["success_rate"] for r in g] for g in (ga, gb))
        if min(ra) > max(rb) or min(rb) > max(ra):
            first, second = (a, b) if min(ra) > max(rb) else (b, a)
            lines.append(f"- {SET_TITLES[s]}: every seed of {first} succeeds more often than every seed of {second}.")
        else:
            lines.append(f"- {SET_TITLES[s]}: the success ranges over seeds of {a} ({len(ga)} seeds) and {b} ({len(gb)}) "
                         "overlap: no ordering of the two holds across seeds.")
    return lines


def _counts(run: StudentRun) -> str:
    """The run's successes/episodes on each non-empty set."""
    stats = {s: run.sets[s]["over_episodes"] for s in SETS}
    return ", ".join(f"{s} {_successes(v)}" for s, v in stats.items() if v)


def _rerun_lines(reruns: list[tuple[StudentRun, list[StudentRun]]]) -> list[str]:
    if not reruns:
        return []
    lines = ["Reruns: the same student, configuration and seed run again (each folder's README says on which machine).",
             "They are not in the means above; each line shows how far one seed's result moved between runs.", ""]
    lines += [f"- {a.method}, seed {a.seed}: " + "; ".join(f"`{r.folder}` {_counts(r)}" for r in [a, *again])
              for a, again in reruns]
    return [*lines, ""]


def students_over_seeds_markdown(
    runs: list[StudentRun], synthetic: bool, regenerate: str, reruns: list[tuple[StudentRun, list[StudentRun]]],
) -> str:
    groups = group_runs(runs)
    rates = [r.sets[s]["over_episodes"]["success_rate"] for r in runs for s in SETS if r.sets[s]["over_episodes"]]
    lines = header("Table 1's students over DAgger seeds", synthetic, rates)
    lines += [
        "Each row: one student and configuration, its runs differing only in `dagger.seed` (the DAgger rollouts'",
        "and the student's training seed); the evaluation is Table 1's, the same in every run. Success (%) and",
        "MPJPE (mm) over the set's episodes, as mean ± standard deviation (n − 1) over the seeds, each seed's",
        "successes/episodes in brackets. With 10 rollouts per clip one episode moves a one-clip set's rate by",
        "10 points: the spread over seeds, not one run, says whether a difference holds.",
        "Configuration: the params in which the row's runs differ from the method's other rows (`(unset)`: the",
        "run predates the key, and the code's default then applied).",
        "",
        "| method | configuration | seeds | " + " | ".join(f"{s} succ. (%) | {s} MPJPE" for s in SETS) + " |",
        "|" + "---|" * (3 + 2 * len(SETS)),
    ]
    for g in groups:
        seeds = ", ".join(str(r.seed) for r in g)
        cells = " | ".join(f"{_success(g, s)} | {_mpjpe(g, s)}" for s in SETS)
        lines.append(f"| {g[0].method} | {_differences(g, groups) or '–'} | {seeds} | {cells} |")
    lines += ["", *_overlap_lines(groups), "", *_rerun_lines(reruns),
              "Runs (each folder's README says where, when and at which commit it ran):", ""]
    lines += [f"- {g[0].method}, seed {r.seed}: `{r.folder}`" for g in groups for r in g]
    return "\n".join([*lines, "", f"Regenerate (on the CPU, from the run folders): `{regenerate}`", ""])
