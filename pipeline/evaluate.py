"""Stage evaluate@<policy>: one Table 1 method on the test sets full / extreme / unseen ->
reports/metrics/<policy>.parquet (one row per episode) and reports/metrics/<policy>.json.

Every method runs in the same conditions (params `evaluate`): the distillation env (the training
observation noise and base randomization, the paper's termination thresholds; with
`actuator_model: true`, the actuator model instead of ideal PD servos), the same clips, rollouts
and seed, each policy with the PD-target convention it was trained with. Every episode counts.
The JSON holds, per test set, the metrics averaged over its episodes (the paper's) and over its
motions (each motion weighing the same), and per motion.
"""

from __future__ import annotations

import argparse
from dataclasses import asdict
from pathlib import Path

import torch

from omx_lib.errors import InputError
from omx_lib.eval.policies import EvaluateStageConfig, load_policy
from omx_lib.eval.rollout import evaluate_motions, mean_over_motions, summarize
from omx_lib.eval.test_sets import TEST_SETS, evaluation_sets
from omx_lib.io import write_json, write_parquet
from omx_lib.layout import EVAL_DIR, TABLE1_METHODS
from omx_lib.motion.canonical import load_canonical
from pipeline.common import PARAMS_FILE, load_params, main_guard, motion_set_labels, section, training_motions, typed_config


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("policy", choices=list(TABLE1_METHODS))
    args = ap.parse_args()
    params = load_params()
    cfg: EvaluateStageConfig = typed_config(EvaluateStageConfig, section(params, "evaluate"), "evaluate")
    problem = cfg.problem()
    if problem:
        raise InputError(PARAMS_FILE, problem)
    torch.set_num_threads(cfg.torch_threads)
    motion_sets = motion_set_labels(params)
    sets = evaluation_sets(motion_sets, training_motions(params))
    policy = load_policy(args.policy, cfg.device)
    env_cfg = cfg.env_config(policy.action_prior)
    motions = {}
    for m in dict.fromkeys(sets["full"] + sets["unseen"]):
        motion_file = Path("data/retargeted") / f"{m}.npz"
        if not motion_file.exists():
            raise InputError(motion_file, f"motion '{m}' of the test sets has not been retargeted")
        motions[m] = load_canonical(motion_file)
    episodes, per_motion = evaluate_motions(motions, policy.act, env_cfg, cfg.rollouts, cfg.seed + 1, policy.make_env)
    rows = []
    for r in episodes:
        meta = {"policy": args.policy, "motion": r["motion"], "motion_set": motion_sets[r["motion"]]}
        rows.append(meta | {"trained": r["motion"] in sets["full"]} | r)
    for m, metrics in per_motion.items():
        print(f"{args.policy} on {m}: success {metrics['success_rate']:.2f}, MPJPE {metrics['mpjpe_mm']:.1f} mm")
    by_set = {}
    for name in TEST_SETS:
        members = sets[name]
        set_rows = [r for r in rows if r["motion"] in members]
        by_set[name] = {
            "motions": members,
            "over_episodes": {k: round(v, 4) for k, v in summarize(set_rows).items()} if set_rows else None,
            "over_motions": mean_over_motions({m: per_motion[m] for m in members}) if members else None,
        }
    EVAL_DIR.mkdir(parents=True, exist_ok=True)
    write_parquet(EVAL_DIR / f"{args.policy}.parquet", rows)
    record = {"policy": args.policy, "method": TABLE1_METHODS[args.policy], "evaluate": asdict(cfg)}
    write_json(EVAL_DIR / f"{args.policy}.json", record | {"env": asdict(env_cfg), "sets": by_set, "motions": per_motion})


if __name__ == "__main__":
    main_guard(main)
