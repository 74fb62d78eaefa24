"""Stage experts_report: models/experts/<m>/metrics.json for params expert_motions -> reports/experts.md."""

from __future__ import annotations

import json
from pathlib import Path

from omx_lib.io import write_text
from omx_lib.report.experts import experts_markdown
from pipeline.common import experts_are_synthetic, load_params, main_guard

REPORT = Path("reports/experts.md")


def main() -> None:
    params = load_params()
    names = params.get("expert_motions") or []
    records = [json.loads((Path("models/experts") / n / "metrics.json").read_text()) for n in names]
    synthetic = experts_are_synthetic(params)
    write_text(REPORT, experts_markdown(records, synthetic))
    print(f"wrote {REPORT} for {len(records)} experts")


if __name__ == "__main__":
    main_guard(main)
