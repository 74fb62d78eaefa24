"""PPO expert stage: paper hyperparameters, outputs, ONNX export, resume after interruption."""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml

from omx_lib.motion.bvh import human_from_clip
from omx_lib.motion.retarget import RetargetConfig, retarget_human
from omx_lib.motion.synthetic import generate
from omx_lib.train.ppo import PpoConfig
from tests.test_pipeline import _env, workdir  # noqa: F401  (fixture)


def test_ppo_config_is_the_papers_table():
    cfg = PpoConfig().rsl_rl_cfg()
    alg = cfg["algorithm"]
    assert cfg["num_steps_per_env"] == 24
    assert (alg["clip_param"], alg["entropy_coef"], alg["value_loss_coef"]) == (0.2, 0.005, 1.0)
    assert (alg["gamma"], alg["lam"], alg["desired_kl"]) == (0.99, 0.95, 0.01)
    assert (alg["num_learning_epochs"], alg["num_mini_batches"]) == (5, 4)
    assert cfg["actor"]["hidden_dims"] == cfg["critic"]["hidden_dims"] == [512, 256, 128]
    assert cfg["actor"]["activation"] == "elu"


def _train(work: Path, tmp: Path, iterations: int) -> subprocess.CompletedProcess:
    params = yaml.safe_load((work / "params.yaml").read_text())
    params["expert"] |= {"num_envs": 8, "iterations": iterations, "eval_rollouts": 2, "log_every": 1, "checkpoint_every": 1}
    (work / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    proc = subprocess.run(
        [sys.executable, "-m", "pipeline.train_expert", "squat"],
        cwd=work,
        env=_env(tmp),
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc


def test_train_expert_writes_outputs_exports_onnx_and_resumes(workdir, tmp_path):  # noqa: F811
    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    motion.save(workdir / "data" / "retargeted" / "squat.npz")
    first = _train(workdir, tmp_path, 2)
    assert "squat it     2" in first.stdout
    out = workdir / "models" / "experts" / "squat"
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["episodes"] == 2 and 0.0 <= metrics["success_rate"] <= 1.0 and metrics["mpjpe_mm"] > 0
    assert len((out / "curve.csv").read_text().splitlines()) == 3  # header + 2 iterations

    import onnxruntime as ort

    session = ort.InferenceSession(str(out / "policy.onnx"))
    obs = np.random.default_rng(0).normal(size=(1, 160)).astype(np.float32)
    onnx_action = session.run(None, {session.get_inputs()[0].name: obs})[0]
    state = torch.load(out / "checkpoint.pt", weights_only=False)
    assert state["iter"] == 2

    # An interrupted run is simulated by a larger budget: the stage resumes at iteration 2.
    second = _train(workdir, tmp_path, 3)
    assert "resuming at iteration 2" in second.stdout
    assert "squat it     3" in second.stdout and "squat it     1" not in second.stdout
    assert len((out / "curve.csv").read_text().splitlines()) == 4
    assert onnx_action.shape == (1, 29) and np.isfinite(onnx_action).all()


def test_onnx_policy_matches_the_torch_policy(tmp_path):
    from omx_lib.policy.export import export_actor_onnx
    from omx_lib.sim.config import EnvConfig
    from omx_lib.sim.env import TrackingEnv
    from omx_lib.train.ppo import make_runner

    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    runner, vec = make_runner(TrackingEnv(EnvConfig(num_envs=4), [motion]), PpoConfig())
    runner.learn(1)
    export_actor_onnx(runner, tmp_path / "p.onnx")
    import onnxruntime as ort

    obs = vec.get_observations()
    policy = runner.get_inference_policy()
    with torch.inference_mode():
        expected = policy(obs).numpy()
    session = ort.InferenceSession(str(tmp_path / "p.onnx"))
    one_by_one = np.concatenate([session.run(None, {"obs": obs["actor"][i : i + 1].numpy()})[0] for i in range(4)])
    batched = session.run(None, {"obs": obs["actor"].numpy()})[0]  # the batch axis is dynamic
    assert one_by_one == pytest.approx(expected, abs=1e-4) and batched == pytest.approx(expected, abs=1e-4)


def _squat_run(tmp_path: Path, iterations: int):
    """The synthetic squat retargeted and saved under tmp_path, and a 4-world expert config of `iterations`."""
    from omx_lib.train.expert import ExpertStageConfig

    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    file = tmp_path / "squat.npz"
    motion.save(file)
    return motion, file, ExpertStageConfig(num_envs=4, iterations=iterations, eval_rollouts=1, log_every=1, checkpoint_every=1,
                                           nthread=1)  # fmt: skip


def test_a_stale_checkpoint_does_not_change_what_the_same_seed_trains(tmp_path):
    """A checkpoint of another config is set aside; the run then trains exactly what a fresh run of
    the same seed trains (it used to inherit the stale runner's draws from the global generator)."""
    from omx_lib.train.expert import train

    motion, file, cfg = _squat_run(tmp_path, iterations=1)
    stale, fresh = tmp_path / "stale", tmp_path / "fresh"
    train(replace(cfg, init_noise_std=0.7), "squat", [motion], [file], stale)  # another config: its checkpoint is stale
    saved = [train(cfg, "squat", [motion], [file], out).runner.alg.save() for out in (stale, fresh)]
    tensors = [
        {(part, k): v for part, d in s.items() if isinstance(d, dict) for k, v in d.items() if torch.is_tensor(v)} for s in saved
    ]
    assert tensors[0] and tensors[0].keys() == tensors[1].keys()
    assert all(torch.equal(tensors[0][k], tensors[1][k]) for k in tensors[0])


def test_time_budget_counts_the_runs_resumed(tmp_path, capsys):
    """`max_train_minutes` is the training time over every run of the stage: a stage stopped after
    its budget was spent (in its evaluation, or by a call's deadline) does not train again, and one
    resumed with time left trains on."""
    from omx_lib.train.expert import train

    motion, file, cfg = _squat_run(tmp_path, iterations=2)
    out = tmp_path / "out"
    train(cfg, "squat", [motion], [file], out)
    timing = json.loads((out / "timing.json").read_text())
    (out / "timing.json").write_text(json.dumps(timing | {"train_wall_s": 61.0}))  # a minute spent before
    capsys.readouterr()
    spent = train(replace(cfg, iterations=10, max_train_minutes=1.0), "squat", [motion], [file], out)
    assert "not training again" in capsys.readouterr().out and spent.runner.current_learning_iteration == 2
    left = train(replace(cfg, iterations=3, max_train_minutes=5.0), "squat", [motion], [file], out)
    assert left.runner.current_learning_iteration == 3 and [r["iteration"] for r in left.curve] == [1, 2, 3]


def test_a_checkpoint_trained_under_other_env_code_is_not_resumed(tmp_path, capsys, monkeypatch):
    """DVC reruns a training stage when the env's code changes; the stage must then train in the new env,
    not resume (or, complete, return) the policy trained in the old one. Same code: it resumes."""
    import omx_lib.sim.fingerprint as fingerprint
    from omx_lib.train.expert import train

    motion, file, cfg = _squat_run(tmp_path, iterations=1)
    out = tmp_path / "out"
    train(cfg, "squat", [motion], [file], out)
    train(replace(cfg, iterations=2), "squat", [motion], [file], out)
    assert "squat: resuming at iteration 1" in capsys.readouterr().out
    before = fingerprint.resume_key({"a": 1}, [file])
    monkeypatch.setattr(fingerprint, "code_digest", lambda: "an edited reward")
    assert fingerprint.resume_key({"a": 1}, [file]) != before  # the key the student and residual runners use too
    train(replace(cfg, iterations=3), "squat", [motion], [file], out)
    printed = capsys.readouterr().out
    assert "resuming" not in printed and "squat it     1" in printed
