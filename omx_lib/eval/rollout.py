"""Evaluation rollouts: every 10 s clip of a motion, N rollouts each with the training noise and base
randomization, metrics per episode, then averaged (the appendix's protocol)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass, replace

import numpy as np
import torch

from omx_lib.eval.metrics import EpisodeMetrics, episode_metrics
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


def average(episodes: list[EpisodeMetrics], clips: int, **actuation: float) -> TrackingMetrics:
    return TrackingMetrics(
        success_rate=float(np.mean([e.success for e in episodes])),
        mpjpe_mm=float(np.mean([e.mpjpe_mm for e in episodes])),
        dvel_mm_per_frame=float(np.mean([e.dvel_mm_per_frame for e in episodes])),
        # A one-step episode has no acceleration error (NaN): it counts for success and MPJPE only.
        dacc_mm_per_frame2=float(np.nanmean([e.dacc_mm_per_frame2 for e in episodes])),
        episodes=len(episodes),
        clips=clips,
        **actuation,
    )


COUNTS = ("episodes", "clips")


def mean_over_motions(per_motion: dict[str, dict[str, float]]) -> dict[str, float]:
    """Each metric averaged over the motions (every motion weighs the same, whatever its length);
    the counts of episodes and clips summed."""
    keys = next(iter(per_motion.values())).keys()
    total = {k: sum(m[k] for m in per_motion.values()) for k in keys}
    return {k: v if k in COUNTS else v / len(per_motion) for k, v in total.items()}


@torch.inference_mode()
def evaluate_motion(
    motion: Motion,
    policy: Policy,
    env_cfg: EnvConfig,
    rollouts: int = 10,
    seed: int = 0,
    make_env: Callable[[EnvConfig, list[Motion]], TrackingEnv] = TrackingEnv,
) -> TrackingMetrics:
    """Run `rollouts` episodes on every clip of `motion` (adaptive sampling off, noise and base
    randomization on as in training) and average the per-episode metrics. `make_env` may wrap the
    env (e.g. a base policy under a residual); the wrapper offers the env's episode methods.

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
) -> TrackingMetrics:
    cfg = replace(env_cfg, num_envs=rollouts, adaptive_sampling=False, seed=seed)
    env = make_env(cfg, [motion])
    actuator = env.actuator
    knees = torch.tensor([i for i, j in enumerate(g1.JOINT_NAMES) if j.endswith("_knee_joint")], device=env.device)
    clipped, substeps, braking, steps_alive = 0.0, 0, 0.0, 0
    clips = segment_clips(motion.num_frames, motion.fps)
    episodes: list[EpisodeMetrics] = []
    ids = torch.arange(rollouts, device=env.device)
    zeros = torch.zeros(rollouts, dtype=torch.long, device=env.device)
    tracked = env.tracked[env.tracked != env.anchor]
    for clip in clips:
        obs = env.start_episodes(ids, zeros, zeros + clip.start_frame, zeros + clip.stop_frame - 1)
        alive = torch.ones(rollouts, dtype=torch.bool, device=env.device)
        timed_out = torch.zeros_like(alive)
        steps = torch.zeros(rollouts, dtype=torch.long, device=env.device)
        log: dict[str, list[torch.Tensor]] = {k: [] for k in ("rp", "fp", "rv", "fv", "rtp", "rtq", "ftp", "ftq")}
        for _ in range(clip.num_frames - 1):
            clipped_before = actuator.clipped_substeps.clone() if actuator else None
            obs, _, terminated, time_out, _ = env.step(policy(obs))
            if actuator:
                clipped += float(((actuator.clipped_substeps - clipped_before) * alive).sum())
                substeps += int(alive.sum()) * cfg.decimation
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
            braking += float(((-knee_power_w > cfg.rewards.knee_power_deadband_w).any(-1) & alive).sum())
            steps_alive += int(alive.sum())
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
            episodes.append(
                episode_metrics(
                    s["rp"], s["fp"], (s["rtp"], s["rtq"]), (s["ftp"], s["ftq"]), s["rv"], s["fv"],
                    cfg.control_dt_s, bool(timed_out[i]),
                )
            )  # fmt: skip
    actuation = {"knee_braking_share": braking / max(steps_alive, 1)}
    if actuator:
        actuation["torque_clipped_share"] = clipped / max(substeps, 1)
    return average(episodes, len(clips), **actuation)
