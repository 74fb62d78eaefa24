"""Stage train_expert@<motion>: PPO tracking expert for one motion -> models/experts/<motion>/.

Writes checkpoint.pt (kept between runs, so an interrupted stage resumes where it stopped),
policy.onnx, config.json, curve.csv (one row per logged iteration) and metrics.json (success,
MPJPE, dvel, dacc over the motion's 10 s clips, 10 rollouts each).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import torch

from omx_lib.eval.rollout import evaluate_motion
from omx_lib.io import write_csv, write_json
from omx_lib.motion.canonical import load_canonical
from omx_lib.sim.config import EnvConfig
from omx_lib.sim.env import TrackingEnv
from omx_lib.train.ppo import PpoConfig, export_onnx, load_checkpoint, make_runner, save_checkpoint
from pipeline.common import load_params, main_guard, section, typed_config

OUT_DIR = Path("models/experts")


@dataclass(frozen=True)
class ExpertStageConfig:
    num_envs: int = 64
    iterations: int = 300
    backend: str = "batch"
    device: str = "cpu"
    action_prior: bool = False
    adaptive_sampling: bool = True
    seed: int = 0
    eval_rollouts: int = 10
    log_every: int = 10
    checkpoint_every: int = 25
    torch_threads: int = 1
    init_noise_std: float = 1.0  # BeyondMimic's; smaller starts with less action-rate penalty
    max_train_minutes: float = 0.0  # stop training early after this wall time (0: run all iterations)
    # Termination curriculum: thresholds start at this multiple of the paper's and reach them
    # linearly after `termination_curriculum_iterations` (0: off). Evaluation always uses the paper's.
    termination_curriculum_iterations: int = 0
    termination_curriculum_start_scale: float = 1.5


def _fingerprint(cfg: ExpertStageConfig, motion_file: Path) -> str:
    """What a checkpoint must match to be resumed: the stage config (minus the budget) and the motion."""
    keyed = asdict(cfg) | {"iterations": None, "eval_rollouts": None, "max_train_minutes": None}
    h = hashlib.sha256(json.dumps(keyed, sort_keys=True).encode())
    h.update(motion_file.read_bytes())
    return h.hexdigest()[:16]


def termination_scale(cfg: ExpertStageConfig, iteration: int) -> float:
    if cfg.termination_curriculum_iterations <= 0:
        return 1.0
    progress = min(1.0, iteration / cfg.termination_curriculum_iterations)
    return cfg.termination_curriculum_start_scale + (1.0 - cfg.termination_curriculum_start_scale) * progress


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("name")
    args = ap.parse_args()
    cfg: ExpertStageConfig = typed_config(ExpertStageConfig, section(load_params(), "expert"), "expert")
    torch.set_num_threads(cfg.torch_threads)
    motion_file = Path("data/retargeted") / f"{args.name}.npz"
    motion = load_canonical(motion_file)
    out = OUT_DIR / args.name
    out.mkdir(parents=True, exist_ok=True)
    env_cfg = EnvConfig(
        num_envs=cfg.num_envs,
        backend=cfg.backend,
        device=cfg.device,
        action_prior=cfg.action_prior,
        adaptive_sampling=cfg.adaptive_sampling,
        seed=cfg.seed,
        action_check_every=PpoConfig.num_steps_per_env,
    )
    torch.manual_seed(cfg.seed)
    ppo = PpoConfig(init_noise_std=cfg.init_noise_std)
    runner, vec = make_runner(TrackingEnv(env_cfg, [motion]), ppo)
    fingerprint = _fingerprint(cfg, motion_file)
    checkpoint = out / "checkpoint.pt"
    curve: list[dict] = []
    earlier_wall_s = 0.0  # training time of the runs this one resumes
    if checkpoint.exists():
        extra = load_checkpoint(runner, checkpoint)
        if extra.get("fingerprint") == fingerprint:
            curve = extra["curve"]
            earlier_wall_s = extra.get("train_wall_s", 0.0)
            print(f"{args.name}: resuming at iteration {runner.current_learning_iteration}")
        else:
            runner, vec = make_runner(TrackingEnv(env_cfg, [motion]), ppo)
    start = time.time()
    done_steps = runner.current_learning_iteration
    env = vec.env
    for it in range(done_steps, cfg.iterations):
        env.termination_scale = termination_scale(cfg, it)
        runner.learn(1)
        runner.current_learning_iteration = it + 1
        if (it + 1) % cfg.log_every == 0 or it + 1 == cfg.iterations:
            row = {"iteration": it + 1, "env_steps": (it + 1) * cfg.num_envs * ppo.num_steps_per_env} | vec.stats.summary()
            row["nan_resets"] = int(env.nan_resets)
            row["wall_s"] = round(earlier_wall_s + time.time() - start, 1)
            curve.append(row)
            vec.stats.clear()
            print(
                f"{args.name} it {row['iteration']:5d}  return {row['return']:8.3f}  "
                f"episode {row['length_s']:5.2f} s  success {row['success']:.2f}  ({row['wall_s']:.0f} s)",
                flush=True,
            )
        if (it + 1) % cfg.checkpoint_every == 0:
            wall_s = earlier_wall_s + time.time() - start
            save_checkpoint(runner, checkpoint, {"fingerprint": fingerprint, "curve": curve, "train_wall_s": wall_s})
        if cfg.max_train_minutes and time.time() - start > 60.0 * cfg.max_train_minutes:
            print(f"{args.name}: stopping at iteration {it + 1}, the {cfg.max_train_minutes} min budget is spent")
            break
    train_wall_s = earlier_wall_s + time.time() - start
    # A finished expert resumed only for evaluation keeps its checkpoint byte for byte, so that
    # the distillation stages downstream (which fingerprint it) stay cached.
    if runner.current_learning_iteration > done_steps or not checkpoint.exists():
        save_checkpoint(runner, checkpoint, {"fingerprint": fingerprint, "curve": curve, "train_wall_s": train_wall_s})
    else:
        train_wall_s = earlier_wall_s

    policy = runner.get_inference_policy(device=str(env_cfg.device))
    metrics = evaluate_motion(motion, lambda obs: policy(obs_td(obs)), env_cfg, rollouts=cfg.eval_rollouts, seed=cfg.seed + 1)
    export_onnx(runner, out / "policy.onnx")
    write_csv(out / "curve.csv", curve)
    write_json(
        out / "config.json", {"stage": asdict(cfg), "env": asdict(env_cfg), "ppo": asdict(ppo), "motion": str(motion_file)}
    )
    # The iterations actually run: fewer than configured when max_train_minutes stopped training.
    iterations = runner.current_learning_iteration
    record = {"motion": args.name, "iterations": iterations, "env_steps": iterations * cfg.num_envs * ppo.num_steps_per_env}
    write_json(out / "metrics.json", record | metrics.as_dict() | {"train_wall_s": round(train_wall_s, 1)})
    print(f"{args.name}: success {metrics.success_rate:.2f}, MPJPE {metrics.mpjpe_mm:.1f} mm over {metrics.episodes} episodes")


def obs_td(obs: dict[str, torch.Tensor]):
    from tensordict import TensorDict

    return TensorDict(obs, batch_size=[next(iter(obs.values())).shape[0]])


if __name__ == "__main__":
    main_guard(main)
