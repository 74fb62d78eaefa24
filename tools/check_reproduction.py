"""Check that a fresh clone's `dvc repro` reproduced the committed results: compare the output
hashes of the workspace's dvc.lock with those of the committed one (HEAD's, by default).

    git clone <repo> fresh && cd fresh && bash tools/setup.sh && .venv/bin/dvc repro
    .venv/bin/python tools/check_reproduction.py        # exit 1 and list every output that differs

The exported policies and the identified actuator record the code that made them as digests of its
source files, not as a commit, so a clone of any commit whose stages' files are unchanged reproduces
them too. Every output of the default CPU run is expected to be the same bytes on the same machine kind
(2-core CPU VM, the pinned packages, AVX2 code paths: pipeline/__init__.py), except the wall-clock
records `timing.json`, which are listed as not compared. Stages run on a GPU (MuJoCo Warp) are
reproducible only within noise and are not part of the default run.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
NOT_COMPARED = ("timing.json",)  # wall-clock records


def output_hashes(lock: dict) -> dict[str, str]:
    """path -> md5 of every stage output in a dvc.lock."""
    out = {}
    for stage in lock.get("stages", {}).values():
        for o in stage.get("outs", []):
            out[o["path"]] = o.get("md5", "")
    return out


def compare(committed: dict, current: dict) -> tuple[list[str], list[str]]:
    """(differences, outputs left out as wall-clock records)."""
    old, new = output_hashes(committed), output_hashes(current)
    skipped = sorted(p for p in old if p.endswith(NOT_COMPARED))
    diff = []
    for path in sorted(set(old) | set(new)):
        if path in skipped:
            continue
        if path not in new:
            diff.append(f"{path}: committed but not produced")
        elif path not in old:
            diff.append(f"{path}: produced but not committed")
        elif old[path] != new[path]:
            diff.append(f"{path}: md5 {new[path]} here, {old[path]} committed")
    return diff, skipped


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--against", default="HEAD", help="git revision whose dvc.lock holds the committed results")
    args = ap.parse_args()
    committed = yaml.safe_load(subprocess.run(["git", "show", f"{args.against}:dvc.lock"], cwd=ROOT, capture_output=True,
                                              text=True, check=True).stdout)  # fmt: skip
    current = yaml.safe_load((ROOT / "dvc.lock").read_text())
    diff, skipped = compare(committed, current)
    print(f"compared {len(output_hashes(committed)) - len(skipped)} outputs; not compared (wall clock): {len(skipped)}")
    for line in diff:
        print(f"differs: {line}")
    sys.exit(1 if diff else 0)


if __name__ == "__main__":
    main()
