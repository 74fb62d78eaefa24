"""Stage ablation_report: reports/ablation.md from the recorded experiments in reports/ablation/*.json
(written by tools/ablation.sh), in the paper's order (`table_order`)."""

from __future__ import annotations

import json
from pathlib import Path

from omx_lib.io import write_text
from omx_lib.report.ablation import ablation_markdown, table_order
from pipeline.common import experts_are_synthetic, load_params, main_guard

RECORDS = Path("reports/ablation")
REPORT = Path("reports/ablation.md")


def main() -> None:
    records = [json.loads(p.read_text()) for p in sorted(RECORDS.glob("*.json"))]
    runs = [(r["name"], r["params"], r["metrics"], r["commit"]) for r in records]
    write_text(REPORT, ablation_markdown(table_order(runs), experts_are_synthetic(load_params())))
    print(f"wrote {REPORT} from {len(runs)} experiments")


if __name__ == "__main__":
    main_guard(main)
