"""Record the students of the DAgger-seed experiment in the workspace: reports/students_seeds/seed<N>/
with the params it ran with (params.yaml), both students' Table 1 evaluations (metrics/<student>.json)
and a README naming the commit, machine and date. Run by tools/students_seeds.sh after each
`dvc exp run`; the folders are committed, and tools/seeds_report.py renders the students' spread over
seeds from them (the same reader as the GPU chain's published runs)."""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import time
from pathlib import Path

from omx_lib.errors import InputError
from omx_lib.io import atomic_dir, commit, write_text
from omx_lib.layout import EVAL_DIR
from omx_lib.report.seeds import STUDENTS
from pipeline.common import PARAMS_FILE, load_params, main_guard, section

RECORDS = Path("reports/students_seeds")


def machine() -> str:
    """This host's CPU model and core count (the record's machine)."""
    cpuinfo = Path("/proc/cpuinfo")
    models = [line.split(":", 1)[1].strip() for line in cpuinfo.read_text().splitlines()
              if line.startswith("model name")] if cpuinfo.exists() else []  # fmt: skip
    return f"{models[0] if models else platform.processor() or platform.machine()}, {os.cpu_count()} cores"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("name", help="the experiment's name (dvc exp run -n)")
    args = ap.parse_args()
    seed = section(load_params(), "dagger").get("seed", 0)
    for student in STUDENTS:
        if not (EVAL_DIR / f"{student}.json").is_file():
            raise InputError(EVAL_DIR / f"{student}.json", f"missing: evaluate@{student} did not run in this experiment")
    folder = RECORDS / f"seed{seed}"
    with atomic_dir(folder) as staged:
        (staged / "metrics").mkdir()
        shutil.copyfile(PARAMS_FILE, staged / "params.yaml")
        for student in STUDENTS:
            shutil.copyfile(EVAL_DIR / f"{student}.json", staged / "metrics" / f"{student}.json")
        write_text(staged / "README.md", (
            f"# Table 1's students, DAgger seed {seed}\n\n"
            f"DVC experiment `{args.name}` (`dvc exp run -S dagger.seed={seed}` of the students' distill and evaluate "
            f"stages, by tools/students_seeds.sh) at commit {commit()[:7]}, on {machine()}, "
            f"{time.strftime('%Y-%m-%d %H:%M %Z')}. `params.yaml` is the params it ran with; `metrics/` the students' "
            "evaluations (reports/metrics/<student>.json of that run).\n"))
    print(f"wrote {folder}")


if __name__ == "__main__":
    main_guard(main)
