"""Stage difficulty_report: data/scores/*.json (motions in params) -> reports/difficulty.md + radar PNG."""

from __future__ import annotations

import json
from pathlib import Path

from omx_lib.io import atomic_path, write_text
from omx_lib.report.difficulty import difficulty_markdown, radar_figure
from pipeline.common import load_params, main_guard, section

SCORES = Path("data/scores")
REPORT = Path("reports/difficulty.md")
RADAR = Path("reports/figures/difficulty_radar.png")


def main() -> None:
    motions = section(load_params(), "motions")
    # Read the motion list from params, not the folder, so a removed motion's stale file is ignored.
    records = [json.loads((SCORES / f"{name}.json").read_text()) for name in motions]
    synthetic = any("synthetic" in str(m["source"]) for m in motions.values())
    title = "Difficulty per set (synthetic library)" if synthetic else "Difficulty per set"
    with atomic_path(RADAR) as tmp:
        radar_figure(records, tmp, title)
    write_text(REPORT, difficulty_markdown(records, synthetic))
    print(f"wrote {REPORT} and {RADAR} for {len(records)} motions")


if __name__ == "__main__":
    main_guard(main)
