"""Tracking metrics on constructed trajectories with hand-computed values."""

import math

import numpy as np
import pytest
import torch

from omx_lib.eval.metrics import dacc_mm_per_frame2, dvel_mm_per_frame, episode_metrics
from omx_lib.sim.tmath import quat_from_rotvec

T, N, DT = 50, 13, 0.02


def _torso(yaw_rate: float = 0.0):
    t = torch.arange(T, dtype=torch.float32) * DT
    pos = torch.stack([t * 0.5, torch.zeros(T), torch.full((T,), 1.0)], -1)
    quat = quat_from_rotvec(torch.stack([torch.zeros(T), torch.zeros(T), yaw_rate * t], -1))
    return pos, quat


def _bodies(torso_pos, torso_quat, local):
    from omx_lib.sim.tmath import quat_apply

    return torso_pos[:, None] + quat_apply(torso_quat[:, None].expand(-1, N, -1), local.expand(T, -1, -1))


def test_constant_10mm_offset_gives_mpjpe_10():
    local = torch.randn(N, 3) * 0.3
    ref_torso, rob_torso = _torso(), _torso(yaw_rate=1.0)  # robot turned and elsewhere: alignment removes it
    rob_torso = (rob_torso[0] + torch.tensor([0.3, -0.2, 0.05]), rob_torso[1])
    offset = torch.tensor([0.0, 0.0, 0.010])  # 10 mm in the torso frame, every body
    ref = _bodies(*ref_torso, local)
    rob = _bodies(*rob_torso, local + offset)
    vel = torch.zeros(T, N, 3)
    m = episode_metrics(rob, ref, rob_torso, ref_torso, vel, vel, DT, timed_out=True)
    assert m.mpjpe_mm == pytest.approx(10.0, abs=1e-3)
    assert m.dvel_mm_per_frame == 0.0 and m.dacc_mm_per_frame2 == 0.0
    assert m.success and m.steps == T


def test_velocity_error_in_mm_per_frame():
    ref = torch.zeros(T, N, 3)
    rob = torch.zeros(T, N, 3)
    rob[..., 0] = 0.5  # 0.5 m/s off -> 0.5 * 0.02 s = 10 mm per frame
    assert dvel_mm_per_frame(rob, ref, DT) == pytest.approx(10.0)


def test_acceleration_error_skips_the_step_after_a_reset():
    t = torch.arange(T, dtype=torch.float32) * DT
    ref = torch.zeros(T, N, 3)
    rob = torch.zeros(T, N, 3)
    rob[..., 2] = (2.0 * t)[:, None]  # constant 2 m/s^2 -> 2 * 0.02^2 * 1000 = 0.8 mm/frame^2
    reset = torch.zeros(T, dtype=torch.bool)
    reset[0] = True
    assert dacc_mm_per_frame2(rob, ref, DT, reset) == pytest.approx(0.8, rel=1e-4)
    rob[25:] += 5.0  # a velocity jump at a reset (step 25) must not count
    reset[25] = True
    assert dacc_mm_per_frame2(rob, ref, DT, reset) == pytest.approx(0.8, rel=1e-4)
    reset[25] = False
    # Counted, the 8.7 m/s jump adds 1000 * 0.02^2 * 433 m/s^2 / 49 steps = 3.5 mm/frame^2.
    assert dacc_mm_per_frame2(rob, ref, DT, reset) == pytest.approx(0.8 * 48 / 49 + 0.4 * 5 * math.sqrt(3) / 0.02 / 49, rel=5e-3)


def test_failed_episode_is_not_a_success():
    z = torch.zeros(T, N, 3)
    torso = _torso()
    m = episode_metrics(z, z, torso, torso, z, z, DT, timed_out=False)
    assert not m.success and math.isclose(m.mpjpe_mm, 0.0, abs_tol=1e-6)


def test_mean_over_motions_averages_metrics_and_sums_counts():
    from omx_lib.eval.rollout import mean_over_motions

    per_motion = {"walk": {"mpjpe_mm": 40.0, "episodes": 10, "clips": 1}, "squat": {"mpjpe_mm": 60.0, "episodes": 30, "clips": 3}}
    assert mean_over_motions(per_motion) == {"mpjpe_mm": 50.0, "episodes": 40, "clips": 4}


def test_a_policy_that_falls_at_the_first_step_counts_in_every_episode():
    """Every episode counts, however short: success 0 over all the rollouts, none dropped."""
    from omx_lib.eval.rollout import evaluate_episodes
    from omx_lib.motion.bvh import human_from_clip
    from omx_lib.motion.retarget import RetargetConfig, retarget_human
    from omx_lib.motion.synthetic import generate
    from omx_lib.sim.config import EnvConfig, TerminationConfig

    motion, _ = retarget_human(human_from_clip(generate("walk"), "walk"), RetargetConfig(progress=False))
    # Thresholds no state can meet: every episode terminates after its first step.
    cfg = EnvConfig(terminations=TerminationConfig(anchor_z_m=-1.0, anchor_gravity=-1.0, end_effector_z_m=-1.0))
    metrics = evaluate_episodes(motion, lambda obs: torch.zeros(obs["actor"].shape[0], 29), cfg, rollouts=5, seed=0).metrics
    assert metrics.episodes == 5 and metrics.success_rate == 0.0
    assert np.isfinite(metrics.mpjpe_mm) and np.isnan(metrics.dacc_mm_per_frame2)


def test_success_interval_is_the_wilson_score_interval():
    """The Wilson interval at z = 1.96, worked by hand: 10/10 -> 0.722-1, 9/10 -> 0.596-0.982."""
    from omx_lib.report.common import success_interval

    assert success_interval(1.0, 10) == pytest.approx((0.7225, 1.0), abs=1e-4)
    assert success_interval(0.9, 10) == pytest.approx((0.5958, 0.9821), abs=1e-4)
    assert success_interval(0.0, 10) == pytest.approx((0.0, 0.2775), abs=1e-4)
    low, high = success_interval(0.99, 200)
    assert low < 0.99 < high and high - low < 0.05


def test_the_experts_report_states_the_rollouts_and_the_interval_it_measured():
    from omx_lib.report.experts import experts_markdown

    record = {"motion": "walk", "iterations": 5, "env_steps": 100, "success_rate": 0.99, "mpjpe_mm": 34.0,
              "dvel_mm_per_frame": 8.0, "dacc_mm_per_frame2": 2.8, "episodes": 200, "clips": 2}  # fmt: skip
    report = experts_markdown([record], synthetic=True)
    assert "with 100 rollouts" in report
    assert "| 0.99 (0.96-1.00) | 34.0 |" in report
