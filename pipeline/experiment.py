"""Stages scalability@<size> and capacity@<size>: one point of the paper's Q2 or Q3 ->
models/experiments/<experiment>/<point>/ (a folder per run) and reports/metrics/<experiment>/<point>.json.

    python -m pipeline.experiment scalability 2      # Q2: trained on the first 2 expert motions
    python -m pipeline.experiment capacity medium    # Q3: students of size `medium` (params capacity.sizes)

Q2 trains each method of `scalability.methods` (default: the flow student and from-scratch RL) on
the first <size> motions of `expert_motions` and evaluates it on the first `scalability.eval_motions`
of them, the same motions at every size. Q3 trains each of `capacity.methods` (the flow student and
the MLP with the same parameter count) at the flow size <size> on every expert motion and evaluates
it there. Every run trains at the `experiments` budget (its `dagger` and `scratch` keys override
those sections) for each of `experiments.seeds`, and is evaluated under Table 1's conditions
(params `evaluate`).
"""

from __future__ import annotations

import argparse
from dataclasses import asdict, replace

import torch

from omx_lib.errors import InputError
from omx_lib.eval.policies import EvaluateStageConfig
from omx_lib.io import write_json
from omx_lib.layout import EVAL_DIR, EXPERIMENTS_DIR
from omx_lib.motion.canonical import load_canonical
from omx_lib.policy.loaders import flow_config
from omx_lib.train.experiments import METHODS, Budget, evaluate_run, motion_file, over_seeds, train_run
from omx_lib.train.expert import ScratchStageConfig, experts_env_steps
from pipeline.common import PARAMS_FILE, load_params, main_guard, section, training_motions, typed_config
from pipeline.distill import distill_config

EXPERIMENTS = ("scalability", "capacity")
DEFAULT_METHODS = {"scalability": ["flow", "scratch"], "capacity": ["flow", "mlp_unified"]}


def experiment_budget(params: dict) -> Budget:
    """Params `experiments`: seeds, and overrides of the `dagger` and `scratch` sections."""
    values = section(params, "experiments")
    unknown = sorted(set(values) - {"seeds", "dagger", "scratch"})
    if unknown:
        raise InputError(PARAMS_FILE, f"experiments: unknown keys {unknown} (known: ['dagger', 'scratch', 'seeds'])")
    seeds = values.get("seeds")
    if not isinstance(seeds, list) or not seeds or not all(isinstance(s, int) for s in seeds) or len(set(seeds)) < len(seeds):
        raise InputError(PARAMS_FILE, f"experiments.seeds must be a list of distinct integers, not {seeds!r}")
    overrides = {k: values.get(k) or {} for k in ("dagger", "scratch")}
    for key, value in overrides.items():
        if not isinstance(value, dict):
            raise InputError(PARAMS_FILE, f"experiments.{key} must be a mapping of {key} keys")
    distill = distill_config(section(params, "dagger") | overrides["dagger"], "experiments.dagger")
    scratch = section(params, "scratch") | overrides["scratch"]
    scratch_cfg: ScratchStageConfig = typed_config(ScratchStageConfig, scratch, "experiments.scratch")
    if scratch_cfg.env_steps < 0:
        steps = scratch_cfg.env_steps
        raise InputError(PARAMS_FILE, f"experiments.scratch.env_steps must be >= 0 (0: the experts' sum), not {steps}")
    depth = int(section(params, "mlp_unified").get("depth", 3))
    return Budget(tuple(seeds), distill, scratch_cfg, depth)


def methods_of(params: dict, experiment: str) -> list[str]:
    methods = section(params, experiment).get("methods", DEFAULT_METHODS[experiment])
    bad = [m for m in methods if m not in METHODS] if isinstance(methods, list) else methods
    if not methods or bad:
        raise InputError(PARAMS_FILE, f"{experiment}.methods: {bad!r} not among {list(METHODS)}")
    return methods


def point_setup(params: dict, experiment: str, point: str, trained: list[str]) -> tuple[list[str], list[str], dict]:
    """The point's training motions, evaluation motions and flow-policy params."""
    values = section(params, experiment)
    if experiment == "scalability":
        sizes, first = values.get("library_sizes"), values.get("eval_motions")
        if not point.isdigit() or not 1 <= int(point) <= len(trained):
            raise InputError(PARAMS_FILE, f"scalability: library size {point!r} must be 1..{len(trained)} (the expert motions)")
        if not isinstance(first, int) or not 1 <= first <= int(point):
            message = f"scalability.eval_motions must be 1..{point} (the library sizes are {sizes}), not {first!r}"
            raise InputError(PARAMS_FILE, message)
        return trained[: int(point)], trained[:first], section(params, "flow")
    sizes = values.get("sizes")
    if not isinstance(sizes, dict) or point not in sizes or not isinstance(sizes[point] or {}, dict):
        raise InputError(PARAMS_FILE, f"capacity.sizes: no mapping for size {point!r} (sizes: {sorted(sizes or {})})")
    return trained, trained, section(params, "flow") | (sizes[point] or {})


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("experiment", choices=EXPERIMENTS)
    ap.add_argument("point")
    args = ap.parse_args()
    params = load_params()
    budget = experiment_budget(params)
    methods = methods_of(params, args.experiment)
    trained = training_motions(params)
    if not trained:
        raise InputError(PARAMS_FILE, "expert_motions is empty: the experiments train on them")
    motions, eval_names, flow_values = point_setup(params, args.experiment, args.point, trained)
    flow_cfg = flow_config(flow_values, PARAMS_FILE)
    evaluation: EvaluateStageConfig = typed_config(EvaluateStageConfig, section(params, "evaluate"), "evaluate")
    problem = evaluation.problem()
    if problem:
        raise InputError(PARAMS_FILE, problem)
    env_steps = budget.scratch.env_steps or experts_env_steps(motions)
    budget = replace(budget, scratch=budget.scratch.with_budget(env_steps))
    torch.set_num_threads(budget.distill.torch_threads)
    eval_motions = {m: load_canonical(motion_file(m)) for m in eval_names}
    folder = EXPERIMENTS_DIR / args.experiment / args.point
    runs = []
    for method in methods:
        for seed in budget.seeds:
            run = train_run(method, seed, motions, flow_cfg, budget, folder / f"{method}-seed{seed}")
            runs.append(evaluate_run(run, eval_motions, evaluation))
            success, mpjpe = runs[-1]["over_episodes"]["success_rate"], runs[-1]["over_episodes"]["mpjpe_mm"]
            print(f"{args.experiment}@{args.point} {method} seed {seed}: success {success:.2f}, MPJPE {mpjpe:.1f} mm", flush=True)
    record = {
        "experiment": args.experiment, "point": args.point, "library": motions, "eval_motions": eval_names,
        "flow": asdict(flow_cfg), "budget": {"seeds": list(budget.seeds), "distill": asdict(budget.distill),
        "scratch": asdict(budget.scratch), "scratch_env_steps": env_steps}, "evaluate": asdict(evaluation),
    }  # fmt: skip
    write_json(EVAL_DIR / args.experiment / f"{args.point}.json", record | {"over_seeds": over_seeds(runs), "runs": runs})


if __name__ == "__main__":
    main_guard(main)
