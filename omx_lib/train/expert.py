"""The expert runner: one PPO tracking expert per motion, trained here or taken from a shipped
(GPU-trained, committed) checkpoint, then evaluated and exported.

Training resumes from `checkpoint.pt` when the stage config (minus its budget) and the motion are
unchanged. A shipped expert (`models/shipped_experts/<motion>/`: checkpoint and provenance) is
used as it is when `source` is "shipped"; its recorded env fingerprint is compared with the
current env's, and every difference is returned for the stage and the reports to state.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path

import torch

from omx_lib.errors import InputError
from omx_lib.io import write_json
from omx_lib.layout import EXPERTS_DIR, SHIPPED_EXPERTS_DIR
from omx_lib.motion.canonical import Motion
from omx_lib.sim.config import EnvConfig, expert_training
from omx_lib.sim.env import TrackingEnv
from omx_lib.sim.fingerprint import env_fingerprint, fingerprint_changes, resume_key
from omx_lib.train.ppo import PpoConfig, load_checkpoint, make_runner, save_checkpoint


@dataclass(frozen=True)
class ExpertStageConfig:
    num_envs: int = 64
    iterations: int = 300
    backend: str = "batch"
    device: str = "cpu"
    action_prior: bool = False  # True: PD target q_ref + alpha a instead of the paper's q0 + alpha a
    adaptive_sampling: bool = True
    seed: int = 0
    eval_rollouts: int = 10
    log_every: int = 10
    checkpoint_every: int = 25
    torch_threads: int = 1
    nthread: int = 0  # physics threads of the CPU backend (0: all cores)
    compile_env: bool = False  # torch.compile the env's per-step terms (EnvConfig.compile)
    init_noise_std: float = 1.0  # BeyondMimic's; smaller starts with less action-rate penalty
    max_train_minutes: float = 0.0  # stop training early after this wall time (0: run all iterations)
    # Termination curriculum: thresholds start at this multiple of the paper's and reach them
    # linearly after `termination_curriculum_iterations` (0: off). Evaluation always uses the paper's.
    termination_curriculum_iterations: int = 0
    termination_curriculum_start_scale: float = 1.5
    # "shipped": use the committed GPU-trained expert of the motion when there is one; "train": train here.
    source: str = "shipped"
    # Where training starts: "scratch" (a fresh policy) or "shipped" (the motion's shipped expert's
    # weights and optimizer: fine-tuning after its reference moved; iterations count from 0).
    init: str = "scratch"

    def env_config(self) -> EnvConfig:
        return expert_training(
            self.action_prior, self.adaptive_sampling, self.seed,
            num_envs=self.num_envs, backend=self.backend, device=self.device, nthread=self.nthread,
            action_check_every=PpoConfig.num_steps_per_env, compile=self.compile_env,
        )  # fmt: skip

    def ppo_config(self) -> PpoConfig:
        return PpoConfig(init_noise_std=self.init_noise_std)


@dataclass(frozen=True)
class ScratchStageConfig(ExpertStageConfig):
    """The from-scratch multi-motion baseline (BeyondMimic-style): the expert runner over every
    training motion at once. Its budget is `env_steps`, not `iterations`."""

    env_steps: int = 0  # PPO env steps; 0: the sum of the experts' (the students' teachers' budget)

    def with_budget(self, env_steps: int) -> ScratchStageConfig:
        per_iteration = self.num_envs * PpoConfig.num_steps_per_env
        return replace(self, iterations=max(1, -(-env_steps // per_iteration)))


# Budget, evaluation and thread knobs do not change what a checkpoint holds, so they do not stop a resume.
NOT_RESUME_KEYS = (
    "iterations", "env_steps", "eval_rollouts", "max_train_minutes", "source", "nthread", "torch_threads", "compile_env",
)  # fmt: skip


def experts_env_steps(motions: list[str]) -> int:
    """The sum of the env steps of the experts of `motions` (the from-scratch baseline's matched budget)."""
    return sum(int(json.loads((EXPERTS_DIR / m / "metrics.json").read_text())["env_steps"]) for m in motions)


def termination_scale(cfg: ExpertStageConfig, iteration: int) -> float:
    if cfg.termination_curriculum_iterations <= 0:
        return 1.0
    progress = min(1.0, iteration / cfg.termination_curriculum_iterations)
    return cfg.termination_curriculum_start_scale + (1.0 - cfg.termination_curriculum_start_scale) * progress


@dataclass
class TrainedExpert:
    runner: object  # rsl_rl OnPolicyRunner
    env_cfg: EnvConfig
    curve: list[dict]  # one row per logged iteration; no wall-clock fields, so reruns are byte-identical
    timing: dict  # train_wall_s and the wall time at each logged row (machine-dependent, kept apart)
    source: str  # "trained" or "shipped"
    provenance: dict | None = None  # of a shipped expert
    env_changes: list[str] | None = None  # shipped: how the current env differs from its training env


def train(cfg: ExpertStageConfig, name: str, motions: list[Motion], motion_files: list[Path], out: Path) -> TrainedExpert:
    """Train (or resume) in `out` one tracking policy over `motions`: an expert (one motion) or the
    from-scratch multi-motion baseline (motion and phase sampled per episode, adaptively).
    checkpoint.pt and timing.json are written every `checkpoint_every` iterations and at the end.
    `max_train_minutes` bounds the training time summed over the runs resumed (timing.json's
    train_wall_s), so a stage stopped after its budget was spent does not train again."""
    env_cfg, ppo = cfg.env_config(), cfg.ppo_config()
    checkpoint, timing_file = out / "checkpoint.pt", out / "timing.json"
    torch.manual_seed(cfg.seed)
    runner, vec = make_runner(TrackingEnv(env_cfg, motions), ppo)
    fingerprint = resume_key({k: v for k, v in asdict(cfg).items() if k not in NOT_RESUME_KEYS}, motion_files)
    curve: list[dict] = []
    timing: dict = {"train_wall_s": 0.0, "row_wall_s": []}
    resumed = False
    if checkpoint.exists():
        extra = load_checkpoint(runner, checkpoint)
        resumed = extra.get("fingerprint") == fingerprint
        if resumed:
            curve = extra["curve"]
            if timing_file.exists():
                timing = json.loads(timing_file.read_text())
            print(f"{name}: resuming at iteration {runner.current_learning_iteration}")
        else:
            # A stale checkpoint (another config or motion): start over exactly as a fresh run does,
            # so the same seed gives the same policy whether or not a stale checkpoint was there.
            torch.manual_seed(cfg.seed)
            runner, vec = make_runner(TrackingEnv(env_cfg, motions), ppo)
    if not resumed and cfg.init == "shipped":
        start_from = SHIPPED_EXPERTS_DIR / name / "checkpoint.pt"
        if not start_from.exists():
            raise InputError(start_from, "expert.init: shipped, but this motion has no shipped expert")
        load_checkpoint(runner, start_from)
        runner.current_learning_iteration = 0
        print(f"{name}: starting from the weights of {start_from}")
    earlier_wall_s = timing["train_wall_s"]  # training time of the runs this one resumes
    start = time.time()
    done_steps = runner.current_learning_iteration
    env = vec.env
    budget_s = 60.0 * cfg.max_train_minutes if cfg.max_train_minutes else float("inf")
    last_iteration = cfg.iterations
    if earlier_wall_s >= budget_s:
        print(f"{name}: its {cfg.max_train_minutes} min budget was spent in the runs resumed; not training again")
        last_iteration = done_steps

    def save() -> None:
        save_checkpoint(runner, checkpoint, {"fingerprint": fingerprint, "curve": curve})
        write_json(timing_file, timing)

    for it in range(done_steps, last_iteration):
        env.termination_scale = termination_scale(cfg, it)
        runner.learn(1)
        runner.current_learning_iteration = it + 1
        timing["train_wall_s"] = round(earlier_wall_s + time.time() - start, 1)
        if (it + 1) % cfg.log_every == 0 or it + 1 == cfg.iterations:
            row = {"iteration": it + 1, "env_steps": (it + 1) * cfg.num_envs * ppo.num_steps_per_env} | vec.stats.summary()
            row["nan_resets"] = int(env.nan_resets)
            curve.append(row)
            timing["row_wall_s"].append(timing["train_wall_s"])
            vec.stats.clear()
            print(
                f"{name} it {row['iteration']:5d}  return {row['return']:8.3f}  "
                f"episode {row['length_s']:5.2f} s  success {row['success']:.2f}  ({timing['train_wall_s']:.0f} s)",
                flush=True,
            )
        if (it + 1) % cfg.checkpoint_every == 0:
            save()
        if timing["train_wall_s"] > budget_s:
            print(f"{name}: stopping at iteration {it + 1}, the {cfg.max_train_minutes} min budget is spent")
            break
    # A finished expert resumed only for evaluation keeps its checkpoint byte for byte, so that
    # the distillation stages downstream stay cached.
    if runner.current_learning_iteration > done_steps or not resumed:
        save()
    return TrainedExpert(runner, env_cfg, curve, timing, "trained")


def load_shipped(cfg: ExpertStageConfig, motion: Motion, motion_file: Path, shipped: Path, out: Path) -> TrainedExpert:
    """The shipped expert in `shipped/` (checkpoint.pt, provenance.json), copied to `out` byte for
    byte and loaded into a runner over this stage's env placement (CPU by default)."""
    provenance = json.loads((shipped / "provenance.json").read_text())
    trained_env = config_from_record(EnvConfig, provenance["env"])
    placement = {"num_envs": cfg.num_envs, "backend": cfg.backend, "device": cfg.device, "nthread": cfg.nthread}
    env_cfg = replace(trained_env, **placement, compile=cfg.compile_env)
    changes = fingerprint_changes(provenance["env_fingerprint"], env_fingerprint(trained_env, motion))
    if provenance.get("motion_sha256") != hashlib.sha256(motion_file.read_bytes()).hexdigest():
        changes.append(f"trained on another version of {motion_file} (its retargeting or source changed)")
    if env_cfg.action_prior != cfg.action_prior:
        changes.append(f"trained with action_prior={trained_env.action_prior}, the params say {cfg.action_prior}")
    shutil.copyfile(shipped / "checkpoint.pt", out / "checkpoint.pt")
    runner, _ = make_runner(TrackingEnv(env_cfg, [motion]), cfg.ppo_config())
    extra = load_checkpoint(runner, out / "checkpoint.pt")
    timing = provenance["timing"]
    return TrainedExpert(runner, env_cfg, extra["curve"], timing, "shipped", provenance, changes)


def config_from_record(cls: type, recorded: dict) -> object:
    """A config dataclass from its recorded `asdict()`: nested configs and tuples rebuilt, keys that
    `cls` does not have (a newer or older version's) dropped, missing ones left at their defaults."""
    kwargs = {}
    for f in fields(cls):
        if f.name not in recorded:
            continue
        default, value = getattr(cls(), f.name), recorded[f.name]
        if hasattr(default, "__dataclass_fields__"):
            value = config_from_record(type(default), value)
        elif isinstance(default, tuple):
            value = tuple(value)
        kwargs[f.name] = value
    return cls(**kwargs)


def inference_policy(expert: TrainedExpert) -> Callable[[dict[str, torch.Tensor]], torch.Tensor]:
    from tensordict import TensorDict

    policy = expert.runner.get_inference_policy(device=str(expert.env_cfg.device))

    def act(obs: dict[str, torch.Tensor]) -> torch.Tensor:
        return policy(TensorDict(obs, batch_size=[next(iter(obs.values())).shape[0]]))

    return act
