"""Stage distill_report: experts' and students' metrics -> reports/distill.md (+ figure)."""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

from omx_lib.io import write_text
from omx_lib.layout import EXPERTS_DIR, STUDENT_DIRS
from omx_lib.report.distill import distill_figure, distill_markdown
from pipeline.common import experts_are_synthetic, load_params, main_guard

REPORT = Path("reports/distill.md")
FIGURE = Path("reports/figures/distill_curves.png")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--students", nargs="+", choices=list(STUDENT_DIRS), default=list(STUDENT_DIRS),
                    help="the students to show (default: all; a partial GPU chain publishes those that ran)")
    args = ap.parse_args()
    params = load_params()
    names = params.get("expert_motions") or []
    experts = {n: json.loads((EXPERTS_DIR / n / "metrics.json").read_text()) for n in names}
    students, curves = {}, {}
    for name in args.students:
        folder = STUDENT_DIRS[name]
        record = json.loads((folder / "metrics.json").read_text())
        record["parameters"] = json.loads((folder / "config.json").read_text())["parameters"]
        students[name] = record
        with open(folder / "curve.csv") as f:
            curves[name] = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    synthetic = experts_are_synthetic(params)
    write_text(REPORT, distill_markdown(experts, students, curves, synthetic))
    distill_figure(curves, FIGURE)
    print(f"wrote {REPORT}")


if __name__ == "__main__":
    main_guard(main)
