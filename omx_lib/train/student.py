"""Distil the experts of some motions into one student (flow or MLP): what the distill stage and the
experiment stages (Q2 scalability, Q3 capacity) share."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import torch
from torch import nn

from omx_lib.errors import InputError
from omx_lib.layout import EXPERTS_DIR
from omx_lib.motion.canonical import Motion, load_canonical
from omx_lib.policy.flow import FlowPolicyConfig
from omx_lib.policy.loaders import build_student, load_expert
from omx_lib.sim.config import EnvConfig, distillation
from omx_lib.sim.env import TrackingEnv
from omx_lib.sim.fingerprint import resume_key
from omx_lib.sim.obs_layout import student_inputs
from omx_lib.train.dagger import DaggerConfig, DistillResult, ExpertPanel, distill
from omx_lib.train.dagger_data import SCHEMA_VERSION as DAGGER_SCHEMA_VERSION
from omx_lib.train.distributed import Ranks, launch, rank_device, rank_seed


@dataclass(frozen=True)
class DistillStageConfig:
    num_envs: int = 64
    backend: str = "batch"
    device: str = "cpu"
    torch_threads: int = 1
    # Distillation processes on this host: one per GPU (cuda:0..P-1, NCCL) or CPU processes (gloo),
    # each with num_envs / processes worlds (omx_lib.train.distributed).
    processes: int = 1
    eval_rollouts: int = 10
    # Experts below this evaluation success are distilled anyway (the CPU demo's are), with a warning
    # here and in the reports: a student of failing experts learns to fail.
    min_expert_success: float = 0.9
    # torch.set_float32_matmul_precision for the student's rollouts and training: "high" lets a GPU's
    # tensor cores run float32 matmuls in TF32 (10-bit mantissa); "highest" is float32 throughout.
    matmul_precision: str = "highest"
    dagger: DaggerConfig = field(default_factory=DaggerConfig)


@dataclass
class Distilled:
    student: nn.Module
    student_cfg: dict
    library: list[Motion]  # the motions, in the order given
    env_cfg: EnvConfig
    expert_seed: int  # the experts' own seed (their evaluations use seed + 1)
    keyed: dict  # everything the student was made from (config.json)
    result: DistillResult
    weak_experts: dict[str, float]  # motion -> evaluation success, for experts below min_expert_success

    def act(self, obs: dict[str, torch.Tensor]) -> torch.Tensor:
        with torch.no_grad():
            return self.student.act(*student_inputs(obs))


def _expert_env(motions: list[str]) -> dict:
    """The experts' env settings; all experts must share the action convention."""
    envs = {m: json.loads((EXPERTS_DIR / m / "config.json").read_text())["env"] for m in motions}
    if len({e["action_prior"] for e in envs.values()}) > 1:
        raise InputError(EXPERTS_DIR, f"experts disagree on action_prior ({sorted(envs)}): distill experts of one convention")
    return envs[motions[0]]


def distill_student(
    kind: str,
    motions: list[str],
    cfg: DistillStageConfig,
    flow_cfg: FlowPolicyConfig,
    mlp_depth: int,
    out: Path,
    data_dir: Path,
    log_name: str,
    timing_file: Path | None = None,
) -> Distilled:
    """DAgger-distil the experts of `motions` (models/experts/<m>/) into a fresh student of `kind`
    (flow, or the MLP with `flow_cfg`'s parameter count), in the distillation env; checkpoints to
    out/checkpoint.pt (resumed when it matches), the rounds' rows to `data_dir` and, given
    `timing_file`, their wall-clock times there."""
    expert_env = _expert_env(motions)
    expert_success = {m: json.loads((EXPERTS_DIR / m / "metrics.json").read_text())["success_rate"] for m in motions}
    weak = {m: s for m, s in sorted(expert_success.items()) if s < cfg.min_expert_success}
    for m, s in weak.items():
        print(
            f"WARNING: the expert of {m} succeeds in {s:.0%} of its evaluation episodes "
            f"(below dagger.min_expert_success = {cfg.min_expert_success:.0%}); distilling it anyway"
        )
    motion_files = [Path("data/retargeted") / f"{m}.npz" for m in motions]
    env_cfg = distillation(
        expert_env["action_prior"], cfg.dagger.seed,
        num_envs=cfg.num_envs, backend=cfg.backend, device=cfg.device, action_check_every=cfg.dagger.steps_per_round,
    )  # fmt: skip
    with torch.random.fork_rng():
        _, student_cfg = build_student(kind, flow_cfg, mlp_depth)
    keyed = {"student": kind, "student_cfg": student_cfg, "dagger": asdict(cfg.dagger), "env": asdict(env_cfg)}
    keyed |= {"processes": cfg.processes, "matmul_precision": cfg.matmul_precision}
    # What a checkpoint must match to be resumed: everything but the number of rounds, and rounds
    # on disk this code can read.
    resumable = keyed | {"dagger": asdict(cfg.dagger) | {"rounds": None}, "dagger_schema": DAGGER_SCHEMA_VERSION}
    fingerprint = resume_key(resumable, [EXPERTS_DIR / m / "checkpoint.pt" for m in motions] + motion_files)
    out.mkdir(parents=True, exist_ok=True)
    checkpoint = out / "checkpoint.pt"
    job = _Job(
        kind, flow_cfg, mlp_depth, motions, motion_files, env_cfg, cfg.dagger,
        data_dir, checkpoint, fingerprint, log_name, cfg.matmul_precision, timing_file,
    )  # fmt: skip
    if cfg.processes == 1:
        student, result = _distill_rank(Ranks(), job, cfg.torch_threads)
    else:
        student, result = launch(_distill_rank, cfg.processes, cfg.device, job, cfg.torch_threads)
    library = [load_canonical(f) for f in motion_files]
    return Distilled(student.to(cfg.device).eval(), student_cfg, library, env_cfg, int(expert_env["seed"]), keyed, result, weak)


@dataclass(frozen=True)
class _Job:
    """What a distillation process needs to build its own env, experts and student."""

    kind: str
    flow_cfg: FlowPolicyConfig
    mlp_depth: int
    motions: list[str]
    motion_files: list[Path]
    env_cfg: EnvConfig
    dagger: DaggerConfig
    data_dir: Path
    checkpoint: Path
    fingerprint: str
    log_name: str
    matmul_precision: str = "highest"
    timing_file: Path | None = None


def _distill_rank(ranks: Ranks, job: _Job, torch_threads: int) -> tuple[nn.Module, DistillResult]:
    """One process's distillation, its share of the worlds on its own device: the student (on the
    CPU) and the rounds' result."""
    torch.set_num_threads(torch_threads)
    torch.set_float32_matmul_precision(job.matmul_precision)
    device = rank_device(job.env_cfg.device, ranks.rank)
    torch.manual_seed(job.dagger.seed)
    library = [load_canonical(f) for f in job.motion_files]
    experts = ExpertPanel([load_expert(EXPERTS_DIR / m, device) for m in job.motions])
    student, _ = build_student(job.kind, job.flow_cfg, job.mlp_depth)
    if ranks.rank:  # the flow loss's noise of its own; rank 0's is the one-process run's
        torch.manual_seed(rank_seed(job.dagger.seed, ranks.rank))
    worlds = job.env_cfg.num_envs // ranks.world_size
    env_cfg = replace(job.env_cfg, num_envs=worlds, device=device, seed=rank_seed(job.env_cfg.seed, ranks.rank))
    env = TrackingEnv(env_cfg, library)
    student = student.to(device)
    result = distill(
        env, student, experts, job.motions, job.dagger, job.data_dir, job.checkpoint, job.fingerprint, job.log_name,
        ranks=ranks, timing_file=job.timing_file,
    )  # fmt: skip
    return student.cpu(), result
