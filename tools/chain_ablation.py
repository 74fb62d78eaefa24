"""Table 4 (post-training ablation) from rows the GPU chain ran and tools/publish_chain.py published.

Each `--runs` folder holds the params the chain ran with (`params.yaml`), the residual's metrics
(`models/residual/metrics.json`) and where it ran (`provenance.json`). Its row is the variant of
profiles/ablation.yaml whose posttrain flags its params hold (run with `--overlay
profiles/ablation.yaml:<row>`; the profile's own flags are the full row), with its `posttrain.seed`.
Rows of different sessions post-trained different flow students: each follows its own base row.

    python tools/chain_ablation.py --runs reports/gpu_chain --out reports/gpu_ablation.md
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

import yaml

from omx_lib.errors import InputError
from omx_lib.io import write_text
from omx_lib.report.ablation import ablation_markdown, table_order
from pipeline.common import experts_are_synthetic, main_guard

ROOT = Path(__file__).resolve().parent.parent
ROWS = ROOT / "profiles" / "ablation.yaml"


def row_name(posttrain: dict, rows: dict[str, dict]) -> str | None:
    """The ablation row whose every posttrain flag `posttrain` holds (None: no row of the table)."""
    for name, flags in rows.items():
        if all(posttrain.get(key.removeprefix("posttrain.")) == value for key, value in flags.items()):
            return name
    return None


def read_run(folder: Path, rows: dict[str, dict]) -> tuple[tuple[str, dict, dict, str], dict, dict]:
    """The folder's ablation run (name, posttrain params, residual metrics, commit), params and provenance."""
    needed = {name: folder / name for name in ("params.yaml", "models/residual/metrics.json", "provenance.json")}
    for path in needed.values():
        if not path.is_file():
            raise InputError(path, "missing: not a chain folder published by tools/publish_chain.py with posttrain")
    params = yaml.safe_load(needed["params.yaml"].read_text())
    posttrain = params.get("posttrain") if isinstance(params, dict) else None
    if not isinstance(posttrain, dict):
        raise InputError(needed["params.yaml"], "has no 'posttrain' section")
    name = row_name(posttrain, rows)
    if name is None:
        raise InputError(needed["params.yaml"], f"posttrain flags match no row of {ROWS.name} ({sorted(rows)})")
    metrics = json.loads(needed["models/residual/metrics.json"].read_text())
    provenance = json.loads(needed["provenance.json"].read_text())
    return (f"{name}-seed{posttrain.get('seed', 0)}", posttrain, metrics, provenance["commit"]), params, provenance


def trained(folder: Path) -> tuple[int, int]:
    """The residual's PPO iterations and env steps: the last row of its training curve."""
    curve = folder / "models" / "residual" / "curve.csv"
    if not curve.is_file():
        raise InputError(curve, "missing: not a chain folder published by tools/publish_chain.py with posttrain")
    rows = list(csv.DictReader(curve.read_text().splitlines()))
    if not rows or not {"iteration", "env_steps"} <= rows[-1].keys():
        raise InputError(curve, "has no iteration and env_steps rows")
    return int(rows[-1]["iteration"]), int(rows[-1]["env_steps"])


def training_lines(folders: list[Path]) -> tuple[str, ...]:
    """The caption's account of each row's training budget, and whether the rows' budgets differ."""
    budgets = [trained(f) for f in folders]
    each = "; ".join(f"`{f}` {i} ({s / 1e6:.1f} M env steps)" for f, (i, s) in zip(folders, budgets, strict=True))
    lines = (f"Residual PPO iterations per folder (its `models/residual/curve.csv`): {each}.",)
    if len({i for i, _ in budgets}) > 1:
        lines += ("The rows trained different numbers of iterations (a time budget, `posttrain.max_train_minutes`, "
                  "stops a slower env sooner): they differ in training as well as in their flags.",)  # fmt: skip
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=Path, nargs="+", required=True)
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    rows = yaml.safe_load(ROWS.read_text())["variants"]
    read = [read_run(folder, rows) for folder in args.runs]
    names = [run[0] for run, _, _ in read]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise InputError(args.runs[names.index(twice[0], names.index(twice[0]) + 1)], f"{twice[0]}: the same row and seed twice")
    synthetic = any(experts_are_synthetic(params) for _, params, _ in read)
    where = "; ".join(f"`{f}`: {run[0]}, {p['machine']}, {p['date']}" for f, (run, _, p) in zip(args.runs, read, strict=True))
    records = ("Each row is rendered from a chain folder published by `tools/publish_chain.py` (`tools/chain_ablation.py`",
               f"--runs {' '.join(str(f) for f in args.runs)}); the commit is the folder's `provenance.json`'s.",
               f"Measured on a GPU (the numbers regenerable only there, this table from the folders anywhere): {where}.",
               *training_lines(args.runs))
    write_text(args.out, ablation_markdown(table_order([run for run, _, _ in read]), synthetic, records))
    print(f"wrote {args.out} from {len(read)} runs")


if __name__ == "__main__":
    main_guard(main)
