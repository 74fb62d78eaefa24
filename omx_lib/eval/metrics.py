"""Tracking metrics exactly as the appendix ("Evaluation Protocol and Metrics") defines them.

Inputs are one episode's per-control-step body states over the tracked bodies. Positions are made
root-relative by expressing both the robot's and the reference's bodies in their own torso frame
(position and orientation), which aligns the reference to the robot's torso pose; the torso itself
is left out since its relative error is zero by construction.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from omx_lib.sim.tmath import quat_apply_inverse


@dataclass
class EpisodeMetrics:
    mpjpe_mm: float
    dvel_mm_per_frame: float
    dacc_mm_per_frame2: float
    success: bool
    steps: int


def torso_relative(body_pos_w: torch.Tensor, torso_pos_w: torch.Tensor, torso_quat_w: torch.Tensor) -> torch.Tensor:
    """(T, N, 3) body positions in the torso frame of the same step."""
    n = body_pos_w.shape[1]
    return quat_apply_inverse(torso_quat_w[:, None].expand(-1, n, -1), body_pos_w - torso_pos_w[:, None])


def mpjpe_mm(robot_rel: torch.Tensor, ref_rel: torch.Tensor) -> float:
    """1000 * mean over steps of the mean over bodies of |p_ref - p_rob| (positions already aligned)."""
    return float(1000.0 * torch.linalg.norm(ref_rel - robot_rel, dim=-1).mean())


def dvel_mm_per_frame(robot_vel_w: torch.Tensor, ref_vel_w: torch.Tensor, dt_s: float) -> float:
    return float(1000.0 * dt_s * torch.linalg.norm(ref_vel_w - robot_vel_w, dim=-1).mean())


def dacc_mm_per_frame2(robot_vel_w: torch.Tensor, ref_vel_w: torch.Tensor, dt_s: float, reset_step: torch.Tensor) -> float:
    """Accelerations by backward differences of velocity; the step right after a reset is excluded
    (`reset_step[t]` is True when step t is the first one after a reset)."""
    acc_rob = (robot_vel_w[1:] - robot_vel_w[:-1]) / dt_s
    acc_ref = (ref_vel_w[1:] - ref_vel_w[:-1]) / dt_s
    err = torch.linalg.norm(acc_ref - acc_rob, dim=-1).mean(-1)
    keep = ~reset_step[1:]
    if not keep.any():
        return float("nan")
    return float(1000.0 * dt_s**2 * err[keep].mean())


def episode_metrics(
    robot_pos_w: torch.Tensor,
    ref_pos_w: torch.Tensor,
    robot_torso: tuple[torch.Tensor, torch.Tensor],
    ref_torso: tuple[torch.Tensor, torch.Tensor],
    robot_vel_w: torch.Tensor,
    ref_vel_w: torch.Tensor,
    dt_s: float,
    timed_out: bool,
) -> EpisodeMetrics:
    """All metrics of one episode: (T, N, 3) tracked-body positions and velocities, torso poses
    (T, 3) and (T, 4). An episode is a success when it ended by time-out."""
    reset_step = torch.zeros(robot_pos_w.shape[0], dtype=torch.bool)
    reset_step[0] = True
    return EpisodeMetrics(
        mpjpe_mm=mpjpe_mm(torso_relative(robot_pos_w, *robot_torso), torso_relative(ref_pos_w, *ref_torso)),
        dvel_mm_per_frame=dvel_mm_per_frame(robot_vel_w, ref_vel_w, dt_s),
        dacc_mm_per_frame2=dacc_mm_per_frame2(robot_vel_w, ref_vel_w, dt_s, reset_step),
        success=timed_out,
        steps=int(robot_pos_w.shape[0]),
    )
