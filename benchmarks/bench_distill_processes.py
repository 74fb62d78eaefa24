"""`distill@mlp_unified` with the default params but `dagger.processes` P, written to /tmp/distill-P (not
the repo's outputs): wall time, rows, the last round's loss and the students' tracking metrics.

    .venv/bin/python benchmarks/bench_distill_processes.py 1 && .venv/bin/python benchmarks/bench_distill_processes.py 2
"""

from __future__ import annotations

import json
import sys
import time
from dataclasses import replace
from pathlib import Path

import torch

from omx_lib.eval.rollout import evaluate_episodes, mean_over_motions
from omx_lib.policy.loaders import flow_config
from omx_lib.train.student import distill_student
from pipeline.common import PARAMS_FILE, load_params, section, training_motions
from pipeline.distill import distill_config


def main() -> None:
    processes = int(sys.argv[1])
    params = load_params()
    cfg = distill_config(section(params, "dagger") | {"processes": processes})
    torch.set_num_threads(cfg.torch_threads)
    motions = training_motions(params)
    out = Path(f"/tmp/distill-{processes}")
    flow_cfg = flow_config(section(params, "flow"), PARAMS_FILE)
    t0 = time.time()
    depth = int(section(params, "mlp_unified").get("depth", 3))
    made = distill_student("mlp_unified", motions, cfg, flow_cfg, depth, out, out / "data", f"P{processes}")
    wall_s = time.time() - t0
    per_motion = {}
    for m, motion in zip(motions, made.library, strict=True):
        eval_cfg = replace(made.env_cfg, num_envs=cfg.eval_rollouts)
        result = evaluate_episodes(motion, made.act, eval_cfg, rollouts=cfg.eval_rollouts, seed=made.expert_seed + 1)
        per_motion[m] = result.metrics.as_dict()
    last = made.result.curve[-1]
    print(json.dumps({
        "processes": processes, "wall_s": round(wall_s, 1), "rows": sum(r["rows"] for r in made.result.curve),
        "collect_s": round(sum(made.result.timing["collect_s"]), 1), "train_s": round(sum(made.result.timing["train_s"]), 1),
        "loss_last": last["loss"], "rmse_last": last["student_expert_rmse"], "mean": mean_over_motions(per_motion),
    }))  # fmt: skip


if __name__ == "__main__":
    main()
