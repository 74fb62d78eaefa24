"""Commit an expert trained elsewhere (a GPU, or the CPU fallback profile) for the default run:
a `tools/gpu_experts.py` run folder -> models/shipped_experts/<motion>/ (checkpoint.pt, curve.csv,
provenance.json).

    python tools/ship_expert.py .gpu_runs/walk --machine "NVIDIA H100 80GB HBM3" --commit 1d993d7 --date 2026-12-15

The provenance records the commit, date and machine of the run, the stage, env and PPO config it was
trained with (from its config.json), its evaluation there (its metrics.json), steps and minutes to
50 % and 90 % training success, and the env fingerprint of its training env, computed here on
the CPU with the current code. Run from the project root (ship from the commit the run used), with the stages' instruction-set
pin (importing `pipeline`).
"""

from __future__ import annotations

import argparse
import csv
import json
import shutil
from pathlib import Path

import pipeline  # noqa: F401  (pins the numeric libraries' instruction set, as every stage does)
from omx_lib.digest import file_sha256
from omx_lib.io import write_json
from omx_lib.layout import SHIPPED_EXPERTS_DIR
from omx_lib.motion.canonical import load_canonical
from omx_lib.sim.config import EnvConfig
from omx_lib.sim.fingerprint import env_fingerprint
from omx_lib.train.expert import config_from_record
from omx_lib.train.progress import steps_to_success


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=Path)
    ap.add_argument("--machine", required=True, help="where it was trained (GPU or CPU kind)")
    ap.add_argument("--commit", required=True)
    ap.add_argument("--date", required=True)
    args = ap.parse_args()
    [expert_dir] = sorted((args.run / "models" / "experts").iterdir())
    motion = expert_dir.name
    config = json.loads((expert_dir / "config.json").read_text())
    metrics = json.loads((expert_dir / "metrics.json").read_text())
    timing = json.loads((expert_dir / "timing.json").read_text())
    with open(expert_dir / "curve.csv") as f:
        curve = list(csv.DictReader(f))
    env = config_from_record(EnvConfig, config["env"])
    reference = load_canonical(Path("data/retargeted") / f"{motion}.npz")
    minutes = timing["train_wall_s"] / 60.0
    summary = (
        f"{args.machine}, {args.date}, commit {args.commit}: {metrics['iterations']} iterations, "
        f"{metrics['env_steps'] / 1e6:.1f} M env steps in {minutes:.1f} min; evaluation there "
        f"{metrics['success_rate']:.0%} success over {metrics['episodes']} episodes, MPJPE {metrics['mpjpe_mm']:.1f} mm"
    )
    provenance = {
        "summary": summary,
        "motion": motion,
        "motion_sha256": file_sha256(Path("data/retargeted") / f"{motion}.npz"),
        "commit": args.commit,
        "date": args.date,
        "machine": args.machine,
        "stage": config["stage"],
        "env": config["env"],
        "ppo": config["ppo"],
        "env_steps_per_iteration": config["stage"]["num_envs"] * config["ppo"]["num_steps_per_env"],
        "trained_metrics": metrics,  # its evaluation where it was trained
        "timing": timing,
        "steps_to_success": {f"{s:.0%}": steps_to_success(curve, timing["row_wall_s"], s) for s in (0.5, 0.9)},
        "env_fingerprint": env_fingerprint(env, reference),
    }
    dest = SHIPPED_EXPERTS_DIR / motion
    if config["stage"].get("init") == "shipped":  # a fine-tune of the expert it now replaces
        earlier = json.loads((dest / "provenance.json").read_text())
        provenance["initialized_from"] = {k: earlier[k] for k in ("summary", "motion_sha256", "trained_metrics")}
        provenance["summary"] += f"; fine-tuned from the expert shipped before ({earlier['summary']})"
    dest.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(expert_dir / "checkpoint.pt", dest / "checkpoint.pt")
    shutil.copyfile(expert_dir / "curve.csv", dest / "curve.csv")
    write_json(dest / "provenance.json", provenance)
    print(f"shipped {motion}: {summary}")


if __name__ == "__main__":
    main()
