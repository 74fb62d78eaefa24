"""Shipped experts: the stage uses a committed expert as it is, and says when today's env or motion
differ from the ones it was trained under."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import torch
import yaml

from omx_lib.motion.bvh import human_from_clip
from omx_lib.motion.retarget import RetargetConfig, retarget_human
from omx_lib.motion.synthetic import generate
from omx_lib.report.experts import experts_markdown
from omx_lib.sim.config import EnvConfig
from omx_lib.sim.fingerprint import env_fingerprint, fingerprint_changes
from tests.conftest import REPO
from tests.test_pipeline import _env, workdir  # noqa: F401  (fixture)


def _run(args: list[str], cwd: Path, tmp: Path) -> subprocess.CompletedProcess:
    proc = subprocess.run([sys.executable, *args], cwd=cwd, env=_env(tmp), capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc


def _as_if_written_on_a_gpu(checkpoint: Path) -> None:
    """Rewrite a checkpoint with every storage tagged cuda:0, as torch.save records a GPU run's:
    loading it without a map_location fails on a machine without CUDA."""
    state = torch.load(checkpoint, weights_only=False)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(torch.serialization, "location_tag", lambda storage: "cuda:0")
        torch.save(state, checkpoint)
    if not torch.cuda.is_available():
        with pytest.raises(RuntimeError, match="CUDA"):
            torch.load(checkpoint, weights_only=False)


def test_fingerprint_ignores_placement_and_refactors_but_not_behaviour():
    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    base = env_fingerprint(EnvConfig(), motion)
    assert fingerprint_changes(base, env_fingerprint(EnvConfig(num_envs=4096, backend="warp", device="cuda:0"), motion)) == []
    assert fingerprint_changes(base | {"code": "another"}, base) == []  # code changed, behaviour did not
    assert "env config differs" in fingerprint_changes(base, env_fingerprint(EnvConfig(action_prior=True), motion))
    moved = base | {"probe": [v + 0.01 for v in base["probe"]]}
    assert any("behaviour differs" in c for c in fingerprint_changes(moved, base))


def test_a_shipped_expert_is_used_as_it_is_and_a_changed_motion_is_reported(workdir, tmp_path):  # noqa: F811
    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    motion.save(workdir / "data" / "retargeted" / "squat.npz")
    params = yaml.safe_load((workdir / "params.yaml").read_text())
    params["expert"] |= {"num_envs": 8, "iterations": 2, "eval_rollouts": 2, "log_every": 1, "source": "train"}
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    # "Elsewhere": a training run in its own folder, shipped from there.
    _run(["-m", "pipeline.train_expert", "squat"], workdir, tmp_path)
    run = tmp_path / "run"
    (run / "models" / "experts").mkdir(parents=True)
    (workdir / "models" / "experts" / "squat").rename(run / "models" / "experts" / "squat")
    _as_if_written_on_a_gpu(run / "models" / "experts" / "squat" / "checkpoint.pt")
    ship = [str(REPO / "tools" / "ship_expert.py"), str(run), "--machine", "test CPU", "--commit", "abc", "--date", "2026-12-15"]
    _run(ship, workdir, tmp_path)
    shipped = workdir / "models" / "shipped_experts" / "squat"
    provenance = json.loads((shipped / "provenance.json").read_text())
    assert provenance["env"]["action_prior"] is False and provenance["stage"]["num_envs"] == 8

    params["expert"] |= {"source": "shipped", "num_envs": 4}
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    used = _run(["-m", "pipeline.train_expert", "squat"], workdir, tmp_path)
    out = workdir / "models" / "experts" / "squat"
    assert "using the shipped expert" in used.stdout and "WARNING" not in used.stdout and " it " not in used.stdout
    assert (out / "checkpoint.pt").read_bytes() == (shipped / "checkpoint.pt").read_bytes()
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["source"] == "shipped" and metrics["env_changes"] == [] and metrics["iterations"] == 2
    assert metrics["env_steps"] == 2 * 8 * 24  # the shipped run's steps, not this placement's
    assert f"- squat: {provenance['summary']}. Trained under the current env." in experts_markdown([metrics], True)

    # Fine-tuning starts from the shipped weights (iterations 0: nothing trained on top of them).
    params["expert"] |= {"source": "train", "init": "shipped", "iterations": 0}
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    tuned = _run(["-m", "pipeline.train_expert", "squat"], workdir, tmp_path)
    assert "starting from the weights of models/shipped_experts/squat/checkpoint.pt" in tuned.stdout
    start = torch.load(out / "checkpoint.pt", weights_only=False)
    ship_state = torch.load(shipped / "checkpoint.pt", map_location="cpu", weights_only=False)
    for key, value in ship_state["actor_state_dict"].items():
        assert torch.equal(start["actor_state_dict"][key], value), key
    assert start["iter"] == 0
    params["expert"] |= {"source": "shipped", "init": "scratch", "iterations": 2}
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))

    other, _ = retarget_human(human_from_clip(generate("walk"), "walk"), RetargetConfig(progress=False))
    other.save(workdir / "data" / "retargeted" / "squat.npz")
    changed = _run(["-m", "pipeline.train_expert", "squat"], workdir, tmp_path)
    assert "WARNING: trained on another version of data/retargeted/squat.npz" in changed.stdout
    stale = json.loads((out / "metrics.json").read_text())
    assert stale["env_changes"]
    note = experts_markdown([stale], True).splitlines()[-1]
    assert note.startswith("- squat: ") and "**Trained under another env**:" in note
    assert "trained on another version of data/retargeted/squat.npz" in note
