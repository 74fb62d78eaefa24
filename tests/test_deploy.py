"""A deployable ONNX: the metadata round-trips, and the torch-free MuJoCo loop driven by it alone
reproduces the project's own evaluation of the same expert."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import torch

from omx_lib.deploy import onnx_metadata, run_expert
from omx_lib.eval.rollout import evaluate_episodes
from omx_lib.motion.bvh import human_from_clip
from omx_lib.motion.retarget import RetargetConfig, retarget_human
from omx_lib.motion.synthetic import generate
from omx_lib.policy.export import export_actor_onnx
from omx_lib.policy.metadata import EXPERT_INPUTS, policy_metadata
from omx_lib.robot import g1
from omx_lib.sim.config import EnvConfig
from omx_lib.sim.env import TrackingEnv
from omx_lib.train.expert import TrainedExpert, inference_policy
from omx_lib.train.ppo import PpoConfig, make_runner


@pytest.fixture(scope="module")
def squat():
    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    return motion


@pytest.mark.parametrize("action_prior", [False, True])
def test_metadata_round_trips_and_the_deploy_loop_matches_the_evaluation(squat, tmp_path, action_prior):
    torch.manual_seed(0)
    cfg = EnvConfig(num_envs=8, action_prior=action_prior)
    runner, _ = make_runner(TrackingEnv(cfg, [squat]), PpoConfig(num_steps_per_env=8, init_noise_std=0.3))
    runner.learn(2)
    path = tmp_path / "policy.onnx"
    export_actor_onnx(runner, path, policy_metadata("expert", cfg, EXPERT_INPUTS, {"expert": {"seed": 0}}))

    meta = onnx_metadata(path)
    assert meta["joint_names"] == list(g1.JOINT_NAMES) and meta["action_prior"] is action_prior
    assert np.allclose(meta["kp"], g1.KP) and np.allclose(meta["kd"], g1.KD)
    assert np.allclose(meta["action_scale"], g1.ACTION_SCALE)
    assert np.allclose(meta["default_joint_pos"], g1.DEFAULT_JOINT_POS) and meta["control_rate_hz"] == pytest.approx(50.0)
    assert sum(size for _, size in meta["inputs"][0]["terms"]) == 160 and meta["params"] == {"expert": {"seed": 0}}

    plain = replace(cfg, num_envs=1, randomize=False, observation_noise=False)
    expert = TrainedExpert(runner, plain, [], {}, "trained")
    project = evaluate_episodes(squat, inference_policy(expert), plain, rollouts=1, seed=0).metrics
    deployed = run_expert(path, squat)
    assert deployed.success == bool(project.success_rate)
    assert deployed.steps >= 2  # the robot stood for a while: the comparison is not of two instant falls
    assert deployed.mpjpe_mm == pytest.approx(project.mpjpe_mm, rel=0.02)


def test_the_deploy_loop_follows_the_action_convention_its_metadata_claims(squat, tmp_path):
    """The same weights with the metadata claiming the other PD target convention: the deploy loop
    drives them as the project's evaluation does under that convention, not as under the right one.
    (Whether the wrong convention tracks worse is the policy's business: after two PPO iterations the
    two conventions may fall alike.)"""
    import json

    import onnx

    torch.manual_seed(0)
    cfg = EnvConfig(num_envs=8, action_prior=True)
    runner, _ = make_runner(TrackingEnv(cfg, [squat]), PpoConfig(num_steps_per_env=8, init_noise_std=0.3))
    runner.learn(2)
    path = tmp_path / "policy.onnx"
    export_actor_onnx(runner, path, policy_metadata("expert", cfg, EXPERT_INPUTS, {}))
    right = run_expert(path, squat)
    model = onnx.load(str(path))
    for prop in model.metadata_props:
        if prop.key == "action_prior":
            prop.value = json.dumps(False)
    onnx.save_model(model, str(path))
    wrong = run_expert(path, squat)

    def project(action_prior: bool):
        plain = replace(cfg, num_envs=1, randomize=False, observation_noise=False, action_prior=action_prior)
        policy = inference_policy(TrainedExpert(runner, plain, [], {}, "trained"))
        return evaluate_episodes(squat, policy, plain, rollouts=1, seed=0).metrics

    claimed = project(False)
    assert wrong.mpjpe_mm == pytest.approx(claimed.mpjpe_mm, rel=0.02) and wrong.success == bool(claimed.success_rate)
    assert right.mpjpe_mm == pytest.approx(project(True).mpjpe_mm, rel=0.02)
    # The two conventions are told apart here (beyond twice the 2 % matching tolerance), so the matches above mean something.
    assert abs(wrong.mpjpe_mm - right.mpjpe_mm) > 0.04 * right.mpjpe_mm or wrong.steps != right.steps
