"""Table 1's students over DAgger seeds, from chain runs published by tools/publish_chain.py.

Each `--runs` folder holds the params a chain ran with (`params.yaml`) and its students' evaluations
(`metrics/<flow|mlp_unified>.json`). Runs whose distillation, evaluation and expert params differ only
in `dagger.seed` are one row: mean ± spread over their seeds; runs that differ beyond it are rows of their own.
A run of a configuration and seed given before (the same params run again, e.g. on another card) is not
counted again: it is listed beside the first, to show how far one seed's result moves between runs.

    python tools/seeds_report.py --runs reports/gpu_chain reports/gpu_chain_seed1 reports/gpu_chain_seed2 reports/gpu \
        --out reports/gpu_students_over_seeds.md
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import yaml

from omx_lib.errors import InputError
from omx_lib.io import write_text
from omx_lib.report.seeds import STUDENTS, StudentRun, students_over_seeds_markdown
from pipeline.common import experts_are_synthetic, main_guard

ROOT = Path(__file__).resolve().parent.parent
# The params sections a student's result depends on: those of dvc.yaml's distill and evaluate stages,
# and the experts' (they teach it).
STAGES_READ = ("train_expert", "distill", "evaluate")


def _flat(node: object, prefix: str) -> dict[str, object]:
    if not isinstance(node, dict):
        return {prefix: node}
    return {k: v for key, value in node.items() for k, v in _flat(value, f"{prefix}.{key}").items()}


def student_config(params: dict, sections: list[str]) -> tuple[tuple[str, object], ...]:
    """The params of `sections`, dotted and sorted, without dagger.seed."""
    flat = {k: v for s in sections for k, v in _flat(params.get(s), s).items()}
    flat.pop("dagger.seed", None)
    return tuple(sorted((k, json.dumps(v, sort_keys=True)) for k, v in flat.items()))


Reruns = list[tuple[StudentRun, list[StudentRun]]]  # a counted run, and the runs that repeated it


def read_runs(folders: list[Path], sections: list[str]) -> tuple[list[StudentRun], Reruns, bool]:
    """The students' runs in `folders`, each configuration's seed counted once (its first run); each counted
    seed's reruns, beside the run they repeat; and whether any folder's experts learned synthetic motions."""
    runs, synthetic = [], False
    for folder in folders:
        params_file = folder / "params.yaml"
        if not params_file.is_file():
            raise InputError(params_file, "missing: not a chain folder published by tools/publish_chain.py")
        params = yaml.safe_load(params_file.read_text())
        if not isinstance(params, dict) or not isinstance(params.get("dagger"), dict):
            raise InputError(params_file, "has no 'dagger' section")
        synthetic |= experts_are_synthetic(params)
        found = [p for p in STUDENTS if (folder / "metrics" / f"{p}.json").is_file()]
        if not found:
            raise InputError(folder / "metrics", f"holds none of {[f'{p}.json' for p in STUDENTS]}")
        for policy in found:
            metrics_file = folder / "metrics" / f"{policy}.json"
            metrics = json.loads(metrics_file.read_text())
            if not all(s in metrics.get("sets", {}) for s in ("full", "extreme", "unseen")):
                raise InputError(metrics_file, "lacks one of the sets full, extreme, unseen")
            runs.append(StudentRun(str(folder), metrics["method"], int(params["dagger"].get("seed", 0)),
                                   student_config(params, sections), metrics["sets"]))
    seen: dict[tuple, list[StudentRun]] = {}
    for run in runs:
        same = seen.setdefault((run.method, run.config, run.seed), [])
        twice = next((r for r in same if r.sets == run.sets), None)
        if twice:  # one run published twice: it would count as a rerun that agrees
            raise InputError(run.folder, f"{run.method}: the same configuration, seed {run.seed} and evaluation "
                                         f"as {twice.folder}")
        same.append(run)
    counted = [same[0] for same in seen.values()]
    reruns = [(same[0], same[1:]) for same in seen.values() if len(same) > 1]
    return counted, reruns, synthetic


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=Path, nargs="+", required=True)
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    stages = yaml.safe_load((ROOT / "dvc.yaml").read_text())["stages"]
    sections = list(dict.fromkeys(p for s in STAGES_READ for p in stages[s].get("do", stages[s]).get("params", [])
                                  if isinstance(p, str)))  # fmt: skip
    runs, reruns, synthetic = read_runs(args.runs, sections)
    shown = lambda p: str(p.resolve().relative_to(ROOT)) if p.resolve().is_relative_to(ROOT) else str(p)  # noqa: E731
    command = f"python tools/seeds_report.py --runs {' '.join(shown(f) for f in args.runs)} --out {shown(args.out)}"
    write_text(args.out, students_over_seeds_markdown(runs, synthetic, command, reruns))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main_guard(main)
