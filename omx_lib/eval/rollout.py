"""Evaluation rollouts: every 10 s clip of a motion, N rollouts each with the training noise and base
randomization, metrics per episode, then averaged (the appendix's protocol)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass, replace

import numpy as np
import torch

from omx_lib.eval.metrics import episode_metrics
from omx_lib.motion.canonical import Motion
from omx_lib.motion.clips import segment_clips
from omx_lib.robot import g1
from omx_lib.sim.config import EnvConfig
from omx_lib.sim.env import TrackingEnv

Policy = Callable[[dict[str, torch.Tensor]], torch.Tensor]


@dataclass
class TrackingMetrics:
    success_rate: float
    mpjpe_mm: float
    dvel_mm_per_frame: float
    dacc_mm_per_frame2: float
    episodes: int
    clips: int
    # Under the actuator model: share of the substeps (of running episodes) in which the envelope
    # clipped some joint's PD torque, i.e. the policy asked for torque the motors do not have.
    torque_clipped_share: float = float("nan")
    # Share of control steps in which some knee brakes harder than the power-safety deadband.
    knee_braking_share: float = float("nan")

    def as_dict(self) -> dict:
        return {k: (round(v, 4) if isinstance(v, float) else v) for k, v in asdict(self).items()}


def summarize(rows: list[dict]) -> dict:
    """Episode rows (EPISODE_COLUMNS) averaged over the episodes, as the paper averages; the
    actuation shares over all steps of all episodes (a long episode weighs more than a short one)."""
    steps = np.array([r["steps"] for r in rows], dtype=float)

    def mean(key: str) -> float:
        return float(np.mean([r[key] for r in rows]))

    def step_weighted(key: str) -> float:
        return float(np.sum(steps * np.array([r[key] for r in rows])) / steps.sum())

    return {
        "success_rate": mean("success"),
        "mpjpe_mm": mean("mpjpe_mm"),
        "dvel_mm_per_frame": mean("dvel_mm_per_frame"),
        # A one-step episode has no acceleration error (NaN): it counts for success and MPJPE only.
        "dacc_mm_per_frame2": float(np.nanmean([r["dacc_mm_per_frame2"] for r in rows])),
        "episodes": len(rows),
        "torque_clipped_share": step_weighted("torque_clipped_share"),
        "knee_braking_share": step_weighted("knee_braking_share"),
    }


COUNTS = ("episodes", "clips")


def mean_over_motions(per_motion: dict[str, dict[str, float]]) -> dict[str, float]:
    """Each metric averaged over the motions (every motion weighs the same, whatever its length);
    the counts of episodes and clips summed."""
    keys = next(iter(per_motion.values())).keys()
    total = {k: sum(m[k] for m in per_motion.values()) for k in keys}
    return {k: v if k in COUNTS else v / len(per_motion) for k, v in total.items()}


@dataclass
class Evaluation:
    metrics: TrackingMetrics
    # One row per episode: clip, rollout, steps, success, mpjpe_mm, dvel_mm_per_frame,
    # dacc_mm_per_frame2, torque_clipped_share, knee_braking_share (EPISODE_COLUMNS).
    episodes: list[dict]


EPISODE_COLUMNS = (
    "clip", "rollout", "steps", "success", "mpjpe_mm", "dvel_mm_per_frame", "dacc_mm_per_frame2",
    "torque_clipped_share", "knee_braking_share",
)  # fmt: skip


def evaluate_motions(
    motions: dict[str, Motion],
    policy: Policy,
    env_cfg: EnvConfig,
    rollouts: int,
    seed: int,
    make_env: Callable[[EnvConfig, list[Motion]], TrackingEnv] = TrackingEnv,
) -> tuple[list[dict], dict[str, dict]]:
    """`evaluate_episodes` on each named motion: every episode's row (with `motion` and its
    `length_s`), and each motion's averaged metrics."""
    rows, per_motion = [], {}
    for name, motion in motions.items():
        result = evaluate_episodes(motion, policy, env_cfg, rollouts, seed, make_env)
        rows += [{"motion": name} | r | {"length_s": r["steps"] * env_cfg.control_dt_s} for r in result.episodes]
        per_motion[name] = result.metrics.as_dict()
    return rows, per_motion


@torch.inference_mode()
def evaluate_episodes(
    motion: Motion,
    policy: Policy,
    env_cfg: EnvConfig,
    rollouts: int = 10,
    seed: int = 0,
    make_env: Callable[[EnvConfig, list[Motion]], TrackingEnv] = TrackingEnv,
) -> Evaluation:
    """Run `rollouts` episodes on every clip of `motion` (adaptive sampling off, noise and base
    randomization on as in training): every episode's metrics and their average. `make_env` may
    wrap the env (e.g. a base policy under a residual); the wrapper offers the env's episode methods.

    The global torch generator is seeded with `seed` for the evaluation (and restored after) so
    that a stochastic policy, like the flow policy's noise, gives the same numbers every run."""
    devices = [torch.device(env_cfg.device)] if torch.device(env_cfg.device).type == "cuda" else []
    with torch.random.fork_rng(devices=devices):
        torch.manual_seed(seed)
        return _evaluate(motion, policy, env_cfg, rollouts, seed, make_env)


def _evaluate(
    motion: Motion,
    policy: Policy,
    env_cfg: EnvConfig,
    rollouts: int,
    seed: int,
    make_env: Callable[[EnvConfig, list[Motion]], TrackingEnv],
) -> Evaluation:
    cfg = replace(env_cfg, num_envs=rollouts, adaptive_sampling=False, seed=seed)
    env = make_env(cfg, [motion])
    actuator = env.actuator
    knees = torch.tensor([i for i, j in enumerate(g1.JOINT_NAMES) if j.endswith("_knee_joint")], device=env.device)
    clips = segment_clips(motion.num_frames, motion.fps)
    rows: list[dict] = []
    # Per world of the current clip: substeps with a clipped torque, control steps with knee braking.
    clipped = torch.zeros(rollouts, device=env.device)
    braking = torch.zeros(rollouts, device=env.device)
    ids = torch.arange(rollouts, device=env.device)
    zeros = torch.zeros(rollouts, dtype=torch.long, device=env.device)
    tracked = env.tracked[env.tracked != env.anchor]
    for c, clip in enumerate(clips):
        obs = env.start_episodes(ids, zeros, zeros + clip.start_frame, zeros + clip.stop_frame - 1)
        alive = torch.ones(rollouts, dtype=torch.bool, device=env.device)
        timed_out = torch.zeros_like(alive)
        steps = torch.zeros(rollouts, dtype=torch.long, device=env.device)
        clipped.zero_()
        braking.zero_()
        log: dict[str, list[torch.Tensor]] = {k: [] for k in ("rp", "fp", "rv", "fv", "rtp", "rtq", "ftp", "ftq")}
        for _ in range(clip.num_frames - 1):
            clipped_before = actuator.clipped_substeps.clone() if actuator else None
            obs, _, terminated, time_out, _ = env.step(policy(obs))
            if actuator:
                clipped += (actuator.clipped_substeps - clipped_before) * alive
            # Read the state the step ended in: the frame before any auto-reset of finished worlds.
            state, ref = env.last_step_state
            log["rp"].append(state.body_pos_w[:, tracked])
            log["fp"].append(ref.body_pos_w[:, tracked])
            log["rv"].append(state.body_lin_vel_w[:, tracked])
            log["fv"].append(ref.body_lin_vel_w[:, tracked])
            log["rtp"].append(state.body_pos_w[:, env.anchor])
            log["rtq"].append(state.body_quat_w[:, env.anchor])
            log["ftp"].append(ref.body_pos_w[:, env.anchor])
            log["ftq"].append(ref.body_quat_w[:, env.anchor])
            knee_power_w = state.joint_torque_nm[:, knees] * state.qvel[:, 6:][:, knees]
            braking += (-knee_power_w > cfg.rewards.knee_power_deadband_w).any(-1) & alive
            steps += alive.long()
            done = terminated | time_out
            timed_out |= alive & time_out
            alive &= ~done
            if not alive.any():
                break
        stacked = {k: torch.stack(v).cpu() for k, v in log.items()}
        # Every episode counts, however short (the paper's success rate is over all episodes).
        for i in range(rollouts):
            n = int(steps[i])
            s = {k: v[:n, i] for k, v in stacked.items()}
            e = episode_metrics(
                s["rp"], s["fp"], (s["rtp"], s["rtq"]), (s["ftp"], s["ftq"]), s["rv"], s["fv"],
                cfg.control_dt_s, bool(timed_out[i]),
            )  # fmt: skip
            clip_share = float(clipped[i]) / (n * cfg.decimation) if actuator else float("nan")
            rows.append(
                {"clip": c, "rollout": i, "steps": n, "success": e.success, "mpjpe_mm": e.mpjpe_mm,
                 "dvel_mm_per_frame": e.dvel_mm_per_frame, "dacc_mm_per_frame2": e.dacc_mm_per_frame2,
                 "torque_clipped_share": clip_share, "knee_braking_share": float(braking[i]) / n}
            )  # fmt: skip
    return Evaluation(TrackingMetrics(**summarize(rows), clips=len(clips)), rows)
