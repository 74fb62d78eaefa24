"""The paper's scaling experiments as grids of training runs: Q2 (scalability: the flow student and
from-scratch RL trained on nested libraries of growing size, all evaluated on the same first
motions) and Q3 (capacity: flow and MLP students of growing size on the same data and recipe).

A point of an experiment trains every method of it for every seed at the experiment budget (one
DAgger and one PPO budget for all points, so that only the library or the size changes), then
evaluates each run under Table 1's conditions. A run's folder holds its checkpoint, so an
interrupted stage resumes run by run.
"""

from __future__ import annotations

import shutil
import statistics
from dataclasses import dataclass, replace
from pathlib import Path

from omx_lib.eval.policies import EvaluateStageConfig
from omx_lib.eval.rollout import Policy, evaluate_motions, summarize
from omx_lib.motion.canonical import Motion, load_canonical
from omx_lib.policy.flow import FlowPolicyConfig, parameter_count
from omx_lib.policy.loaders import load_expert
from omx_lib.train.expert import ScratchStageConfig, train
from omx_lib.train.student import DistillStageConfig, distill_student

STUDENT_METHODS = ("flow", "mlp_unified")
METHODS = (*STUDENT_METHODS, "scratch")
# What the reports plot: the metrics of a run's evaluation, averaged over its episodes.
RUN_METRICS = ("success_rate", "mpjpe_mm", "dvel_mm_per_frame", "dacc_mm_per_frame2")


@dataclass(frozen=True)
class Budget:
    """Every run of an experiment trains at this budget (params `experiments`, over `dagger`/`scratch`)."""

    seeds: tuple[int, ...]
    distill: DistillStageConfig
    scratch: ScratchStageConfig
    mlp_depth: int


@dataclass
class Run:
    method: str
    seed: int
    parameters: int
    act: Policy
    action_prior: bool


def motion_file(name: str) -> Path:
    return Path("data/retargeted") / f"{name}.npz"


def train_run(method: str, seed: int, motions: list[str], flow_cfg: FlowPolicyConfig, budget: Budget, folder: Path) -> Run:
    """Train (or resume in `folder`) one run of `method` on `motions` with `seed`."""
    if method in STUDENT_METHODS:
        cfg = replace(budget.distill, dagger=replace(budget.distill.dagger, seed=seed))
        made = distill_student(method, motions, cfg, flow_cfg, budget.mlp_depth, folder, folder / "dagger", folder.name)
        shutil.rmtree(folder / "dagger", ignore_errors=True)  # the rounds' rows: the run's checkpoint is what a resume needs
        return Run(method, seed, parameter_count(made.student), made.act, made.env_cfg.action_prior)
    if method == "scratch":
        cfg = replace(budget.scratch, seed=seed)
        files = [motion_file(m) for m in motions]
        folder.mkdir(parents=True, exist_ok=True)
        trained = train(cfg, folder.name, [load_canonical(f) for f in files], files, folder)
        actor = load_expert(folder, cfg.device)
        return Run(method, seed, parameter_count(actor), lambda obs: actor(obs["actor"]), trained.env_cfg.action_prior)
    raise ValueError(f"unknown method {method!r}: one of {METHODS}")


def evaluate_run(run: Run, eval_motions: dict[str, Motion], cfg: EvaluateStageConfig) -> dict:
    """One run evaluated on `eval_motions` under Table 1's conditions: the metrics over all episodes
    and per motion."""
    rows, per_motion = evaluate_motions(eval_motions, run.act, cfg.env_config(run.action_prior), cfg.rollouts, cfg.seed + 1)
    record = {"method": run.method, "seed": run.seed, "parameters": run.parameters}
    return record | {"over_episodes": {k: round(v, 4) for k, v in summarize(rows).items()}, "motions": per_motion}


def over_seeds(runs: list[dict]) -> dict[str, dict[str, dict[str, float]]]:
    """Method -> metric -> mean, standard deviation (over seeds, n - 1), min, max and n, of the
    runs' over-episode metrics."""
    out: dict[str, dict[str, dict[str, float]]] = {}
    for method in dict.fromkeys(r["method"] for r in runs):
        mine = [r for r in runs if r["method"] == method]
        out[method] = {}
        for key in RUN_METRICS:
            values = [r["over_episodes"][key] for r in mine]
            spread = statistics.stdev(values) if len(values) > 1 else float("nan")
            out[method][key] = {
                "mean": round(statistics.fmean(values), 4), "std": round(spread, 4),
                "min": min(values), "max": max(values), "n": len(values),
            }  # fmt: skip
        out[method]["parameters"] = {"mean": statistics.fmean(r["parameters"] for r in mine), "n": len(mine)}
    return out
