"""Stage scripts and the DVC graph, run as a user would: CLI exit codes, outputs, caching."""

from __future__ import annotations

import json
import os
import runpy
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import pytest
import yaml

from tests.conftest import REPO, fixture_file


def _env(tmp: Path) -> dict[str, str]:
    env = dict(os.environ)
    env |= {
        "PATH": f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}",
        "DVC_NO_ANALYTICS": "1",
        "DVC_SITE_CACHE_DIR": str(tmp / "dvc-site-cache"),
        "GIT_AUTHOR_NAME": "t",
        "GIT_AUTHOR_EMAIL": "t@localhost",
        "GIT_COMMITTER_NAME": "t",
        "GIT_COMMITTER_EMAIL": "t@localhost",
    }
    return env


def _run(args: list[str], cwd: Path, tmp: Path, check: bool = True) -> subprocess.CompletedProcess:
    proc = subprocess.run(args, cwd=cwd, env=_env(tmp), capture_output=True, text=True, timeout=900)
    if check and proc.returncode != 0:
        raise AssertionError(f"{args} failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}")
    return proc


def _stage(name: str, *args: str, cwd: Path, tmp: Path) -> subprocess.CompletedProcess:
    return _run([sys.executable, "-m", f"pipeline.{name}", *args], cwd, tmp, check=False)


@pytest.fixture
def workdir(tmp_path: Path) -> Path:
    """A copy of the project's source files (tracked or not ignored; no results) as a fresh git repo."""
    listing = ["git", "ls-files", "--cached", "--others", "--exclude-standard"]
    files = subprocess.run(listing, cwd=REPO, capture_output=True, text=True, check=True).stdout.split()
    work = tmp_path / "work"
    for f in files:
        # Pipeline results are left behind so that every run here starts from source alone.
        # (the READMEs of the input folders `models/shipped_experts` and `reports/ablation` stay).
        if (f.startswith(("data/", "reports/", "models/")) and not f.endswith("/README.md")) or f == "dvc.lock":
            continue
        if (REPO / f).is_file():
            (work / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(REPO / f, work / f)
    _run(["git", "init", "-q"], work, tmp_path)
    return work


TABLE1 = ("scratch", "mlp_unified", "flow", "flow_posttrain")
# The small library's experiments: one library size, two capacity sizes (params below).
EXPERIMENT_STAGES = ("scalability@1", "capacity@narrow", "capacity@wide", "scaling_report")
EVALUATION_STAGES = (
    *EXPERIMENT_STAGES,
    "train_scratch",
    "evaluate@scratch",
    "evaluate@mlp_unified",
    "evaluate@flow",
    "evaluate_posttrain",
    "videos",
    "table1",
)


def _bad_bvh(tmp_path: Path) -> Path:
    lines = fixture_file("cmu_12_01_walk.bvh").read_text().splitlines()
    path = tmp_path / "cut.bvh"
    path.write_text("\n".join(lines[:300]))
    return path


@pytest.mark.parametrize("kind", ["truncated_bvh", "wrong_columns_csv", "missing_file", "unknown_format"])
def test_retarget_stage_rejects_bad_input_with_one_line_and_no_output(workdir, tmp_path, kind):
    if kind == "truncated_bvh":
        source, fmt, needle = _bad_bvh(tmp_path), "bvh", "truncated BVH"
    elif kind == "wrong_columns_csv":
        source, fmt, needle = tmp_path / "bad.csv", "g1_csv", "columns"
        source.write_text("1,2,3\n4,5,6\n")
    elif kind == "missing_file":
        source, fmt, needle = tmp_path / "nope.bvh", "bvh", "not found"
    else:
        source, fmt, needle = _bad_bvh(tmp_path), "fbx", "unknown motion format"
    proc = _stage("retarget", "bad", "--source", str(source), "--format", fmt, "--fps", "30", cwd=workdir, tmp=tmp_path)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and str(source) in lines[0], proc.stderr
    assert "Traceback" not in proc.stderr
    out = workdir / "data" / "retargeted"
    assert not out.exists() or not list(out.glob("*bad*"))


def test_unknown_params_key_is_refused(workdir, tmp_path):
    params = yaml.safe_load((workdir / "params.yaml").read_text())
    params["retarget"]["iterations"] = 3
    (workdir / "params.yaml").write_text(yaml.safe_dump(params))
    source = fixture_file("cmu_12_01_walk.bvh")
    proc = _stage("retarget", "walk", "--source", str(source), "--format", "bvh", cwd=workdir, tmp=tmp_path)
    assert proc.returncode == 2
    assert "params.yaml: retarget: unknown keys ['iterations']" in proc.stderr


# (stage, args, params section, values set there, the message, the output that must not appear)
REFUSALS = [
    ("evaluate", ["flow"], "evaluate", {"rollouts": 0}, "evaluate.rollouts must be at least 1, not 0", "reports/metrics"),
    ("videos", [], "videos", {"seconds": 3.0, "fps": 0}, "(the control rate), not 3.0 and 0", "reports/videos"),
    ("train_scratch", [], "scratch", {"env_steps": -1}, "scratch.env_steps must be >= 0", "models/scratch"),
    ("experiment", ["scalability", "3"], "scalability", {}, "scalability: library size '3' must be 1..2", "models/experiments"),
    ("sysid", [], "sysid", {"fit_window_s": 0.0}, "sysid.fit_window_s = 0.0 is out of range", "models/actuator"),
]
# More refusals of the stages above: the same path, run in this process (the stage's imports, already
# checked for stray output by REFUSALS' processes, cost ~4 s per process).
REFUSALS_HERE = [
    ("train_scratch", [], "scratch", {"iterations": 5}, "scratch.iterations: the from-scratch baseline", "models/scratch"),
    ("experiment", ["scalability", "2"], "scalability", {"eval_motions": 3},
     "scalability.eval_motions must be 1..2", "reports/metrics"),
    ("experiment", ["scalability", "1"], "scalability", {"methods": ["flow", "ppo"]},
     "methods: ['ppo'] not among", "models/experiments"),
    ("experiment", ["capacity", "huge"], "capacity", {}, "capacity.sizes: no mapping for size 'huge'", "models/experiments"),
    ("experiment", ["capacity", "small"], "experiments", {"seeds": [1, 1]},
     "experiments.seeds must be a list of distinct", "reports/metrics"),
    ("experiment", ["capacity", "small"], "experiments", {"dagger": {"roundz": 2}},
     "experiments.dagger: unknown keys ['roundz']", "models/experiments"),
    ("experiment", ["capacity", "small"], "experiments", {"scratch": {"env_steps": -5}},
     "experiments.scratch.env_steps must be >= 0", "models/experiments"),
    ("retarget", ["walk", "--source", "data/raw/synthetic/walk.bvh", "--format", "bvh"], "motions",
     {"walk": {"source": "data/raw/synthetic/walk.bvh", "format": "bvh", "fps": 0, "set": "standard", "up_axis": "up"}},
     "motions.walk: up_axis 'up' is not auto or one of +Y, -Y, +Z", "data/retargeted/walk.npz"),
]  # fmt: skip


def _set_params(workdir: Path, section: str, values: dict) -> None:
    params = yaml.safe_load((workdir / "params.yaml").read_text())
    params[section] |= values
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))


def _assert_refused(code: int, stderr: str, message: str, workdir: Path, output: str) -> None:
    assert code == 2 and stderr.count("\n") == 1, stderr
    assert stderr.startswith("error: params.yaml: ") and message in stderr
    assert not (workdir / output).exists()


@pytest.mark.parametrize(("stage", "args", "section", "values", "message", "output"), REFUSALS)
def test_evaluation_and_experiment_stages_refuse_bad_params_in_one_line(
    workdir, tmp_path, stage, args, section, values, message, output
):
    _set_params(workdir, section, values)
    proc = _stage(stage, *args, cwd=workdir, tmp=tmp_path)
    _assert_refused(proc.returncode, proc.stderr, message, workdir, output)


def _refused_here(stage: str, args: list[str], workdir: Path, monkeypatch, capsys) -> tuple[int, str]:
    """`python -m pipeline.<stage> <args>` in `workdir`, run in this process, for a stage that must
    exit: its exit code and stderr."""
    import torch

    threads = torch.get_num_threads()
    monkeypatch.chdir(workdir)
    monkeypatch.setattr(sys, "argv", [f"pipeline/{stage}.py", *args])
    try:
        with pytest.raises(SystemExit) as exited, warnings.catch_warnings():
            # A stage module imported by another one runs again as __main__, as `python -m` would.
            warnings.filterwarnings("ignore", "'pipeline.", RuntimeWarning)
            runpy.run_module(f"pipeline.{stage}", run_name="__main__")
    finally:
        torch.set_num_threads(threads)
    return exited.value.code, capsys.readouterr().err


@pytest.mark.parametrize(("stage", "args", "section", "values", "message", "output"), REFUSALS_HERE)
def test_more_bad_params_are_refused_in_one_line(workdir, monkeypatch, capsys, stage, args, section, values, message, output):
    _set_params(workdir, section, values)
    code, stderr = _refused_here(stage, args, workdir, monkeypatch, capsys)
    _assert_refused(code, stderr, message, workdir, output)


def _stages_run(output: str) -> set[str]:
    return {line.split("'")[1] for line in output.splitlines() if line.startswith("Running stage '")}


def _edit_motion_expert_and_rounds(workdir: Path, tmp_path: Path, params: dict) -> None:
    params["motions"]["jump"]["set"] = "hard"
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    third = _run(["dvc", "repro"], workdir, tmp_path)
    # The reports read the motion table (for the synthetic caption) but walk's expert stays cached; the
    # evaluation reads it for the test sets, and the from-scratch baseline reads the retargeted folder
    # (it resumes its finished checkpoint: same bytes, so what it feeds stays cached).
    assert _stages_run(third.stdout) == {
        "retarget@jump", "score@jump", "difficulty_report", "experts_report", "distill_report", "posttrain_report",
        "ablation_report", "train_scratch", "evaluate@scratch", "evaluate@mlp_unified", "evaluate@flow",
        "evaluate_posttrain", "videos", "table1", *EXPERIMENT_STAGES,
    }  # fmt: skip
    assert "| jump | hard |" in (workdir / "reports" / "difficulty.md").read_text()

    params["expert"]["iterations"] = 3
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    fourth = _run(["dvc", "repro"], workdir, tmp_path)
    assert _stages_run(fourth.stdout) == {
        "train_expert@walk", "experts_report", "distill@flow", "distill@mlp_unified", "distill_report", "posttrain",
        "posttrain_report", "bench_log", "sysid",  # the on-ground log is the walk expert's
        # The from-scratch baseline reruns (its record names the experts' budget) but resumes its finished
        # checkpoint, so its evaluation stays cached; every student and what reads them reruns.
        "train_scratch", "evaluate@mlp_unified", "evaluate@flow", "evaluate_posttrain", "videos", "table1",
        *EXPERIMENT_STAGES,  # they distil the walk expert
    }  # fmt: skip
    assert "resuming at iteration 2" in fourth.stdout

    params["dagger"]["rounds"] = 3
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    fifth = _run(["dvc", "repro", "distill@flow"], workdir, tmp_path)
    # The experts are unchanged since the fourth run: only the extra round runs.
    assert "flow: resuming after round 2" in fifth.stdout and "flow round   3" in fifth.stdout


def _check_experiments(workdir: Path, tmp_path: Path) -> None:
    """Q2/Q3 of the small library: every run of every seed evaluated, the report's rows and figures;
    a finished point run again resumes every run and writes the same bytes."""
    metrics = workdir / "reports" / "metrics"
    q2 = json.loads((metrics / "scalability" / "1.json").read_text())
    assert [(r["method"], r["seed"]) for r in q2["runs"]] == [("flow", 0), ("flow", 1), ("scratch", 0), ("scratch", 1)]
    assert q2["library"] == ["walk"] and q2["budget"]["scratch_env_steps"] == 8 * 24
    mpjpe = [r["over_episodes"]["mpjpe_mm"] for r in q2["runs"]]
    assert q2["over_seeds"]["flow"]["mpjpe_mm"]["mean"] == pytest.approx(sum(mpjpe[:2]) / 2, abs=1e-3)
    narrow, wide = (json.loads((metrics / "capacity" / f"{s}.json").read_text()) for s in ("narrow", "wide"))
    flow_params = [p["over_seeds"]["flow"]["parameters"]["mean"] for p in (narrow, wide)]
    assert flow_params[0] < flow_params[1]
    for p in (narrow, wide):  # the MLP is matched to the flow policy of its size
        assert p["over_seeds"]["mlp_unified"]["parameters"]["mean"] == pytest.approx(
            p["over_seeds"]["flow"]["parameters"]["mean"], rel=0.1
        )
    report = (workdir / "reports" / "scaling.md").read_text()
    assert (
        report.count("| 1 | walk |") == 2 and "| narrow | flow student (DAgger) |" in report and "| wide | MLP student" in report
    )
    assert "seeds [0, 1]" in report and "synthetic" in report
    for figure in ("scalability.png", "capacity.png"):
        assert (workdir / "reports" / "figures" / figure).stat().st_size > 10_000
    before = (metrics / "capacity" / "wide.json").read_bytes()
    again = _stage("experiment", "capacity", "wide", cwd=workdir, tmp=tmp_path)
    assert again.returncode == 0, again.stderr
    assert again.stdout.count("resuming after round 1") == 4 and (metrics / "capacity" / "wide.json").read_bytes() == before


@pytest.mark.parametrize("edits", [pytest.param(True, marks=pytest.mark.slow), False], ids=["with-edits", "default"])
def test_dvc_repro_small_library_caches_per_motion(workdir, tmp_path, edits):
    """Two motions end to end; a second repro is a no-op; an ablation experiment reruns only
    post-training and what reads it. `with-edits` (slow): editing one motion reruns only its stages,
    more expert iterations resume the expert, one more DAgger round resumes the student."""
    params = yaml.safe_load((workdir / "params.yaml").read_text())
    params["motions"] = {k: params["motions"][k] for k in ("walk", "jump")}
    params["expert_motions"] = ["walk"]
    params["expert"] |= {"num_envs": 8, "iterations": 2, "eval_rollouts": 2, "log_every": 1, "source": "train"}
    params["dagger"] |= {"num_envs": 4, "rounds": 2, "steps_per_round": 20, "epochs": 1, "batch_size": 32, "eval_rollouts": 2}
    params["posttrain"] |= {"num_envs": 4, "iterations": 2, "eval_rollouts": 2}
    params["scratch"] |= {"num_envs": 8, "env_steps": 8 * 24 * 2}
    params["evaluate"] |= {"rollouts": 2}
    params["videos"] |= {"seconds": 0.2, "width": 64, "height": 48}
    params["bench_log"] |= {"duration_s": 3.0}
    params["experiments"] = {"seeds": [0, 1], "dagger": {"rounds": 1}, "scratch": {"env_steps": 8 * 24}}
    params["scalability"] |= {"library_sizes": [1], "eval_motions": 1}
    narrow = {"token_mlp": [16, 16], "embed_dim": 32, "head_mlp": [32]}
    params["capacity"]["sizes"] = {"narrow": narrow, "wide": narrow | {"head_mlp": [128, 128]}}
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    _run(["git", "add", "-A"], workdir, tmp_path)
    _run(["git", "commit", "-qm", "init"], workdir, tmp_path)

    first = _run(["dvc", "repro"], workdir, tmp_path)
    assert _stages_run(first.stdout) == {
        "synth_library",
        "retarget@walk",
        "retarget@jump",
        "score@walk",
        "score@jump",
        "difficulty_report",
        "train_expert@walk",
        "experts_report",
        "distill@flow",
        "distill@mlp_unified",
        "distill_report",
        "posttrain",
        "posttrain_report",
        "ablation_report",
        "bench_log",
        "sysid",
        *EVALUATION_STAGES,
    }
    table1 = (workdir / "reports" / "table1.md").read_text()
    # jump has no expert, so no extreme motion was trained, and no motion of this library is unseen.
    assert "- **extreme (training motions of set extreme)**: no motion" in table1 and "| walk | full |" in table1
    assert "trained for 384 env steps" in table1 and table1.count("| *paper:") == 4
    assert {p.name for p in (workdir / "reports" / "videos").glob("*.gif")} == {f"{m}_walk.gif" for m in TABLE1}
    import pyarrow.parquet as pq

    episodes = pq.read_table(workdir / "reports" / "metrics" / "flow.parquet").to_pylist()
    assert {r["motion"] for r in episodes} == {"walk"} and len(episodes) == 2 * yaml.safe_load(
        (workdir / "reports" / "metrics" / "flow.json").read_text()
    )["motions"]["walk"]["clips"]
    assert "| walk | trained | 2 |" in (workdir / "reports" / "experts.md").read_text()
    posttrain = (workdir / "reports" / "posttrain.md").read_text()
    assert "synthetic" in posttrain and posttrain.count("| base only |") == 3 and posttrain.count("| base + residual |") == 3
    distill = (workdir / "reports" / "distill.md").read_text()
    assert "| walk | expert |" in distill and "| walk | flow |" in distill and "| walk | mlp_unified |" in distill
    assert len(list((workdir / "data" / "dagger" / "flow").glob("round=*/motion=walk/part-0.parquet"))) == 2
    identified = yaml.safe_load((workdir / "models" / "actuator" / "identified.yaml").read_text())
    found = {(e["effect"], e["joint"]) for e in identified["logs"][0]["accepted_effects"]}
    assert ("delay", None) in found and identified["logs"][0]["synthetic"]
    assert "synthetic" in (workdir / "reports" / "sysid.md").read_text()
    report = (workdir / "reports" / "difficulty.md").read_text()
    assert "synthetic" in report and "| walk | standard |" in report and "| jump | extreme |" in report
    assert (workdir / "reports" / "figures" / "difficulty_radar.png").stat().st_size > 10_000
    assert yaml.safe_load((workdir / "data" / "retargeted" / "walk.json").read_text())["quality"]["max_penetration_m"] <= 0.01
    _check_experiments(workdir, tmp_path)

    second = _run(["dvc", "repro"], workdir, tmp_path)
    assert _stages_run(second.stdout) == set()
    _check_posttrain_resumes_its_evaluations(workdir, tmp_path)

    if edits:
        _edit_motion_expert_and_rounds(workdir, tmp_path, params)

    _run(["dvc", "repro"], workdir, tmp_path)
    _run(["git", "add", "-A"], workdir, tmp_path)
    _run(["git", "commit", "-qm", "baseline"], workdir, tmp_path)
    # An ablation experiment reruns only the post-training stage.
    exp = _run(["dvc", "exp", "run", "-n", "no-adr", "-S", "posttrain.adr=false"], workdir, tmp_path)
    assert _stages_run(exp.stdout) == {"posttrain", "posttrain_report", "evaluate_posttrain", "videos", "table1"}
    _run([sys.executable, "-m", "pipeline.ablation_record", "no-adr"], workdir, tmp_path)
    record = yaml.safe_load((workdir / "reports" / "ablation" / "no-adr.json").read_text())
    assert record["params"]["adr"] is False and record["metrics"]["flags"]["adr"] is False
    _run(["git", "checkout", "--", "params.yaml", "dvc.lock"], workdir, tmp_path)
    _run(["dvc", "checkout", "-q"], workdir, tmp_path)
    report = _run(["dvc", "repro", "ablation_report"], workdir, tmp_path)
    assert _stages_run(report.stdout) == {"ablation_report"}
    ablation = (workdir / "reports" / "ablation.md").read_text()
    assert "| None (base only) |" in ablation and f"| no-adr (MC+PS) | {record['commit']} | 0 |" in ablation
    # The report is a function of the recorded files: rendering again gives the same bytes.
    _run([sys.executable, "-m", "pipeline.ablation_report"], workdir, tmp_path)
    assert (workdir / "reports" / "ablation.md").read_text() == ablation


def _check_posttrain_resumes_its_evaluations(workdir: Path, tmp_path: Path) -> None:
    """posttrain killed after its first evaluation (a GPU call's deadline), then run again: it takes
    that evaluation back, evaluates the rest, writes the metrics of an unstopped run and no record."""
    residual = workdir / "models" / "residual"
    unstopped = (residual / "metrics.json").read_bytes()
    assert not (residual / "evaluations.partial.json").exists()  # the completed stage removed it
    args = [sys.executable, "-u", "-m", "pipeline.posttrain"]
    stopped = subprocess.Popen(args, cwd=workdir, env=_env(tmp_path), stdout=subprocess.PIPE, text=True)
    first = next(line for line in stopped.stdout if line.startswith("actuator: base on walk"))
    stopped.kill()
    stopped.wait()
    assert (residual / "evaluations.partial.json").exists()
    again = _run(args, workdir, tmp_path)
    assert "1 results of a stopped run taken back" in again.stdout and first in again.stdout
    assert (residual / "metrics.json").read_bytes() == unstopped and not (residual / "evaluations.partial.json").exists()
    status = _run(["dvc", "status", "posttrain"], workdir, tmp_path)
    assert "up to date" in status.stdout, status.stdout  # every output the bytes of the unstopped run


@pytest.mark.slow
def test_dvc_repro_default_library(workdir, tmp_path):
    """The README's main job on the full default library."""
    _run(["git", "add", "-A"], workdir, tmp_path)
    _run(["git", "commit", "-qm", "init"], workdir, tmp_path)
    _run(["dvc", "repro"], workdir, tmp_path)
    report = (workdir / "reports" / "difficulty.md").read_text()
    assert "| extreme |" in report and "| standard |" in report


def test_an_unseen_motion_is_refused_by_every_training_stage(workdir, tmp_path, monkeypatch, capsys):
    """The held-out set never reaches an expert, the DAgger data or post-training (the first
    stage in its own process, the others in this one)."""
    params = yaml.safe_load((workdir / "params.yaml").read_text())
    params["expert_motions"] = ["walk", "unseen_00"]
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    stages = (
        ("train_expert", ["unseen_00"]),
        ("train_expert", ["walk"]),
        ("distill", ["flow"]),
        ("posttrain", []),
        ("train_scratch", []),
        ("experiment", ["scalability", "1"]),
        ("experiment", ["capacity", "small"]),
    )
    first, first_args = stages[0]
    proc = _stage(first, *first_args, cwd=workdir, tmp=tmp_path)
    refusals = [(proc.returncode, proc.stderr)]
    refusals += [_refused_here(stage, args, workdir, monkeypatch, capsys) for stage, args in stages[1:]]
    for (stage, _), (code, stderr) in zip(stages, refusals, strict=True):
        assert code == 2, (stage, stderr)
        assert "expert_motions: ['unseen_00'] belong to the held-out 'unseen' set" in stderr
    assert not (workdir / "data" / "dagger").exists() and not (workdir / "models" / "experts").exists()


@pytest.mark.parametrize(("setting", "refused"), [("refuse", True), ("nominal", False)])
def test_a_log_without_gains_is_refused_unless_params_supply_them(workdir, tmp_path, setting, refused):
    from dataclasses import replace

    import numpy as np

    from omx_lib.sysid.benchlog import BenchConfig, generate_bench_log
    from omx_lib.sysid.mcap_log import write_log
    from omx_lib.sysid.plant import Effects

    log = generate_bench_log(BenchConfig(duration_s=1.0), Effects())
    (workdir / "data" / "measured").mkdir(parents=True)
    write_log(workdir / "data" / "measured" / "bench_synthetic_left_leg.mcap", replace(log, kp=np.zeros(0), kd=np.zeros(0)))
    params = yaml.safe_load((workdir / "params.yaml").read_text())
    params["sysid"] |= {"gains_if_missing": setting, "max_effects": 1}
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    proc = _stage("sysid", cwd=workdir, tmp=tmp_path)
    identified = workdir / "models" / "actuator" / "identified.yaml"
    if refused:
        assert proc.returncode == 2 and proc.stderr.count("\n") == 1, proc.stderr
        assert "bench_synthetic_left_leg.mcap: /joint_commands carries no kp/kd" in proc.stderr
        assert not identified.exists()
    else:
        assert proc.returncode == 0, proc.stderr
        assert yaml.safe_load(identified.read_text())["logs"][0]["gains"] == "the G1's built-in (the log has none)"
        assert "PD gains: the G1's built-in (the log has none)" in (workdir / "reports" / "sysid.md").read_text()


def test_the_expert_fanout_on_ray_leaves_the_lock_a_serial_repro_leaves(workdir, tmp_path):
    """tools/fanout.py on a local Ray instance (CPU workers): the experts of a two-motion library,
    their retargeting first; the same dvc.lock entries as `dvc repro` of the same stages, and clean."""
    pytest.importorskip("ray")
    params = yaml.safe_load((workdir / "params.yaml").read_text())
    params["motions"] = {k: params["motions"][k] for k in ("walk", "squat")}
    params["expert_motions"] = ["walk", "squat"]
    params["expert"] |= {"num_envs": 8, "iterations": 2, "eval_rollouts": 2, "log_every": 1, "source": "train"}
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    _run(["git", "add", "-A"], workdir, tmp_path)
    _run(["git", "commit", "-qm", "init"], workdir, tmp_path)
    fanned = tmp_path / "fanned"
    shutil.copytree(workdir, fanned, symlinks=True)  # the same commit, which the ONNX files record

    experts = ["train_expert@walk", "train_expert@squat"]
    _run(["dvc", "repro", *experts], workdir, tmp_path)
    out = _run([sys.executable, str(REPO / "tools" / "fanout.py"), "train_expert@*"], fanned, tmp_path).stdout
    assert "2 of 2 stages out of date" in out and "bringing retarget@walk up to date first" in out

    sys.path.insert(0, str(REPO / "tools"))
    from check_reproduction import NOT_COMPARED

    def lock(root: Path) -> dict:
        """dvc.lock's stages, the wall-clock records left out (as the fresh-clone check does)."""
        stages = yaml.safe_load((root / "dvc.lock").read_text())["stages"]
        for entry in stages.values():
            entry["outs"] = [o for o in entry["outs"] if not o["path"].endswith(NOT_COMPARED)]
        return stages

    serial, fanout = lock(workdir), lock(fanned)
    assert set(fanout) == set(serial) == {"synth_library", "retarget@walk", "retarget@squat", *experts}
    for stage in serial:
        assert fanout[stage] == serial[stage], stage
    assert "up to date" in _run(["dvc", "status", *experts], fanned, tmp_path).stdout
    again = _run([sys.executable, str(REPO / "tools" / "fanout.py"), "train_expert@*"], fanned, tmp_path).stdout
    assert "nothing to run" in again
