"""Stage posttrain: residual PPO on top of the frozen flow policy -> models/residual/.

Params `posttrain`: `mc` (the paper's actuator model in the loop instead of ideal PD servos),
`adr` (the "Aggressive" randomization column and the relaxed terminations), `ps` (the knee
negative-power penalty, weight -10), `actuator` (`nominal`: the paper's table; `identified`: with
the effects the sysid stage accepted, `models/actuator/identified.yaml`).
`dvc exp run -S posttrain.adr=false ...` runs the paper's ablation grid.

Training resumes from `checkpoint.pt` (written every `checkpoint_every` iterations) when it was
written under the same config minus the budget, the same base policy, motions, identified model
and env code; `max_train_minutes` bounds the training time over all the runs resumed.

Evaluation, whatever the flags, in the conditions of `omx_lib.sim.config.POSTTRAIN_EVAL_CONDITIONS`:
`actuator` (the actuator model, moderate randomization, flat floor), `aggressive` (the actuator model
with the aggressive column: rough terrain, 5-10 ms delays, restitution, larger initial noise), both
under the standard termination thresholds, and `aggressive_relaxed` (the same under the relaxed
training thresholds, as the paper evaluates). Base policy alone and base + residual, on every clip
of every expert motion with the same seeds -> metrics.json. Each finished evaluation is kept in
`evaluations.partial.json` until metrics.json is written, so a stage stopped in its evaluations
(a GPU call's deadline) evaluates only the rest when rerun.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from functools import partial
from pathlib import Path

import torch
import yaml

from omx_lib.digest import file_sha256
from omx_lib.errors import InputError
from omx_lib.eval.resumable import ResumableResults
from omx_lib.eval.rollout import evaluate_episodes, mean_over_motions
from omx_lib.io import write_csv, write_json
from omx_lib.layout import RESIDUAL_DIR
from omx_lib.motion.canonical import Motion, load_canonical
from omx_lib.policy.export import FlowWithResidual, export_residual_onnx
from omx_lib.policy.flow import FlowSampler
from omx_lib.policy.loaders import load_flow
from omx_lib.policy.metadata import RESIDUAL_INPUTS, policy_metadata
from omx_lib.sim.actuator import ActuatorParams, identified_params, proposed_effects
from omx_lib.sim.config import POSTTRAIN_EVAL_CONDITIONS, EnvConfig, post_training
from omx_lib.sim.env import TrackingEnv
from omx_lib.sim.fingerprint import resume_key
from omx_lib.train.posttrain import RESIDUAL_PPO, ResidualEnv, make_residual_runner, train_residual
from pipeline.common import PARAMS_FILE, load_params, main_guard, section, training_motions, typed_config

OUT_DIR = RESIDUAL_DIR
FLOW_DIR = Path("models/flow")
ACTUATORS = ("nominal", "identified", "identified_with_proposed")
IDENTIFIED = Path("models/actuator/identified.yaml")


@dataclass(frozen=True)
class PosttrainStageConfig:
    mc: bool = True
    adr: bool = True
    ps: bool = True
    actuator: str = "nominal"
    num_envs: int = 64
    iterations: int = 100
    max_train_minutes: float = 0.0  # stop training early after this wall time (0: run all iterations)
    backend: str = "batch"
    device: str = "cpu"
    init_noise_std: float = 0.1
    knee_power_weight: float = -10.0
    eval_rollouts: int = 10
    seed: int = 0
    torch_threads: int = 1
    checkpoint_every: int = 25  # iterations between the checkpoints a stopped stage resumes from


# Budget, evaluation and thread knobs do not change what a checkpoint holds, so they do not stop a resume.
NOT_RESUME_KEYS = ("iterations", "max_train_minutes", "eval_rollouts", "torch_threads", "checkpoint_every")


def actuator(cfg: PosttrainStageConfig) -> tuple[ActuatorParams | None, float]:
    """The actuator parameters (None: nominal) and the identified command delay (ms) to add."""
    if cfg.actuator == "nominal":
        return None, 0.0
    if not IDENTIFIED.exists():
        why = f"posttrain.actuator is '{cfg.actuator}' but there is no identified model (run the sysid stage)"
        raise InputError(IDENTIFIED, why)
    records = yaml.safe_load(IDENTIFIED.read_text())["logs"]
    proposed = cfg.actuator == "identified_with_proposed"
    if proposed:
        for log, e, adopted in proposed_effects(records):
            what = "adopted" if adopted else "not adopted (not a lookup in the joint angle)"
            print(f"{Path(log).name}: proposed effect on {e['joint']}, {e['formula']}: {what}")
    return identified_params(records, cfg.device, proposed)


def main() -> None:
    params = load_params()
    cfg: PosttrainStageConfig = typed_config(PosttrainStageConfig, section(params, "posttrain"), "posttrain")
    if cfg.actuator not in ACTUATORS:
        raise InputError(PARAMS_FILE, f"posttrain.actuator: '{cfg.actuator}' is not one of {list(ACTUATORS)}")
    torch.set_num_threads(cfg.torch_threads)
    torch.manual_seed(cfg.seed)
    motions = training_motions(params)
    if not motions:
        raise InputError(PARAMS_FILE, "expert_motions is empty: post-training needs the distilled motions")
    library = [load_canonical(Path("data/retargeted") / f"{m}.npz") for m in motions]
    flow_env = json.loads((FLOW_DIR / "config.json").read_text())["env"]
    base = load_flow(FLOW_DIR, cfg.device)
    params, extra_delay_ms = actuator(cfg)
    placement = {"num_envs": cfg.num_envs, "backend": cfg.backend, "device": cfg.device, "seed": cfg.seed}
    placement["action_check_every"] = RESIDUAL_PPO.num_steps_per_env
    prior, knee_w = flow_env["action_prior"], cfg.knee_power_weight
    train_cfg = post_training(prior, cfg.mc, cfg.adr, cfg.ps, knee_w, extra_delay_ms, **placement)
    env = ResidualEnv(TrackingEnv(train_cfg, library, actuator_params=params), base)
    ppo = replace(RESIDUAL_PPO, init_noise_std=cfg.init_noise_std)
    runner, vec = make_residual_runner(env, ppo)
    trained_on = {k: v for k, v in asdict(cfg).items() if k not in NOT_RESUME_KEYS}
    trained_on["base"] = file_sha256(FLOW_DIR / "checkpoint.pt")
    if cfg.actuator != "nominal":
        trained_on["identified"] = file_sha256(IDENTIFIED)
    fingerprint = resume_key(trained_on, [Path("data/retargeted") / f"{m}.npz" for m in motions])
    steps_per_iteration = cfg.num_envs * ppo.num_steps_per_env
    curve = train_residual(
        runner, vec, cfg.iterations, cfg.max_train_minutes, steps_per_iteration, OUT_DIR, fingerprint, cfg.checkpoint_every
    )
    deployed = FlowWithResidual(FlowSampler(base), runner.alg.actor.as_onnx(verbose=False))
    meta = policy_metadata("flow_residual", train_cfg, RESIDUAL_INPUTS, {"posttrain": asdict(cfg)})
    export_residual_onnx(deployed, OUT_DIR / "policy.onnx", meta)

    residual = runner.get_inference_policy(device=cfg.device)

    def make_env(c: EnvConfig, m: list) -> ResidualEnv:
        return ResidualEnv(TrackingEnv(c, m, actuator_params=params), base)

    def post(obs: dict) -> torch.Tensor:
        from tensordict import TensorDict

        return residual(TensorDict(obs, batch_size=[obs["actor"].shape[0]]))

    def base_only(obs: dict) -> torch.Tensor:
        return torch.zeros(obs["actor"].shape[0], 29, device=obs["actor"].device)

    eval_cfgs = {c: replace(post_training(prior, True, spec.aggressive, True, knee_w, extra_delay_ms, **placement),
                            terminations=spec.terminations) for c, spec in POSTTRAIN_EVAL_CONDITIONS.items()}  # fmt: skip
    done = ResumableResults(OUT_DIR / "evaluations.partial.json", {
        "trained_on": fingerprint, "residual": file_sha256(OUT_DIR / "checkpoint.pt"), "rollouts": cfg.eval_rollouts,
        "eval_env": {c: asdict(v) for c, v in eval_cfgs.items()},
    })  # fmt: skip

    def evaluate(motion: Motion, policy: Callable, eval_cfg: EnvConfig) -> dict:
        evaluation = evaluate_episodes(motion, policy, eval_cfg, cfg.eval_rollouts, seed=cfg.seed + 1, make_env=make_env)
        return evaluation.metrics.as_dict()

    results = {}
    for condition, eval_cfg in eval_cfgs.items():
        results[condition] = {"base": {}, "posttrained": {}}
        for m, motion in zip(motions, library, strict=True):
            for name, policy in (("base", base_only), ("posttrained", post)):
                run = partial(evaluate, motion, policy, eval_cfg)
                metrics = results[condition][name][m] = done.get(f"{condition}/{name}/{m}", run)
                print(
                    f"{condition}: {name} on {m}: success {metrics['success_rate']:.2f}, MPJPE {metrics['mpjpe_mm']:.1f} mm, "
                    f"torque clipped in {100 * metrics['torque_clipped_share']:.1f} % of substeps"
                )
    write_csv(OUT_DIR / "curve.csv", curve)
    write_json(
        OUT_DIR / "config.json",
        {"stage": asdict(cfg), "train_env": asdict(train_cfg), "eval_env": {k: asdict(v) for k, v in eval_cfgs.items()}},
    )
    means = {c: {name: mean_over_motions(r[name]) for name in r} for c, r in results.items()}
    write_json(OUT_DIR / "metrics.json", {"flags": {"mc": cfg.mc, "adr": cfg.adr, "ps": cfg.ps}} | means | {"motions": results})
    done.close()


if __name__ == "__main__":
    main_guard(main)
