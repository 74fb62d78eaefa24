"""Stage distill@<student>: DAgger distillation of the experts into one student.

`flow` (the flow-matching policy) -> models/flow/, `mlp_unified` (the MSE MLP baseline of the
paper's Table 1, parameter count matched to the flow policy) -> models/mlp_unified/. Each round's
rollouts go to data/dagger/<student>/ as Parquet. Writes checkpoint.pt after every round (an
interrupted stage resumes at the next round), policy.onnx, config.json, curve.csv (one row per
round) and metrics.json (the tracking metrics per expert motion, same clips and seeds as the
experts' own evaluation).
"""

from __future__ import annotations

import argparse
import json
import shutil
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import torch

from omx_lib.errors import InputError
from omx_lib.eval.rollout import evaluate_motion, mean_over_motions
from omx_lib.io import write_atomic, write_csv, write_json
from omx_lib.layout import EXPERTS_DIR, STUDENT_DIRS
from omx_lib.motion.canonical import load_canonical
from omx_lib.policy.export import export_student_onnx
from omx_lib.policy.flow import PAPER_FLOW, FlowPolicy, FlowPolicyConfig, FlowSampler, parameter_count
from omx_lib.policy.mlp import MlpPolicy, MlpPolicyConfig, matched_hidden
from omx_lib.sim.config import EnvConfig
from omx_lib.sim.env import TrackingEnv
from omx_lib.sim.obs_layout import HISTORY_STEPS, student_inputs
from omx_lib.train.dagger import DaggerConfig, ExpertPanel, collect_round, load_expert, round_summary, train_on_rounds
from omx_lib.train.dagger_data import write_round
from omx_lib.train.ppo import PpoConfig
from omx_lib.train.resume import config_fingerprint
from pipeline.common import PARAMS_FILE, load_params, main_guard, section, typed_config

DATA_DIR = Path("data/dagger")
FLOW_PRESETS = {"small": FlowPolicyConfig(), "paper": PAPER_FLOW}


@dataclass(frozen=True)
class DistillStageConfig:
    num_envs: int = 64
    backend: str = "batch"
    device: str = "cpu"
    torch_threads: int = 1
    eval_rollouts: int = 10
    dagger: DaggerConfig = field(default_factory=DaggerConfig)


def flow_config(values: dict) -> FlowPolicyConfig:
    values = dict(values)
    preset = values.pop("preset", "small")
    if preset not in FLOW_PRESETS:
        raise InputError(PARAMS_FILE, f"flow.preset: '{preset}' is not one of {sorted(FLOW_PRESETS)}")
    for key in ("token_mlp", "head_mlp"):
        if key in values:
            values[key] = tuple(values[key])
    known = set(asdict(FlowPolicyConfig()))
    unknown = sorted(set(values) - known)
    if unknown:
        raise InputError(PARAMS_FILE, f"flow: unknown keys {unknown}")
    return replace(FLOW_PRESETS[preset], **values)


def build_student(name: str, flow_cfg: FlowPolicyConfig, mlp_depth: int) -> tuple[torch.nn.Module, dict]:
    flow = FlowPolicy(flow_cfg)
    if name == "flow":
        return flow, asdict(flow_cfg)
    hidden = matched_hidden(MlpPolicyConfig(), parameter_count(flow), mlp_depth)
    cfg = MlpPolicyConfig(hidden=hidden)
    return MlpPolicy(cfg), asdict(cfg)


def _expert_env(motions: list[str]) -> dict:
    """The experts' env settings; all experts must share the action convention."""
    envs = {}
    for m in motions:
        path = EXPERTS_DIR / m / "config.json"
        envs[m] = json.loads(path.read_text())["env"]
    priors = {e["action_prior"] for e in envs.values()}
    if len(priors) > 1:
        raise InputError(EXPERTS_DIR, f"experts disagree on action_prior ({sorted(envs)}): distill experts of one convention")
    return envs[motions[0]]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("student", choices=sorted(STUDENT_DIRS))
    args = ap.parse_args()
    params = load_params()
    values = dict(section(params, "dagger"))
    dagger_keys = set(asdict(DaggerConfig()))
    dagger = typed_config(DaggerConfig, {k: v for k, v in values.items() if k in dagger_keys}, "dagger")
    cfg: DistillStageConfig = typed_config(
        DistillStageConfig, {k: v for k, v in values.items() if k not in dagger_keys} | {"dagger": dagger}, "dagger"
    )
    flow_cfg = flow_config(section(params, "flow"))
    mlp_depth = int(section(params, "mlp_unified").get("depth", 3))
    motions = list(params.get("expert_motions") or [])
    if not motions:
        raise InputError(PARAMS_FILE, "expert_motions is empty: distillation needs at least one expert")
    torch.set_num_threads(cfg.torch_threads)
    torch.manual_seed(dagger.seed)

    out, data_dir = STUDENT_DIRS[args.student], DATA_DIR / args.student
    expert_env = _expert_env(motions)
    motion_files = [Path("data/retargeted") / f"{m}.npz" for m in motions]
    library = [load_canonical(f) for f in motion_files]
    ppo = PpoConfig()
    experts = ExpertPanel(
        [
            load_expert(EXPERTS_DIR / m / "checkpoint.pt", list(ppo.hidden_dims), ppo.activation, 160).to(cfg.device)
            for m in motions
        ]
    )
    env_cfg = EnvConfig(
        num_envs=cfg.num_envs, backend=cfg.backend, device=cfg.device, action_prior=expert_env["action_prior"],
        adaptive_sampling=False, history_steps=HISTORY_STEPS, seed=dagger.seed,
        action_check_every=dagger.steps_per_round,
    )  # fmt: skip
    student, student_cfg = build_student(args.student, flow_cfg, mlp_depth)
    student = student.to(cfg.device)
    optimizer = torch.optim.Adam(student.parameters(), lr=dagger.learning_rate)
    keyed = {"student": args.student, "student_cfg": student_cfg, "dagger": asdict(dagger), "env": asdict(env_cfg)}
    # What a checkpoint must match to be resumed: everything but the number of rounds.
    resumable = keyed | {"dagger": asdict(dagger) | {"rounds": None}}
    fingerprint = config_fingerprint(resumable, [EXPERTS_DIR / m / "checkpoint.pt" for m in motions] + motion_files)
    checkpoint = out / "checkpoint.pt"
    curve: list[dict] = []
    start_round = 0
    if checkpoint.exists():
        state = torch.load(checkpoint, weights_only=False)
        if state["fingerprint"] == fingerprint:
            student.load_state_dict(state["student"])
            optimizer.load_state_dict(state["optimizer"])
            start_round, curve = state["rounds_done"], state["curve"]
            print(f"{args.student}: resuming after round {start_round}")
    if start_round == 0 and data_dir.exists():
        shutil.rmtree(data_dir)  # rounds of another configuration
    for stale in data_dir.glob("round=*") if data_dir.exists() else []:
        if int(stale.name.split("=")[1]) >= start_round:
            shutil.rmtree(stale)  # a round interrupted before its checkpoint

    env = TrackingEnv(env_cfg, library)
    student.eval()
    for r in range(start_round, dagger.rounds):
        t0 = time.time()
        rows, motion_of_row = collect_round(
            env, student, experts, dagger.steps_per_round, dagger.beta(r), dagger.seed * 10_000 + r
        )
        write_round(data_dir, r, motions, motion_of_row, rows)
        t_collect = time.time() - t0
        kept = list(range(max(0, r + 1 - dagger.keep_rounds), r + 1))
        loss = train_on_rounds(student, optimizer, data_dir, kept, dagger, seed=r)
        row = {"round": r + 1, "beta": dagger.beta(r), **round_summary(rows), "loss": loss}
        row |= {"collect_s": round(t_collect, 1), "train_s": round(time.time() - t0 - t_collect, 1)}
        curve.append(row)
        print(
            f"{args.student} round {r + 1:3d}  loss {loss:.4f}  student-expert rmse {row['student_expert_rmse']:.3f}  "
            f"episode {row['mean_episode_steps']:.0f} steps  ({row['collect_s']:.0f} s + {row['train_s']:.0f} s)",
            flush=True,
        )
        state = {"fingerprint": fingerprint, "rounds_done": r + 1, "curve": curve}
        state |= {"student": student.state_dict(), "optimizer": optimizer.state_dict()}
        write_atomic(checkpoint, lambda p, s=state: torch.save(s, p))

    def policy(obs: dict[str, torch.Tensor]) -> torch.Tensor:
        with torch.no_grad():
            return student.act(*student_inputs(obs))

    per_motion = {}
    for m, motion in zip(motions, library, strict=True):
        eval_cfg = replace(env_cfg, num_envs=cfg.eval_rollouts)
        metrics = evaluate_motion(motion, policy, eval_cfg, rollouts=cfg.eval_rollouts, seed=int(expert_env["seed"]) + 1)
        per_motion[m] = metrics.as_dict()
        print(f"{args.student} on {m}: success {metrics.success_rate:.2f}, MPJPE {metrics.mpjpe_mm:.1f} mm")
    module = FlowSampler(student) if args.student == "flow" else student
    export_student_onnx(module, out / "policy.onnx", with_noise=args.student == "flow")
    write_csv(out / "curve.csv", curve)
    write_json(out / "config.json", keyed | {"motions": motions, "parameters": parameter_count(student)})
    mean = mean_over_motions(per_motion)
    write_json(out / "metrics.json", {"student": args.student, "rounds": len(curve), "mean": mean, "motions": per_motion})


if __name__ == "__main__":
    main_guard(main)
