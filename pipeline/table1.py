"""Stage table1: reports/metrics/<policy>.json of the four methods -> reports/table1.md."""

from __future__ import annotations

import json
from pathlib import Path

from omx_lib.io import write_text
from omx_lib.layout import EVAL_DIR, SCRATCH_DIR, TABLE1_METHODS, VIDEOS_DIR
from omx_lib.report.table1 import table1_markdown
from pipeline.common import experts_are_synthetic, load_params, main_guard

REPORT = Path("reports/table1.md")


def main() -> None:
    params = load_params()
    evals = {p: json.loads((EVAL_DIR / f"{p}.json").read_text()) for p in TABLE1_METHODS}
    budget = json.loads((SCRATCH_DIR / "metrics.json").read_text())
    videos = sorted(p.name for p in VIDEOS_DIR.glob("*.gif"))
    write_text(REPORT, table1_markdown(evals, budget, experts_are_synthetic(params), videos))
    print(f"wrote {REPORT}")


if __name__ == "__main__":
    main_guard(main)
