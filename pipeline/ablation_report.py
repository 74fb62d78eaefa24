"""reports/ablation.md from the posttrain experiments that `dvc exp show` lists (run by tools/ablation.sh)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from omx_lib.io import write_text
from omx_lib.report.ablation import ablation_markdown, experiments
from pipeline.common import experts_are_synthetic, load_params, main_guard

REPORT = Path("reports/ablation.md")


def main() -> None:
    cmd = [sys.executable, "-m", "dvc", "exp", "show", "--json"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    # The paper's order: fewer mechanisms first (+MC, +MC+ADR, Full), then by name.
    runs = sorted(experiments(json.loads(out)), key=lambda r: (sum(bool(r[1].get(k)) for k in ("mc", "adr", "ps")), r[0]))
    params = load_params()
    synthetic = experts_are_synthetic(params)
    write_text(REPORT, ablation_markdown(runs, synthetic))
    print(f"wrote {REPORT} from {len(runs)} experiments")


if __name__ == "__main__":
    main_guard(main)
