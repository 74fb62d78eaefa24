"""Stage score@<motion>: data/retargeted/<motion>.npz -> data/scores/<motion>.json (metrics + six scores)."""

from __future__ import annotations

import argparse
from pathlib import Path

from omx_lib.io import write_json
from omx_lib.motion.canonical import load_canonical
from omx_lib.motion.difficulty import score_motion
from pipeline.common import main_guard

IN_DIR = Path("data/retargeted")
OUT_DIR = Path("data/scores")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("name")
    ap.add_argument("--set", default="custom", help="label for the reports")
    args = ap.parse_args()
    motion = load_canonical(IN_DIR / f"{args.name}.npz")
    record = {"motion": args.name, "set": args.set, **score_motion(motion)}
    write_json(OUT_DIR / f"{args.name}.json", record)
    print(f"{args.name}: " + ", ".join(f"{k} {v:.2f}" for k, v in record["scores"].items()))


if __name__ == "__main__":
    main_guard(main)
