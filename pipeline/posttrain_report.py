"""Stage posttrain_report: models/residual/metrics.json -> reports/posttrain.md."""

from __future__ import annotations

import csv
import json
from pathlib import Path

from omx_lib.io import write_text
from omx_lib.layout import RESIDUAL_DIR
from omx_lib.report.posttrain import posttrain_markdown
from pipeline.common import experts_are_synthetic, load_params, main_guard

REPORT = Path("reports/posttrain.md")


def main() -> None:
    metrics = json.loads((RESIDUAL_DIR / "metrics.json").read_text())
    with open(RESIDUAL_DIR / "curve.csv") as f:
        curve = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    write_text(REPORT, posttrain_markdown(metrics, curve, experts_are_synthetic(load_params())))
    print(f"wrote {REPORT}")


if __name__ == "__main__":
    main_guard(main)
