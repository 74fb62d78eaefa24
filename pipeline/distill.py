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
import json
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import torch

from omx_lib.errors import InputError
from omx_lib.eval.rollout import evaluate_episodes, mean_over_motions
from omx_lib.io import digest, write_csv, write_json
from omx_lib.layout import EXPERTS_DIR, STUDENT_DIRS
from omx_lib.motion.canonical import load_canonical
from omx_lib.policy.export import export_student_onnx
from omx_lib.policy.flow import FlowSampler, parameter_count
from omx_lib.policy.loaders import build_student, flow_config, load_expert
from omx_lib.policy.metadata import STUDENT_INPUTS, policy_metadata
from omx_lib.sim.config import distillation
from omx_lib.sim.env import TrackingEnv
from omx_lib.sim.obs_layout import student_inputs
from omx_lib.train.dagger import DaggerConfig, ExpertPanel, distill
from pipeline.common import PARAMS_FILE, load_params, main_guard, section, training_motions, typed_config

DATA_DIR = Path("data/dagger")


@dataclass(frozen=True)
class DistillStageConfig:
    num_envs: int = 64
    backend: str = "batch"
    device: str = "cpu"
    torch_threads: int = 1
    eval_rollouts: int = 10
    # Experts below this evaluation success are distilled anyway (the CPU demo's are), with a warning
    # here and in the reports: a student of failing experts learns to fail.
    min_expert_success: float = 0.9
    dagger: DaggerConfig = field(default_factory=DaggerConfig)


def _expert_env(motions: list[str]) -> dict:
    """The experts' env settings; all experts must share the action convention."""
    envs = {m: json.loads((EXPERTS_DIR / m / "config.json").read_text())["env"] for m in motions}
    if len({e["action_prior"] for e in envs.values()}) > 1:
        raise InputError(EXPERTS_DIR, f"experts disagree on action_prior ({sorted(envs)}): distill experts of one convention")
    return envs[motions[0]]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("student", choices=sorted(STUDENT_DIRS))
    args = ap.parse_args()
    params = load_params()
    values, dagger_keys = dict(section(params, "dagger")), set(asdict(DaggerConfig()))
    dagger = typed_config(DaggerConfig, {k: v for k, v in values.items() if k in dagger_keys}, "dagger")
    stage = {k: v for k, v in values.items() if k not in dagger_keys} | {"dagger": dagger}
    cfg: DistillStageConfig = typed_config(DistillStageConfig, stage, "dagger")
    motions = training_motions(params)
    if not motions:
        raise InputError(PARAMS_FILE, "expert_motions is empty: distillation needs at least one expert")
    torch.set_num_threads(cfg.torch_threads)
    torch.manual_seed(dagger.seed)
    out, data_dir = STUDENT_DIRS[args.student], DATA_DIR / args.student
    expert_env = _expert_env(motions)
    expert_success = {m: json.loads((EXPERTS_DIR / m / "metrics.json").read_text())["success_rate"] for m in motions}
    weak = sorted(m for m, s in expert_success.items() if s < cfg.min_expert_success)
    for m in weak:
        print(
            f"WARNING: the expert of {m} succeeds in {expert_success[m]:.0%} of its evaluation episodes "
            f"(below dagger.min_expert_success = {cfg.min_expert_success:.0%}); distilling it anyway"
        )
    motion_files = [Path("data/retargeted") / f"{m}.npz" for m in motions]
    library = [load_canonical(f) for f in motion_files]
    experts = ExpertPanel([load_expert(EXPERTS_DIR / m, cfg.device) for m in motions])
    env_cfg = distillation(
        expert_env["action_prior"], dagger.seed,
        num_envs=cfg.num_envs, backend=cfg.backend, device=cfg.device, action_check_every=dagger.steps_per_round,
    )  # fmt: skip
    flow_cfg = flow_config(section(params, "flow"), PARAMS_FILE)
    student, student_cfg = build_student(args.student, flow_cfg, int(section(params, "mlp_unified").get("depth", 3)))
    student = student.to(cfg.device)
    keyed = {"student": args.student, "student_cfg": student_cfg, "dagger": asdict(dagger), "env": asdict(env_cfg)}
    # What a checkpoint must match to be resumed: everything but the number of rounds.
    resumable = keyed | {"dagger": asdict(dagger) | {"rounds": None}}
    fingerprint = digest(resumable, [EXPERTS_DIR / m / "checkpoint.pt" for m in motions] + motion_files)
    env = TrackingEnv(env_cfg, library)
    result = distill(env, student, experts, motions, dagger, data_dir, out / "checkpoint.pt", fingerprint, args.student)

    def policy(obs: dict[str, torch.Tensor]) -> torch.Tensor:
        with torch.no_grad():
            return student.act(*student_inputs(obs))

    per_motion = {}
    for m, motion in zip(motions, library, strict=True):
        eval_cfg = replace(env_cfg, num_envs=cfg.eval_rollouts)
        metrics = evaluate_episodes(
            motion, policy, eval_cfg, rollouts=cfg.eval_rollouts, seed=int(expert_env["seed"]) + 1
        ).metrics
        per_motion[m] = metrics.as_dict()
        print(f"{args.student} on {m}: success {metrics.success_rate:.2f}, MPJPE {metrics.mpjpe_mm:.1f} mm")
    module = FlowSampler(student) if args.student == "flow" else student
    inputs = STUDENT_INPUTS + ([("noise", [])] if args.student == "flow" else [])
    meta = policy_metadata(args.student, env_cfg, inputs, {k: params.get(k) for k in ("dagger", "flow", "mlp_unified")})
    export_student_onnx(module, out / "policy.onnx", with_noise=args.student == "flow", metadata=meta)
    write_csv(out / "curve.csv", result.curve)
    write_json(out / "timing.json", result.timing)
    write_json(out / "config.json", keyed | {"motions": motions, "parameters": parameter_count(student)})
    mean = mean_over_motions(per_motion)
    record = {"student": args.student, "rounds": len(result.curve), "mean": mean, "motions": per_motion}
    record["experts_below_min_success"] = {m: expert_success[m] for m in weak}
    write_json(out / "metrics.json", record)


if __name__ == "__main__":
    main_guard(main)
