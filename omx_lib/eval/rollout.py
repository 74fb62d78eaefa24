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

    def as_dict(self) -> dict:
        return {k: (round(v, 4) if isinstance(v, float) else v) for k, v in asdict(self).items()}


def average(episodes: list[EpisodeMetrics], clips: int) -> TrackingMetrics:
    return TrackingMetrics(
        success_rate=float(np.mean([e.success for e in episodes])),
        mpjpe_mm=float(np.mean([e.mpjpe_mm for e in episodes])),
        dvel_mm_per_frame=float(np.mean([e.dvel_mm_per_frame for e in episodes])),
        dacc_mm_per_frame2=float(np.mean([e.dacc_mm_per_frame2 for e in episodes])),
        episodes=len(episodes),
        clips=clips,
    )


@torch.inference_mode()
def evaluate_motion(motion: Motion, policy: Policy, env_cfg: EnvConfig, rollouts: int = 10, seed: int = 0) -> TrackingMetrics:
    """Run `rollouts` episodes on every clip of `motion` (adaptive sampling off, noise and base
    randomization on as in training) and average the per-episode metrics."""
    cfg = replace(env_cfg, num_envs=rollouts, adaptive_sampling=False, seed=seed)
    env = TrackingEnv(cfg, [motion])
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
            obs, _, terminated, time_out, _ = env.step(policy(obs))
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
            steps += alive.long()
            done = terminated | time_out
            timed_out |= alive & time_out
            alive &= ~done
            if not alive.any():
                break
        stacked = {k: torch.stack(v).cpu() for k, v in log.items()}
        for i in range(rollouts):
            n = int(steps[i])
            if n < 2:
                continue
            s = {k: v[:n, i] for k, v in stacked.items()}
            episodes.append(
                episode_metrics(
                    s["rp"], s["fp"], (s["rtp"], s["rtq"]), (s["ftp"], s["ftq"]), s["rv"], s["fv"],
                    cfg.control_dt_s, bool(timed_out[i]),
                )
            )  # fmt: skip
    return average(episodes, len(clips))
