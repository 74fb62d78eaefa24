"""System identification of a long hoisted log: wall time and peak memory of the stage's per-log work.

    .venv/bin/python benchmarks/bench_sysid.py --minutes 60 [--log /tmp/bench_synthetic_all_60min.mcap]

Generates (once; kept at --log) a synthetic 29-joint bench log at 500 Hz with four library effects
and a cogging torque, then runs `pipeline.sysid.study_log` on it in a child process (read, excerpt,
identification, proposals, replays, figure) under the default `sysid` params, and prints its wall
time, its peak RSS and what it found.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

EFFECTS = {
    "torque_gain": {"left_knee_joint": 0.2},
    "coulomb_nm": {"right_hip_pitch_joint": 2.0},
    "viscous_nm_s_rad": {"right_hip_pitch_joint": 0.3},
    "encoder_bias_rad": {"left_shoulder_roll_joint": 0.03},
    "backlash_rad": {"right_elbow_joint": 0.04},
    "cogging_nm": {"left_hip_roll_joint": 1.0},
    "cogging_periods": {"left_hip_roll_joint": 10.0},
}


def generate(path: Path, minutes: float) -> float:
    from omx_lib.sysid.benchlog import BenchConfig, generate_bench_log
    from omx_lib.sysid.mcap_log import write_log
    from omx_lib.sysid.plant import Effects

    t0 = time.perf_counter()
    bench = BenchConfig(group="all", duration_s=60.0 * minutes, f1_hz=6.0, amplitude_rad=0.3)
    log = generate_bench_log(bench, Effects(**EFFECTS))
    write_log(path, log)
    return time.perf_counter() - t0


def study(path: Path) -> None:
    """The child: the stage's per-log work, default params."""
    import yaml

    from omx_lib.sim.actuator import ActuatorParams
    from pipeline.sysid import SysidStageConfig, study_log

    params = yaml.safe_load(Path("params.yaml").read_text())["sysid"]
    cfg = SysidStageConfig(**(params | {"joints": tuple(params.get("joints") or ())}))
    with tempfile.TemporaryDirectory() as tmp:
        os.chdir(tmp)  # the residual figure goes to reports/figures/ of a scratch folder
        (Path(tmp) / "reports" / "figures").mkdir(parents=True)
        t0 = time.perf_counter()
        _, record = study_log(path, cfg, ActuatorParams.g1_nominal())
        wall = time.perf_counter() - t0
    print(json.dumps({
        "wall_s": round(wall, 1), "excerpt": record["excerpt"], "rounds": record["rounds"], "cap_hit": record["cap_hit"],
        "accepted": [(f["effect"], f["joint"]) for f in record["accepted_effects"]],
        "proposed": [(p["joint"], p["formula"]) for p in record["proposed_effects"]],
    }))  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--minutes", type=float, default=60.0)
    ap.add_argument("--log", type=Path, help="where the generated log is kept (reused if it exists)")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    path = (args.log or Path(tempfile.gettempdir()) / f"bench_synthetic_all_{args.minutes:g}min.mcap").resolve()
    if args.child:
        study(path)
        return
    print(f"# {platform.node()}, {os.cpu_count()} cores, {time.strftime('%Y-%m-%d %H:%M')}, {args.minutes:g} min at 500 Hz")
    if not path.exists():
        seconds = generate(path, args.minutes)
        print(f"generated {path} ({path.stat().st_size / 1e6:.0f} MB) in {seconds:.0f} s", flush=True)
    root = Path(__file__).resolve().parent.parent
    env = os.environ | {"PYTHONPATH": str(root)}
    subprocess.run([sys.executable, __file__, "--child", "--log", str(path)], cwd=root, env=env, check=True)
    print(f"child peak RSS {resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1e3:.0f} MB")


if __name__ == "__main__":
    main()
