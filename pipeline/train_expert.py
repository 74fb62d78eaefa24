"""Stage train_expert@<motion>: PPO tracking expert for one motion -> models/experts/<motion>/.

With `expert.source: shipped` and a committed GPU-trained expert in models/shipped_experts/<motion>/,
that expert is used (and said so, with any difference between its training env and today's);
otherwise the expert is trained here. Writes checkpoint.pt and timing.json (kept between runs, so
an interrupted stage resumes where it stopped), policy.onnx, config.json, curve.csv (one row per
logged iteration) and metrics.json (success, MPJPE, dvel, dacc over the motion's 10 s clips). Only
timing.json holds wall-clock times: every other output is the same bytes on every run.
"""

from __future__ import annotations

import argparse
from dataclasses import asdict
from pathlib import Path

import torch

from omx_lib.errors import InputError
from omx_lib.eval.rollout import evaluate_episodes
from omx_lib.io import write_csv, write_json
from omx_lib.layout import EXPERTS_DIR, SHIPPED_EXPERTS_DIR
from omx_lib.motion.canonical import load_canonical
from omx_lib.policy.export import export_actor_onnx
from omx_lib.policy.metadata import EXPERT_INPUTS, policy_metadata
from omx_lib.train.expert import ExpertStageConfig, inference_policy, load_shipped, train
from pipeline.common import PARAMS_FILE, load_params, main_guard, section, training_motions, typed_config


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("name")
    args = ap.parse_args()
    params = load_params()
    if args.name not in training_motions(params):
        raise InputError(PARAMS_FILE, f"'{args.name}' is not in expert_motions")
    cfg: ExpertStageConfig = typed_config(ExpertStageConfig, section(params, "expert"), "expert")
    if cfg.source not in ("shipped", "train"):
        raise InputError(PARAMS_FILE, f"expert.source must be 'shipped' or 'train', not {cfg.source!r}")
    if cfg.init not in ("scratch", "shipped"):
        raise InputError(PARAMS_FILE, f"expert.init must be 'scratch' or 'shipped', not {cfg.init!r}")
    torch.set_num_threads(cfg.torch_threads)
    motion_file = Path("data/retargeted") / f"{args.name}.npz"
    motion = load_canonical(motion_file)
    out = EXPERTS_DIR / args.name
    out.mkdir(parents=True, exist_ok=True)
    shipped = SHIPPED_EXPERTS_DIR / args.name
    if cfg.source == "shipped" and (shipped / "checkpoint.pt").exists():
        expert = load_shipped(cfg, motion, motion_file, shipped, out)
        print(f"{args.name}: using the shipped expert ({expert.provenance['summary']})")
        for change in expert.env_changes:
            print(f"{args.name}: WARNING: {change}; retrain with expert.source: train")
    else:
        expert = train(cfg, args.name, [motion], [motion_file], out)
    metrics = evaluate_episodes(
        motion, inference_policy(expert), expert.env_cfg, rollouts=cfg.eval_rollouts, seed=cfg.seed + 1
    ).metrics
    meta = policy_metadata("expert", expert.env_cfg, EXPERT_INPUTS, {"expert": asdict(cfg)})
    export_actor_onnx(expert.runner, out / "policy.onnx", meta)
    write_csv(out / "curve.csv", expert.curve)
    ppo = cfg.ppo_config()
    config = {"stage": asdict(cfg), "env": asdict(expert.env_cfg), "ppo": asdict(ppo), "motion": str(motion_file)}
    write_json(out / "config.json", config)
    iterations = expert.runner.current_learning_iteration
    steps_per_iteration = (expert.provenance or {}).get("env_steps_per_iteration", cfg.num_envs * ppo.num_steps_per_env)
    record = {"motion": args.name, "iterations": iterations, "env_steps": iterations * steps_per_iteration}
    record["source"] = expert.source
    if expert.provenance is not None:
        record |= {"shipped": expert.provenance["summary"], "env_changes": expert.env_changes}
    write_json(out / "metrics.json", record | metrics.as_dict())
    if expert.source == "shipped":
        write_json(out / "timing.json", expert.timing)
    print(f"{args.name}: success {metrics.success_rate:.2f}, MPJPE {metrics.mpjpe_mm:.1f} mm over {metrics.episodes} episodes")


if __name__ == "__main__":
    main_guard(main)
