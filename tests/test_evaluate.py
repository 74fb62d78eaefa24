"""Table 1's evaluation: test sets, per-episode rows, reproducibility, the report, the videos."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from omx_lib.eval.rollout import EPISODE_COLUMNS, evaluate_episodes, summarize
from omx_lib.eval.test_sets import evaluation_sets
from omx_lib.motion.bvh import human_from_clip
from omx_lib.motion.retarget import RetargetConfig, retarget_human
from omx_lib.motion.synthetic import generate
from omx_lib.sim.config import EnvConfig


@pytest.fixture(scope="module")
def walk():
    motion, _ = retarget_human(human_from_clip(generate("walk"), "walk"), RetargetConfig(progress=False))
    return motion


def test_evaluation_sets_follow_the_papers_definitions():
    labels = {"walk": "standard", "jump": "extreme", "kick": "extreme", "u0": "unseen", "u1": "unseen"}
    sets = evaluation_sets(labels, ["walk", "jump"])
    # kick has no expert: the paper's extreme set is part of its training library.
    assert sets == {"full": ["walk", "jump"], "extreme": ["jump"], "unseen": ["u0", "u1"]}
    with pytest.raises(ValueError, match="held-out 'unseen' set"):
        evaluation_sets(labels, ["walk", "u1"])


def _noisy_policy(obs: dict[str, torch.Tensor]) -> torch.Tensor:
    """Stochastic like the flow policy: draws from the global torch generator every step."""
    return 0.3 * torch.randn(obs["actor"].shape[0], 29)


def test_the_same_seed_gives_bit_identical_episodes_and_another_seed_does_not(walk):
    cfg = EnvConfig()
    first = evaluate_episodes(walk, _noisy_policy, cfg, rollouts=3, seed=5)
    torch.randn(7)  # the caller's generator state must not matter
    again = evaluate_episodes(walk, _noisy_policy, cfg, rollouts=3, seed=5)
    other = evaluate_episodes(walk, _noisy_policy, cfg, rollouts=3, seed=6)
    # repr: exact floats, and NaN (no actuator model: no clipped share) equal to itself.
    assert repr(first.episodes) == repr(again.episodes) and repr(first.metrics) == repr(again.metrics)
    assert repr(first.episodes) != repr(other.episodes)


def test_episode_rows_cover_every_clip_and_rollout_and_average_to_the_metrics(walk):
    result = evaluate_episodes(walk, _noisy_policy, EnvConfig(actuator_model=True), rollouts=3, seed=0)
    rows = result.episodes
    assert [(r["clip"], r["rollout"]) for r in rows] == [(c, i) for c in range(result.metrics.clips) for i in range(3)]
    assert all(tuple(r) == EPISODE_COLUMNS for r in rows)
    assert result.metrics.episodes == len(rows)
    assert result.metrics.success_rate == pytest.approx(np.mean([r["success"] for r in rows]))
    assert result.metrics.mpjpe_mm == pytest.approx(np.mean([r["mpjpe_mm"] for r in rows]))
    # Under the actuator model every episode has a clipped-torque share in [0, 1], weighted by its steps.
    shares = np.array([r["torque_clipped_share"] for r in rows])
    steps = np.array([r["steps"] for r in rows])
    assert ((shares >= 0) & (shares <= 1)).all()
    assert result.metrics.torque_clipped_share == pytest.approx((shares * steps).sum() / steps.sum())


def test_summarize_weighs_episodes_equally_and_shares_by_steps():
    base = {"mpjpe_mm": 0.0, "dvel_mm_per_frame": 0.0, "dacc_mm_per_frame2": float("nan"), "torque_clipped_share": 0.0}
    rows = [base | {"steps": 1, "success": False, "mpjpe_mm": 100.0, "knee_braking_share": 1.0}]
    rows += [base | {"steps": 99, "success": True, "mpjpe_mm": 20.0, "dacc_mm_per_frame2": 2.0, "knee_braking_share": 0.0}]
    s = summarize(rows)
    assert s["success_rate"] == 0.5 and s["mpjpe_mm"] == 60.0 and s["dacc_mm_per_frame2"] == 2.0
    assert s["knee_braking_share"] == pytest.approx(0.01) and s["episodes"] == 2


def _eval_record(method: str, success: float, extreme: bool) -> dict:
    agg = {"success_rate": success, "mpjpe_mm": 50.0, "dvel_mm_per_frame": 5.0, "dacc_mm_per_frame2": 2.0, "episodes": 20}
    per_motion = {"walk": agg | {"episodes": 10}, "u0": agg | {"episodes": 10}}
    return {
        "method": method,
        "evaluate": {"rollouts": 10, "seed": 0, "actuator_model": False},
        "sets": {
            "full": {"motions": ["walk"], "over_episodes": agg},
            "extreme": {"motions": ["walk"] if extreme else [], "over_episodes": agg if extreme else None},
            "unseen": {"motions": ["u0"], "over_episodes": agg},
        },
        "motions": per_motion,
    }


def test_table1_marks_empty_sets_an_unmatched_budget_and_all_failing_policies():
    from omx_lib.report.common import all_fail_banner
    from omx_lib.report.table1 import table1_markdown

    evals = {p: _eval_record(p, 0.0, False) for p in ("scratch", "mlp_unified")}
    md = table1_markdown(evals, {"env_steps": 1000, "experts_env_steps": 100_000}, True, ["flow_walk.gif"])
    assert "Every policy in this report fails every evaluation episode" in md
    assert "| scratch | 50.00 | 5.00 | 2.00 | 0.0 (0/20; 0-16) | – | – | – | – | 50.00 | 0.0 (0/20; 0-16) |" in md
    assert "not the paper's matched budget" in md and "synthetic" in md
    assert "| *paper: OmniXtreme (pretrain + post-train)* | 30.93 |" in md and "(videos/flow_walk.gif)" in md
    assert all_fail_banner([0.0, 0.0]) and not all_fail_banner([0.0, 0.1]) and not all_fail_banner([])  # no policy, no claim
    working = table1_markdown({"flow": _eval_record("flow", 0.9, True)}, {"env_steps": 10, "experts_env_steps": 10}, False, [])
    assert "fails every evaluation episode" not in working and "| flow | 50.00 | 5.00 | 2.00 | 90.0 (18/20; 70-97) | 50.00 |" in (
        working
    )


def test_video_frames_show_the_robot_moving_and_its_ghost(walk):
    from omx_lib.eval.video import record_rollout, render_frames

    robot, ref, _ = record_rollout(walk, lambda obs: torch.zeros(obs["actor"].shape[0], 29), EnvConfig(), seconds=0.4)
    assert robot.shape == ref.shape == (len(robot), 36) and len(robot) > 1
    # The reference walks on: frames 0.4 s apart show it (and the camera) elsewhere.
    stepped = np.stack([ref[0], ref[0] + np.r_[[0.3, 0.0, 0.0], np.zeros(33)]])
    frames = render_frames(stepped, stepped, 96, 72)
    assert frames[0].shape == (72, 96, 3) and frames[0].std() > 10.0  # not blank
    assert np.abs(frames[0].astype(int) - frames[1].astype(int)).mean() > 1.0  # the floor moved under the camera
    bent = ref[0].copy()
    bent[7 + 3] += 1.2  # a knee of the robot only: the ghost stays straight
    posed = render_frames(np.stack([bent]), np.stack([ref[0]]), 96, 72)[0]
    ghostless = render_frames(np.stack([bent]), np.stack([bent]), 96, 72)[0]
    assert np.abs(posed.astype(int) - ghostless.astype(int)).sum() > 0


def test_experiment_runs_are_summarized_per_method_over_seeds():
    from omx_lib.train.experiments import RUN_METRICS, over_seeds

    def run(method: str, seed: int, success: float) -> dict:
        metrics = dict.fromkeys(RUN_METRICS, 10.0 * seed) | {"success_rate": success}
        return {"method": method, "seed": seed, "parameters": 100 * (seed + 1), "over_episodes": metrics}

    stats = over_seeds([run("flow", 0, 0.0), run("flow", 1, 0.5), run("flow", 2, 1.0), run("scratch", 0, 0.2)])
    assert list(stats) == ["flow", "scratch"]
    assert stats["flow"]["success_rate"] == {"mean": 0.5, "std": 0.5, "min": 0.0, "max": 1.0, "n": 3}
    assert stats["flow"]["mpjpe_mm"]["mean"] == 10.0 and stats["flow"]["parameters"]["mean"] == 200
    # One seed has no spread (NaN, shown without ±), not a spread of zero.
    assert stats["scratch"]["success_rate"]["n"] == 1 and np.isnan(stats["scratch"]["success_rate"]["std"])
