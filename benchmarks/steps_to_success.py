"""Steps-to-success table of GPU expert runs, from the curves and timings they brought back.

    .venv/bin/python benchmarks/steps_to_success.py benchmarks/gpu_logs/2026-12-21_h200_steps_to_success \
        --runs walk walk-prior_on walk-no_adaptive walk-curriculum_on walk-init_std_1 jump jump-prior_on \
        --solo-steps-per-s 219000

Each run `<prefix>_<run>.curve.csv` (the stage's curve.csv: one row per logged iteration) and
`<prefix>_<run>.timing.json` (its `row_wall_s` and the stage's final `metrics`). Training success is the
share of training episodes (random start phases) that reach their end; a share counts as reached when
three logged rows in a row are at or above it (`omx_lib.train.progress.steps_to_success`). The wall
times are those of the runs as they ran, several processes sharing one GPU; `--solo-steps-per-s` (the
rate of one process alone on the same GPU, read from its log) converts env steps into the minutes one
process alone would have needed, an estimate printed as such.
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

from omx_lib.train.progress import steps_to_success


def cell(reached: dict | None, solo_steps_per_s: float) -> str:
    if reached is None:
        return "not reached"
    text = f"{reached['env_steps'] / 1e6:.1f} M (it {reached['iteration']}, {reached['wall_s'] / 60:.1f} min shared"
    if solo_steps_per_s:
        text += f", ~{reached['env_steps'] / solo_steps_per_s / 60:.1f} min alone"
    return text + ")"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("prefix", help="path prefix of the runs' files")
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--solo-steps-per-s", type=float, default=0.0)
    args = ap.parse_args()
    print("| run | env steps to 50 % | env steps to 90 % | trained | final training success | evaluation (100 episodes) |")
    print("|---|---|---|---|---|---|")
    for run in args.runs:
        with open(f"{args.prefix}_{run}.curve.csv") as f:
            curve = list(csv.DictReader(f))
        timing = json.loads(Path(f"{args.prefix}_{run}.timing.json").read_text())
        reached = [steps_to_success(curve, timing["row_wall_s"], share) for share in (0.5, 0.9)]
        metrics = timing["metrics"]
        print(
            f"| {run} | {cell(reached[0], args.solo_steps_per_s)} | {cell(reached[1], args.solo_steps_per_s)} "
            f"| {int(curve[-1]['env_steps']) / 1e6:.1f} M, it {curve[-1]['iteration']} | {float(curve[-1]['success']):.2f} "
            f"| {metrics['success_rate']:.0%}, MPJPE {metrics['mpjpe_mm']:.1f} mm |"
        )


if __name__ == "__main__":
    main()
