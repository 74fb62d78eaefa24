"""Stage distill@<student>: DAgger distillation of the experts into one student.

`flow` (the flow-matching policy) -> models/flow/, `mlp_unified` (the MSE MLP baseline of the
paper's Table 1, parameter count matched to the flow policy) -> models/mlp_unified/. Each round's
rollouts go to data/dagger/<student>/ as Parquet. Writes checkpoint.pt after every round (an
interrupted stage resumes at the next round), policy.onnx, config.json, curve.csv (one row per
round), timing.json and metrics.json (the tracking metrics per expert motion, same clips and seeds
as the experts' own evaluation).
"""

from __future__ import annotations

import argparse
from dataclasses import asdict, replace
from pathlib import Path

import torch

from omx_lib.errors import InputError
from omx_lib.eval.rollout import evaluate_episodes, mean_over_motions
from omx_lib.io import write_csv, write_json
from omx_lib.layout import STUDENT_DIRS
from omx_lib.policy.export import export_student_onnx
from omx_lib.policy.flow import FlowSampler, parameter_count
from omx_lib.policy.loaders import flow_config
from omx_lib.policy.metadata import STUDENT_INPUTS, policy_metadata
from omx_lib.train.dagger import DaggerConfig
from omx_lib.train.student import DistillStageConfig, distill_student
from pipeline.common import PARAMS_FILE, load_params, main_guard, section, training_motions, typed_config

DATA_DIR = Path("data/dagger")
MATMUL_PRECISIONS = ("highest", "high", "medium")  # torch.set_float32_matmul_precision's


def distill_config(values: dict, where: str = "dagger") -> DistillStageConfig:
    """The `dagger` params section: the stage knobs and the DAgger knobs side by side."""
    dagger_keys = set(asdict(DaggerConfig()))
    dagger = typed_config(DaggerConfig, {k: v for k, v in values.items() if k in dagger_keys}, where)
    stage = {k: v for k, v in values.items() if k not in dagger_keys} | {"dagger": dagger}
    cfg = typed_config(DistillStageConfig, stage, where)
    if cfg.processes < 1 or cfg.num_envs % cfg.processes:
        raise InputError(PARAMS_FILE, f"{where}: num_envs {cfg.num_envs} is not a multiple of processes {cfg.processes}")
    if cfg.matmul_precision not in MATMUL_PRECISIONS:
        raise InputError(PARAMS_FILE, f"{where}: matmul_precision {cfg.matmul_precision!r} is not one of {MATMUL_PRECISIONS}")
    return cfg


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("student", choices=sorted(STUDENT_DIRS))
    args = ap.parse_args()
    params = load_params()
    cfg = distill_config(section(params, "dagger"))
    motions = training_motions(params)
    if not motions:
        raise InputError(PARAMS_FILE, "expert_motions is empty: distillation needs at least one expert")
    torch.set_num_threads(cfg.torch_threads)
    out = STUDENT_DIRS[args.student]
    flow_cfg = flow_config(section(params, "flow"), PARAMS_FILE)
    depth = int(section(params, "mlp_unified").get("depth", 3))
    timing_file = out / "timing.json"
    made = distill_student(args.student, motions, cfg, flow_cfg, depth, out, DATA_DIR / args.student, args.student, timing_file)
    student, env_cfg = made.student, made.env_cfg
    per_motion = {}
    for m, motion in zip(motions, made.library, strict=True):
        eval_cfg = replace(env_cfg, num_envs=cfg.eval_rollouts)
        metrics = evaluate_episodes(motion, made.act, eval_cfg, rollouts=cfg.eval_rollouts, seed=made.expert_seed + 1).metrics
        per_motion[m] = metrics.as_dict()
        print(f"{args.student} on {m}: success {metrics.success_rate:.2f}, MPJPE {metrics.mpjpe_mm:.1f} mm")
    module = FlowSampler(student) if args.student == "flow" else student
    inputs = STUDENT_INPUTS + ([("noise", [])] if args.student == "flow" else [])
    meta = policy_metadata(args.student, env_cfg, inputs, {k: params.get(k) for k in ("dagger", "flow", "mlp_unified")})
    export_student_onnx(module, out / "policy.onnx", with_noise=args.student == "flow", metadata=meta)
    write_csv(out / "curve.csv", made.result.curve)
    write_json(out / "config.json", made.keyed | {"motions": motions, "parameters": parameter_count(student)})
    mean = mean_over_motions(per_motion)
    record = {"student": args.student, "rounds": len(made.result.curve), "mean": mean, "motions": per_motion}
    record["experts_below_min_success"] = made.weak_experts
    write_json(out / "metrics.json", record)


if __name__ == "__main__":
    main_guard(main)
