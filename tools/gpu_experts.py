"""Train several experts side by side on one GPU machine, resumable across calls of at most a few minutes.

Each run is the stage `pipeline.train_expert` itself, in its own folder `.gpu_runs/<run>/` whose
`params.yaml` is the project's with the profile and the run's overrides merged in, and whose `data`
is the project's. A run is `<motion>` or `<motion>:<variant>`, a variant being a key of the
profile's `variants` (e.g. `prior_on: {expert.action_prior: true}`). Before training, the archives
of earlier calls in `--state` are unpacked (so the stage resumes from its checkpoint); after it,
each run's `models/experts/<motion>/` is packed into `<out>/<run>.tar` for the next call.

    python tools/gpu_experts.py --profile profiles/gpu.yaml --runs walk squat walk:prior_on \
        --minutes 7 --state .gpu_state --out "$OUT" [--solo-s 40]

`--solo-s`: the first run trains alone until its first logged iteration (the GPU kernels are then
compiled and cached for the others) and that many seconds more before the others start, so its
log shows the single-process rate beside the shared one (the side-by-side throughput question).
Every run stops training at the same deadline, `--minutes` after the call began.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tarfile
import time
from pathlib import Path

import yaml
from params_profile import ProfileError, apply_profile, profile_overrides

ROOT = Path(__file__).resolve().parent.parent
RUNS = ROOT / ".gpu_runs"


def run_params(profile: dict, variant: str | None, motion: str) -> dict:
    params = yaml.safe_load((ROOT / "params.yaml").read_text())
    try:
        apply_profile(params, profile_overrides(profile, variant))
    except ProfileError as e:
        sys.exit(f"error: {e}")
    params["expert_motions"] = [motion]
    return params


def prepare(run: str, profile: dict, state: Path) -> tuple[Path, str]:
    motion, _, variant = run.partition(":")
    folder = RUNS / run.replace(":", "-")
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "params.yaml").write_text(yaml.safe_dump(run_params(profile, variant or None, motion), sort_keys=False))
    if not (folder / "data").exists():
        (folder / "data").symlink_to(ROOT / "data")
    shipped = folder / "models" / "shipped_experts"  # for a variant with expert.init: shipped
    if not shipped.exists():
        shipped.parent.mkdir(exist_ok=True)
        shipped.symlink_to(ROOT / "models" / "shipped_experts")
    archive = state / f"{folder.name}.tar"
    if archive.exists():
        with tarfile.open(archive) as tar:
            tar.extractall(folder, filter="data")
    return folder, motion


def pack(folder: Path, motion: str, out: Path) -> None:
    with tarfile.open(out / f"{folder.name}.tar", "w") as tar:
        tar.add(folder / "models" / "experts" / motion, arcname=f"models/experts/{motion}")
        if (folder / "train.log").exists():
            tar.add(folder / "train.log", arcname="train.log")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--profile", type=Path, required=True)
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--minutes", type=float, required=True, help="training stops this long after the call began")
    ap.add_argument("--state", type=Path, default=ROOT / ".gpu_state")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--solo-s", type=float, default=0.0)
    args = ap.parse_args()
    profile = yaml.safe_load(args.profile.read_text())
    args.out.mkdir(parents=True, exist_ok=True)
    env = os.environ | {"PYTHONPATH": f"{os.environ.get('PYTHONPATH', '')}:{ROOT}", "PYTHONUNBUFFERED": "1"}
    deadline = time.time() + 60.0 * args.minutes
    procs = []
    for i, run in enumerate(args.runs):
        folder, motion = prepare(run, profile, args.state)
        params = yaml.safe_load((folder / "params.yaml").read_text())
        # The stage's budget counts the runs it resumes, so the call's deadline is that much later.
        timing = folder / "models" / "experts" / motion / "timing.json"
        earlier_s = json.loads(timing.read_text())["train_wall_s"] if timing.exists() else 0.0
        params["expert"]["max_train_minutes"] = round((earlier_s + deadline - time.time()) / 60.0, 3)
        (folder / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
        log = open(folder / "train.log", "a")  # noqa: SIM115 - open for the child's lifetime
        cmd = [sys.executable, "-m", "pipeline.train_expert", motion]
        procs.append((folder, motion, subprocess.Popen(cmd, cwd=folder, env=env, stdout=log, stderr=subprocess.STDOUT), log))
        print(f"{time.strftime('%H:%M:%S')} started {run}", flush=True)
        if i == 0 and args.solo_s and len(args.runs) > 1:
            # Alone until it logs an iteration (kernels compiled and cached for the others), then solo_s more.
            while " it " not in (folder / "train.log").read_text() and procs[0][2].poll() is None:
                time.sleep(2.0)
            time.sleep(args.solo_s)
    failed = 0
    for folder, motion, proc, log in procs:
        rc = proc.wait()
        log.close()
        failed += rc != 0
        pack(folder, motion, args.out)
        tail = (folder / "train.log").read_text().splitlines()[-3:]
        print(f"{time.strftime('%H:%M:%S')} {folder.name}: exit {rc}", *tail, sep="\n  ", flush=True)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
