"""Stage synth_library: write the embedded SYNTHETIC motion library as LAFAN1-skeleton BVH files."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from omx_lib.motion.bvh import write_bvh
from omx_lib.motion.synthetic import generate, library
from pipeline.common import load_params, main_guard, section

OUT_DIR = Path("data/raw/synthetic")


def main() -> None:
    cfg = section(load_params(), "library")
    OUT_DIR.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".synthetic.", dir=OUT_DIR.parent))
    try:
        names = library(int(cfg["num_unseen"]))
        for name in names:
            write_bvh(tmp / f"{name}.bvh", generate(name, seed=int(cfg["seed"])))
        shutil.rmtree(OUT_DIR, ignore_errors=True)
        tmp.rename(OUT_DIR)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"wrote {len(names)} synthetic BVH motions to {OUT_DIR}")


if __name__ == "__main__":
    main_guard(main)
