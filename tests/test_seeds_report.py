"""tools/seeds_report.py: the students over DAgger seeds, from published chain folders."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import yaml

from tests.conftest import REPO

PARAMS = yaml.safe_load((REPO / "params.yaml").read_text())


def _publish(folder: Path, seed: int, students: dict[str, tuple[int, int, int]], **dagger) -> Path:
    """A published chain folder: params with `dagger.seed` (and `dagger` overrides), each student's
    successes of 30 / 10 / 40 episodes on full / extreme / unseen."""
    params = json.loads(json.dumps(PARAMS)) | {}
    params["dagger"] = params["dagger"] | {"seed": seed} | dagger
    (folder / "metrics").mkdir(parents=True)
    (folder / "params.yaml").write_text(yaml.safe_dump(params))
    names = {"flow": "OmniXtreme (pretrain only)", "mlp_unified": "Specialist→Unified MLP"}
    for policy, wins in students.items():
        sets = {s: {"over_episodes": {"success_rate": w / n, "episodes": n, "mpjpe_mm": 40.0 + seed}}
                for s, w, n in zip(("full", "extreme", "unseen"), wins, (30, 10, 40), strict=True)}  # fmt: skip
        (folder / "metrics" / f"{policy}.json").write_text(json.dumps({"method": names[policy], "sets": sets}))
    return folder


def _report(tmp_path: Path, *folders: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(REPO / "tools" / "seeds_report.py"), "--runs", *map(str, folders),
                           "--out", str(tmp_path / "seeds.md")], capture_output=True, text=True, cwd=REPO)


def test_runs_differing_only_in_the_seed_are_one_row_and_others_their_own(tmp_path):
    tf32 = {"matmul_precision": "high"}
    runs = [_publish(tmp_path / "s0", 0, {"mlp_unified": (25, 5, 19)}),
            _publish(tmp_path / "s0f", 0, {"flow": (10, 1, 10)}, **tf32),
            _publish(tmp_path / "s1", 1, {"mlp_unified": (19, 2, 21)}),
            _publish(tmp_path / "s1f", 1, {"flow": (12, 3, 12)}, **tf32),
            _publish(tmp_path / "s2", 2, {"mlp_unified": (24, 7, 21)}),
            _publish(tmp_path / "f32", 0, {"flow": (25, 6, 25)})]
    done = _report(tmp_path, *runs)
    assert done.returncode == 0, done.stderr
    report = (tmp_path / "seeds.md").read_text()
    rows = {line.split(" | ")[0] + line.split(" | ")[1]: line for line in report.splitlines() if line.startswith("| ")}
    mlp = rows["| Specialist→Unified MLP–"]
    # full: 25, 19, 24 of 30 -> 83.3, 63.3, 80.0 %: mean 75.6, sample std 10.7
    assert "| 0, 1, 2 | 75.6 ± 10.7 (25/30, 19/30, 24/30) | 41.0 ± 1.0 |" in mlp
    flows = [line for key, line in rows.items() if key.startswith("| OmniXtreme")]
    assert len(flows) == 2 and any('`dagger.matmul_precision: "high"`' in f and "| 0, 1 |" in f for f in flows)
    assert any('`dagger.matmul_precision: "highest"`' in f and "| 0 | 83.3 (25/30) |" in f for f in flows)
    # the largest groups compared: MLP's three seeds and the TF32 flow pair (full 19-25 vs 10-12 of 30, extreme 2-7 vs 1-3)
    assert "full (all training motions): every seed of Specialist→Unified MLP succeeds more often than every seed of" in report
    assert "unseen (held out): every seed of Specialist→Unified MLP" in report
    assert "extreme (training motions of set extreme): the success ranges over seeds of Specialist→Unified MLP (3" in report
    assert "**synthetic**" in report  # the default library's experts


def test_overlapping_seed_ranges_say_no_ordering_holds(tmp_path):
    runs = [_publish(tmp_path / "s0", 0, {"mlp_unified": (25, 5, 19), "flow": (19, 1, 19)}),
            _publish(tmp_path / "s1", 1, {"mlp_unified": (19, 2, 21), "flow": (18, 4, 16)})]
    assert _report(tmp_path, *runs).returncode == 0
    report = (tmp_path / "seeds.md").read_text()
    assert "full (all training motions): the success ranges over seeds" in report and "no ordering" in report
    assert "extreme (training motions of set extreme): the success ranges over seeds" in report


def test_a_folder_that_is_no_published_chain_is_refused_in_one_line_naming_it(tmp_path):
    good = _publish(tmp_path / "s0", 0, {"flow": (1, 1, 1)})
    empty = tmp_path / "empty"
    empty.mkdir()
    refused = _report(tmp_path, good, empty)
    assert refused.returncode == 2 and not (tmp_path / "seeds.md").exists()
    assert refused.stderr.strip().count("\n") == 0 and f"{empty}/params.yaml" in refused.stderr
    (good / "metrics" / "flow.json").write_text(json.dumps({"method": "x", "sets": {"full": {}}}))
    refused = _report(tmp_path, good)
    assert refused.returncode == 2 and "flow.json" in refused.stderr and "lacks one of the sets" in refused.stderr
    twice = _report(tmp_path, _publish(tmp_path / "a", 0, {"flow": (1, 1, 1)}), _publish(tmp_path / "b", 0, {"flow": (1, 1, 1)}))
    assert twice.returncode == 2 and f"{tmp_path / 'b'}" in twice.stderr and "seed 0 and evaluation as" in twice.stderr
    assert not (tmp_path / "seeds.md").exists()


def test_a_rerun_of_a_seed_is_listed_beside_its_first_run_and_not_counted_again(tmp_path):
    """The same params and seed run twice again on other cards: 19/30, then 24/30 and 21/30 on full."""
    runs = [_publish(tmp_path / "s0", 0, {"flow": (19, 1, 19)}), _publish(tmp_path / "s1", 1, {"flow": (18, 4, 16)}),
            _publish(tmp_path / "s0_again", 0, {"flow": (24, 5, 19)}), _publish(tmp_path / "s0_third", 0, {"flow": (21, 3, 22)})]
    done = _report(tmp_path, *runs)
    assert done.returncode == 0, done.stderr
    report = (tmp_path / "seeds.md").read_text()
    row = next(line for line in report.splitlines() if line.startswith("| OmniXtreme"))
    assert "| 0, 1 | 61.7 ± 2.4 (19/30, 18/30) |" in row  # the reruns are not more seeds
    assert (f"- OmniXtreme (pretrain only), seed 0: `{tmp_path / 's0'}` full 19/30, extreme 1/10, unseen 19/40; "
            f"`{tmp_path / 's0_again'}` full 24/30, extreme 5/10, unseen 19/40; "
            f"`{tmp_path / 's0_third'}` full 21/30, extreme 3/10, unseen 22/40") in report
    copy = _report(tmp_path, *runs, _publish(tmp_path / "s0_again_copy", 0, {"flow": (24, 5, 19)}))
    assert copy.returncode == 2 and f"as {tmp_path / 's0_again'}" in copy.stderr  # a rerun published twice


def _record(workspace: Path) -> subprocess.CompletedProcess:
    env = {"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"}
    return subprocess.run([sys.executable, "-m", "pipeline.students_seed_record", "students-seed1"], capture_output=True,
                          text=True, cwd=workspace, env=env)


def test_a_cpu_seed_experiment_is_recorded_as_a_folder_the_report_reads(tmp_path):
    """tools/students_seeds.sh's record of a `dvc exp run -S dagger.seed=N`: the workspace's params and
    students' evaluations, in reports/students_seeds/seed<N>/, which the seeds report reads as a run."""
    workspace = _publish(tmp_path / "ws", 1, {"mlp_unified": (19, 2, 21), "flow": (12, 3, 12)})
    (workspace / "reports").mkdir()
    (workspace / "metrics").rename(workspace / "reports" / "metrics")
    done = _record(workspace)
    assert done.returncode == 0, done.stderr
    folder = workspace / "reports" / "students_seeds" / "seed1"
    assert (folder / "params.yaml").read_text() == (workspace / "params.yaml").read_text()
    for student in ("flow", "mlp_unified"):
        evaluated = workspace / "reports" / "metrics" / f"{student}.json"
        assert (folder / "metrics" / f"{student}.json").read_text() == evaluated.read_text()
    assert "DAgger seed 1" in (folder / "README.md").read_text() and "students-seed1" in (folder / "README.md").read_text()
    seed0 = _publish(tmp_path / "s0", 0, {"mlp_unified": (25, 5, 19), "flow": (10, 1, 10)})
    report = _report(tmp_path, seed0, folder)
    assert report.returncode == 0, report.stderr
    assert "| 0, 1 | 73.3 ± 14.1 (25/30, 19/30) |" in (tmp_path / "seeds.md").read_text()


def test_a_seed_experiment_without_a_students_evaluation_is_refused_and_leaves_no_folder(tmp_path):
    workspace = _publish(tmp_path / "ws", 2, {"mlp_unified": (19, 2, 21)})
    (workspace / "reports").mkdir()
    (workspace / "metrics").rename(workspace / "reports" / "metrics")
    done = _record(workspace)
    assert done.returncode != 0
    assert done.stderr.strip().splitlines()[-1].startswith("error: reports/metrics/flow.json: missing"), done.stderr
    assert not (workspace / "reports" / "students_seeds").exists()


def test_an_empty_test_set_is_shown_as_such(tmp_path):
    """The default library has no extreme expert: its evaluations hold no episodes for that set."""
    runs = [_publish(tmp_path / f"s{seed}", seed, {"mlp_unified": (25 - seed, 0, 19), "flow": (20, 0, 10 + seed)})
            for seed in (0, 1)]
    for run in runs:
        for student in ("flow", "mlp_unified"):
            metrics_file = run / "metrics" / f"{student}.json"
            metrics = json.loads(metrics_file.read_text())
            metrics["sets"]["extreme"] = {"motions": [], "over_episodes": None, "over_motions": None}
            metrics_file.write_text(json.dumps(metrics))
    done = _report(tmp_path, *runs)
    assert done.returncode == 0, done.stderr
    report = (tmp_path / "seeds.md").read_text()
    mlp = next(line for line in report.splitlines() if line.startswith("| Specialist→Unified MLP"))
    assert "| 0, 1 | 81.7 ± 2.4 (25/30, 24/30) | 40.5 ± 0.7 | – | – | 47.5 ± 0.0 (19/40, 19/40) | 40.5 ± 0.7 |" in mlp
    assert "- extreme (training motions of set extreme): no motion (an empty set)." in report
