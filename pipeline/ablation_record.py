"""Record the post-training experiment in the workspace: reports/ablation/<name>.json with its
posttrain params, its metrics (models/residual/metrics.json) and the commit it ran on. Run by
tools/ablation.sh after each `dvc exp run`; the files are committed, so the ablation report can be
rendered (and checked) from the repository alone."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from omx_lib.io import commit, write_json
from omx_lib.layout import RESIDUAL_DIR
from pipeline.common import load_params, main_guard, section

RECORDS = Path("reports/ablation")
METRICS = RESIDUAL_DIR / "metrics.json"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("name")
    args = ap.parse_args()
    record = {"name": args.name, "commit": commit()[:7], "params": section(load_params(), "posttrain")}
    write_json(RECORDS / f"{args.name}.json", record | {"metrics": json.loads(METRICS.read_text())})
    print(f"wrote {RECORDS / args.name}.json")


if __name__ == "__main__":
    main_guard(main)
