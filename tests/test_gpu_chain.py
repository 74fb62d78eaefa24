"""tools/gpu_chain.py: the project's stages run without DVC on the GPU machine, resumable across calls."""

from __future__ import annotations

import importlib.util
import json
import shutil
import subprocess
import sys
import tarfile
import time
from pathlib import Path

import pytest
import yaml

from tests.conftest import REPO

sys.path.insert(0, str(REPO / "tools"))  # gpu_chain imports params_profile as a sibling, as when run as a script
_spec = importlib.util.spec_from_file_location("gpu_chain", REPO / "tools" / "gpu_chain.py")
gpu_chain = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(gpu_chain)

DVC = yaml.safe_load((REPO / "dvc.yaml").read_text())


def test_stages_resolve_to_their_dvc_commands_under_the_profile():
    params = gpu_chain.chain_params(REPO / "profiles" / "gpu_chain.yaml", "three_shipped")
    assert params["expert_motions"] == ["walk", "squat", "jump"] and "cmu_walk" not in params["motions"]
    walk = gpu_chain.resolve_stage(DVC, params, "train_expert@walk")
    assert walk["cmd"] == "python -m pipeline.train_expert walk"
    assert "data/retargeted/walk.npz" in walk["deps"]
    retarget = gpu_chain.resolve_stage(DVC, params, "retarget@jump")
    assert retarget["cmd"].endswith("jump --source data/raw/synthetic/jump.bvh --format bvh --fps 0 --set extreme")
    assert gpu_chain.resolve_stage(DVC, params, "posttrain")["cmd"] == "python -m pipeline.posttrain"
    with pytest.raises(gpu_chain.ChainError, match="no item 'cmu_walk'"):
        gpu_chain.resolve_stage(DVC, params, "train_expert@cmu_walk")  # removed by the variant
    with pytest.raises(gpu_chain.ChainError, match="no stage"):
        gpu_chain.resolve_stage(DVC, params, "trian_expert@walk")


def test_only_deps_no_chain_stage_writes_are_linked_from_the_project():
    params = gpu_chain.chain_params(REPO / "profiles" / "gpu_chain.yaml", "three_shipped")
    stages = [gpu_chain.resolve_stage(DVC, params, s) for s in ("train_expert@walk", "train_expert@squat", "distill@flow")]
    external = gpu_chain.external_deps(stages)
    assert "data/retargeted/walk.npz" in external and "models/shipped_experts" in external  # no folder dep here
    assert "models/experts" not in external  # distill's dep, written by the expert stages
    assert not [d for d in external if d.endswith(".py")]


def test_a_stage_past_the_deadline_is_stopped_and_reported_as_not_done(tmp_path):
    t0 = time.time()
    rc, wall_s = gpu_chain.run_stage({"name": "s@x", "cmd": "sleep 60"}, tmp_path, time.time() + 1.0, {})
    assert rc is None and wall_s < 20 and time.time() - t0 < 30
    rc, _ = gpu_chain.run_stage({"name": "t", "cmd": "echo hi; exit 3"}, tmp_path, time.time() + 30, {})
    assert rc == 3 and "hi" in (tmp_path / "logs" / "t.log").read_text()


def test_the_pack_leaves_out_links_dagger_data_and_big_files_and_unpacks_to_the_same_tree(tmp_path, monkeypatch):
    work, out = tmp_path / "work", tmp_path / "out"
    (work / "models" / "flow").mkdir(parents=True)
    (work / "data" / "dagger" / "flow").mkdir(parents=True)
    (work / "models" / "flow" / "metrics.json").write_text('{"success": 1}')
    (work / "models" / "flow" / "checkpoint.pt").write_bytes(bytes(range(256)) * 4000)  # ~1 MB
    (work / "models" / "flow" / "huge.onnx").write_bytes(b"x" * 3_000_000)
    (work / "data" / "dagger" / "flow" / "round-0.parquet").write_bytes(b"p")
    (work / "data" / "retargeted").symlink_to(tmp_path)  # a linked dep: not packed
    out.mkdir()
    monkeypatch.setattr(gpu_chain, "PART_BYTES", 300_000)  # several parts
    record = gpu_chain.pack(work, out, max_file_bytes=2_000_000)
    assert sorted(record["packed"]) == ["copies.json", "models/flow/checkpoint.pt", "models/flow/metrics.json"]
    assert record["copied_from_the_project"] == {}  # huge.onnx: no linked file of its bytes
    assert {r.split(" ")[0] for r in record["left_out"]} == {"models/flow/huge.onnx", "data/dagger/flow/round-0.parquet"}
    parts = sorted(out.glob("chain.tar.*"))
    assert len(parts) == 4 and all(p.stat().st_size <= 300_000 for p in parts)
    joined = tmp_path / "joined.tar"
    joined.write_bytes(b"".join(p.read_bytes() for p in parts))
    with tarfile.open(joined) as tar:
        tar.extractall(tmp_path / "back", filter="data")
    back = tmp_path / "back" / "models" / "flow" / "checkpoint.pt"
    assert back.read_bytes() == (work / "models" / "flow" / "checkpoint.pt").read_bytes()


def test_a_left_out_file_with_a_linked_files_bytes_is_copied_from_it_on_a_fresh_folder(tmp_path):
    """A shipped expert's checkpoint, copied by its stage and too big to travel, is copied again from the
    project's file on unpacking; a big file no linked file matches, or whose source changed since, stays out."""
    project, work, out = tmp_path / "project", tmp_path / "w1", tmp_path / "out"
    (project / "models" / "shipped_experts" / "walk").mkdir(parents=True)
    shipped = project / "models" / "shipped_experts" / "walk" / "checkpoint.pt"
    shipped.write_bytes(b"w" * 3_000_000)
    (project / "models" / "shipped_experts" / "squat.pt").write_bytes(b"s" * 3_000_000)  # same size, other bytes
    (work / "models" / "experts" / "walk").mkdir(parents=True)
    (work / "models" / "experts" / "walk" / "checkpoint.pt").write_bytes(shipped.read_bytes())
    (work / "models" / "experts" / "walk" / "trained.pt").write_bytes(b"t" * 3_000_000)
    (work / "models" / "shipped_experts").symlink_to(project / "models" / "shipped_experts")
    out.mkdir()
    record = gpu_chain.pack(work, out, max_file_bytes=2_000_000)
    assert record["copied_from_the_project"] == {"models/experts/walk/checkpoint.pt": "models/shipped_experts/walk/checkpoint.pt"}
    assert [r.split(" ")[0] for r in record["left_out"]] == ["models/experts/walk/trained.pt"]
    assert sum(p.stat().st_size for p in out.glob("chain.tar.*")) < 100_000  # the 3 MB files did not travel
    roomy = tmp_path / "roomy"
    roomy.mkdir()
    record = gpu_chain.pack(work, roomy, max_file_bytes=8_000_000)  # room for the trained checkpoint
    assert record["copied_from_the_project"] == {"models/experts/walk/checkpoint.pt": "models/shipped_experts/walk/checkpoint.pt"}
    assert "models/experts/walk/trained.pt" in record["packed"] and "models/experts/walk/checkpoint.pt" not in record["packed"]

    def fresh(name: str) -> Path:
        folder = tmp_path / name
        (folder / "models").mkdir(parents=True)
        (folder / "models" / "shipped_experts").symlink_to(project / "models" / "shipped_experts")  # as prepare links a dep
        gpu_chain.prepare(folder, {}, [], out, [], project)
        return folder / "models" / "experts" / "walk"

    back = fresh("w2")
    assert (back / "checkpoint.pt").read_bytes() == shipped.read_bytes() and not (back / "trained.pt").exists()
    shipped.write_bytes(b"v" * 3_000_000)  # the project's file changed: its old bytes are not there to copy
    assert not (fresh("w3") / "checkpoint.pt").exists()


def test_a_file_dep_inside_a_folder_dep_is_linked_through_the_folder():
    params = gpu_chain.chain_params(REPO / "profiles" / "gpu_chain.yaml", "three_shipped")
    stages = [gpu_chain.resolve_stage(DVC, params, s) for s in ("train_expert@walk", "train_scratch")]
    external = gpu_chain.external_deps(stages)
    assert "data/retargeted" in external and "data/retargeted/walk.npz" not in external


def test_a_folder_dep_added_later_gets_the_files_an_earlier_call_did_not_link(tmp_path):
    """An earlier call's stages linked data/retargeted/walk.npz alone, so data/retargeted is a real folder
    there; a stage added in a later call reads the whole folder (evaluate: the unseen clips too)."""
    project, work = tmp_path / "project", tmp_path / "work"
    (project / "data" / "retargeted").mkdir(parents=True)
    for name in ("walk.npz", "unseen_00.npz"):
        (project / "data" / "retargeted" / name).write_bytes(name.encode())
    walk = {"name": "train_expert@walk", "cmd": "true", "deps": ["data/retargeted/walk.npz"], "outs": ["models/experts/walk"]}
    gpu_chain.prepare(work, {}, [walk], None, [], project)
    assert not (work / "data" / "retargeted").is_symlink() and not (work / "data" / "retargeted" / "unseen_00.npz").exists()
    evaluate = {"name": "evaluate@flow", "cmd": "true", "deps": ["data/retargeted"], "outs": ["reports/metrics/flow.json"]}
    gpu_chain.prepare(work, {}, [walk, evaluate], None, [], project)
    assert (work / "data" / "retargeted" / "unseen_00.npz").read_bytes() == b"unseen_00.npz"
    assert (work / "data" / "retargeted" / "walk.npz").read_bytes() == b"walk.npz"


def test_a_carried_student_checkpoint_post_trains_another_variant_without_distilling_again(tmp_path):
    """A post-training variant on a base distilled in an earlier session: the flow checkpoint, joined from
    carried parts (tools/file_parts.py), keeps distill@flow done; without it the distillation runs again."""
    params = gpu_chain.chain_params(REPO / "profiles" / "gpu_chain.yaml", "three_shipped", REPO,
                                    ("profiles/ablation.yaml:pt-mc-adr",))  # fmt: skip
    names = ["train_expert@walk", "train_expert@squat", "train_expert@jump", "distill@flow", "posttrain", "evaluate_posttrain"]
    stages = [gpu_chain.resolve_stage(DVC, params, n) for n in names]
    done = {n: {"wall_s": 1.0} for n in names}
    for m in ("walk", "squat", "jump"):
        (tmp_path / "models" / "experts" / m).mkdir(parents=True)
        (tmp_path / "models" / "experts" / m / "checkpoint.pt").write_bytes(b"e")  # restored from the shipped copies
    (tmp_path / "models" / "flow").mkdir()
    (tmp_path / "models" / "flow" / "config.json").write_text("{}")
    again = ("posttrain", "evaluate_posttrain")
    assert "distill@flow" in gpu_chain.stages_to_run(stages, done, tmp_path, again=again)
    (tmp_path / "models" / "flow" / "checkpoint.pt").write_bytes(b"joined")
    assert set(gpu_chain.stages_to_run(stages, done, tmp_path, again=again)) == set(again)


def _tiny_profile(tmp_path, stages_extra: dict | None = None):
    profile = tmp_path / "tiny.yaml"
    overrides = {"expert_motions": ["walk", "squat"], "expert.eval_rollouts": 2, "dagger.rounds": 1, "dagger.num_envs": 8,
                 "dagger.steps_per_round": 20, "dagger.epochs": 1, "evaluate.rollouts": 1} | (stages_extra or {})
    profile.write_text(yaml.safe_dump({"overrides": overrides}))
    return profile


@pytest.fixture(scope="module")
def project(tmp_path_factory) -> Path:
    """A project of the repo's params and stages whose walk and squat references are retargeted here
    from the synthetic library (a fresh clone has no data/retargeted), with the shipped experts."""
    from omx_lib.motion.bvh import human_from_clip
    from omx_lib.motion.retarget import RetargetConfig, retarget_human
    from omx_lib.motion.synthetic import generate

    root = tmp_path_factory.mktemp("project")
    for name in ("params.yaml", "dvc.yaml"):
        shutil.copy(REPO / name, root / name)
    (root / "models").mkdir()
    (root / "models" / "shipped_experts").symlink_to(REPO / "models" / "shipped_experts")
    for motion in ("walk", "squat"):
        retargeted, _ = retarget_human(human_from_clip(generate(motion), motion), RetargetConfig(progress=False))
        retargeted.save(root / "data" / "retargeted" / f"{motion}.npz")
    return root


def _chain(project: Path, *args) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(REPO / "tools" / "gpu_chain.py"), "--project", str(project), *map(str, args)],
                          capture_output=True, text=True, cwd=REPO)


def test_a_chain_resumes_on_a_fresh_folder_from_its_parts_and_publishes_its_report(tmp_path, project):
    """Call 1 evaluates the shipped walk expert and packs; call 2, in a new folder from those parts (a
    fresh machine), skips it and runs squat's and the flow student's; the published experts report heads
    with its provenance, and the distillation report shows the one student that ran."""
    profile = _tiny_profile(tmp_path)
    first = _chain(project, "--profile", profile, "--stages", "train_expert@walk", "--minutes", 5, "--work", tmp_path / "w1",
                   "--out", tmp_path / "o1")
    assert first.returncode == 0, first.stdout + first.stderr
    both = ["train_expert@walk", "train_expert@squat"]
    second = _chain(project, "--profile", profile, "--stages", *both, "distill@flow", "--minutes", 5, "--work", tmp_path / "w2",
                    "--state", tmp_path / "o1", "--out", tmp_path / "o2", "--max-file-mib", 1.5)  # ONNX in, checkpoint out
    assert second.returncode == 0, second.stdout + second.stderr
    assert "train_expert@walk:" not in second.stdout and "train_expert@squat: exit 0" in second.stdout
    walk = (tmp_path / "w1" / "models" / "experts" / "walk" / "metrics.json").read_text()
    assert (tmp_path / "w2" / "models" / "experts" / "walk" / "metrics.json").read_text() == walk
    record = yaml.safe_load((tmp_path / "o2" / "chain.json").read_text())
    assert set(record["done"]) == {*both, "distill@flow"} and record["pending"] == []
    dest = tmp_path / "published"
    changed_since = tmp_path / "changed"  # the profile edited after the GPU run: the published params stay the run's
    changed_since.mkdir()
    changed_profile = _tiny_profile(changed_since, {"evaluate.rollouts": 3})
    published = subprocess.run(
        [sys.executable, str(REPO / "tools" / "publish_chain.py"), "--state", str(tmp_path / "o2"), "--dest", str(dest),
         "--machine", "test CPU", "--commit", "abc", "--date", "2026-12-22", "--profile", str(changed_profile), "--stages", *both,
         "distill@flow", "--work", str(tmp_path / "w3"), "--project", str(project)], capture_output=True, text=True, cwd=REPO)
    assert published.returncode == 0, published.stdout + published.stderr
    assert "train_expert@squat:" not in published.stdout  # done on the "GPU": not rerun though its checkpoint stayed there
    assert (dest / "params.yaml").read_text() == (tmp_path / "w2" / "params.yaml").read_text()
    report = (dest / "experts.md").read_text()
    assert report.startswith("> **Measured on one test CPU, 2026-12-22, commit abc**") and "walk" in report
    assert json.loads((dest / "provenance.json").read_text()) == {"machine": "test CPU", "date": "2026-12-22", "commit": "abc"}
    assert (dest / "models" / "experts" / "walk" / "metrics.json").read_text() == walk
    assert (dest / "models" / "experts" / "squat" / "policy.onnx").stat().st_size > 0  # the experts' small policies
    distill = (dest / "distill.md").read_text()
    assert distill.startswith("> **Measured on one test CPU") and "| walk | flow |" in distill and "mlp_unified |" not in distill
    readme = (dest / "README.md").read_text()
    assert "shows only flow" in readme and "not rendered" in readme  # table1 and the others: their stages did not run
    assert not (dest / "table1.md").exists() and not (dest / "models" / "mlp_unified").exists()
    slim = tmp_path / "slim"  # a seed's run of the same experts: their ONNX files stay out
    published = subprocess.run(
        [sys.executable, str(REPO / "tools" / "publish_chain.py"), "--state", str(tmp_path / "o2"), "--dest", str(slim),
         "--machine", "test CPU", "--commit", "abc", "--date", "2026-12-22", "--profile", str(changed_profile), "--stages", *both,
         "distill@flow", "--work", str(tmp_path / "w4"), "--project", str(project), "--without-policies"],
        capture_output=True, text=True, cwd=REPO)  # fmt: skip
    assert published.returncode == 0, published.stdout + published.stderr
    assert not list(slim.rglob("*.onnx")) and (slim / "models" / "experts" / "walk" / "metrics.json").read_text() == walk
    assert "models/experts/walk/policy.onnx (--without-policies)" in (slim / "left_out.txt").read_text()


def test_a_done_stage_whose_outputs_were_left_out_runs_again(tmp_path, project):
    """Packed without its checkpoint (over --max-file-mib), the walk expert's stage is done but not
    complete on a fresh machine: it runs again there, since the experts' report, which runs, reads the
    experts' folder. The shipped expert's copy (the default `expert.source: shipped`) is copied from the
    project instead."""
    for source, runs_again in (("train", True), ("shipped", False)):
        folder = tmp_path / source
        folder.mkdir()
        profile = _tiny_profile(folder, {"expert.source": source, "expert.iterations": 1, "expert.num_envs": 4,
                                         "expert_motions": ["walk"]})  # the experts' report reads every expert
        first = _chain(project, "--profile", profile, "--stages", "train_expert@walk", "--minutes", 5, "--work", folder / "w1",
                       "--out", folder / "o1", "--max-file-mib", 1.5)  # ONNX in, checkpoint out
        assert first.returncode == 0, first.stdout + first.stderr
        record = yaml.safe_load((folder / "o1" / "chain.json").read_text())
        assert any(r.startswith("models/experts/walk/checkpoint.pt") for r in record["left_out"]) is runs_again
        again = _chain(project, "--profile", profile, "--stages", "train_expert@walk", "experts_report", "--minutes", 5,
                       "--work", folder / "w2", "--state", folder / "o1", "--out", folder / "o2")
        assert again.returncode == 0 and ("train_expert@walk: exit 0" in again.stdout) is runs_again, again.stdout + again.stderr
        checkpoint = folder / "w2" / "models" / "experts" / "walk" / "checkpoint.pt"
        assert checkpoint.exists()
        if not runs_again:
            assert checkpoint.read_bytes() == (REPO / "models" / "shipped_experts" / "walk" / "checkpoint.pt").read_bytes()


def test_a_done_stage_runs_again_only_for_a_running_stage_that_reads_its_left_out_output(tmp_path):
    """On a fresh machine a done stage whose big output was left out stays done while no running stage
    reads that output (an evaluated student's checkpoint); a stage that reads it makes it run again, and
    then the done stage that reads its other output runs again too, so its result is of the new output."""
    project = tmp_path / "project"
    project.mkdir()
    (project / "params.yaml").write_text("big: {bytes: 2000000}\n")
    (project / "dvc.yaml").write_text(yaml.safe_dump({"stages": {
        "write": {"cmd": "head -c ${big.bytes} /dev/zero > big.bin && date +%s%N > small.txt", "outs": ["big.bin", "small.txt"]},
        "copy_small": {"cmd": "cp small.txt copied.txt", "deps": ["small.txt"], "outs": ["copied.txt"]},
        "count_big": {"cmd": "wc -c < big.bin > count.txt", "deps": ["big.bin"], "outs": ["count.txt"]}}}))  # fmt: skip
    profile = tmp_path / "none.yaml"
    profile.write_text("overrides: {}\n")
    common = ["--profile", profile, "--minutes", 1, "--max-file-mib", 1]
    first = _chain(project, *common, "--stages", "write", "copy_small", "--work", tmp_path / "w1", "--out", tmp_path / "o1")
    left_out = (tmp_path / "o1" / "chain.json").read_text()
    assert first.returncode == 0 and "big.bin (2 MiB)" in left_out, first.stdout + first.stderr
    same = _chain(project, *common, "--stages", "write", "copy_small", "--work", tmp_path / "w2", "--state", tmp_path / "o1",
                  "--out", tmp_path / "o2")
    assert same.returncode == 0 and "exit 0" not in same.stdout and not (tmp_path / "w2" / "big.bin").exists(), same.stdout
    more = _chain(project, *common, "--stages", "write", "copy_small", "count_big", "--work", tmp_path / "w3",
                  "--state", tmp_path / "o1", "--out", tmp_path / "o3")
    assert more.returncode == 0, more.stdout + more.stderr
    assert "write: done in an earlier call, runs again: big.bin was left out and count_big reads it" in more.stdout
    assert "copy_small: done in an earlier call, runs again: it reads small.txt, which write writes again" in more.stdout
    w3 = tmp_path / "w3"
    assert (w3 / "count.txt").read_text().strip() == "2000000"
    assert (w3 / "copied.txt").read_text() == (w3 / "small.txt").read_text() != (tmp_path / "w1" / "small.txt").read_text()


def test_a_stage_stopped_at_a_deadline_records_its_time_over_every_call(tmp_path):
    """A stage that spans calls (stopped, then resumed) reports the wall time of all its runs, not of the
    last call's only: the chain's stage-by-stage wall time is the sum."""
    project = tmp_path / "project"
    project.mkdir()
    (project / "params.yaml").write_text("nap: {seconds: 3}\n")
    (project / "dvc.yaml").write_text(yaml.safe_dump({"stages": {"nap": {
        "cmd": "sleep ${nap.seconds} && touch rested", "outs": ["rested"]}}}))  # fmt: skip
    profile = tmp_path / "none.yaml"
    profile.write_text("overrides: {}\n")
    args = ["--profile", profile, "--stages", "nap", "--work", tmp_path / "w", "--out", tmp_path / "o"]
    stopped = _chain(project, *args, "--minutes", 3 / 60)
    assert stopped.returncode == 0 and "nap: stopped at the deadline" in stopped.stdout, stopped.stdout + stopped.stderr
    finished = _chain(project, *args, "--minutes", 1)
    assert finished.returncode == 0 and "nap: exit 0" in finished.stdout, finished.stdout + finished.stderr
    wall_s = yaml.safe_load((tmp_path / "o" / "chain.json").read_text())["done"]["nap"]["wall_s"]
    assert 5.5 <= wall_s < 20.0  # 3 s stopped + 3 s finished (the last call alone: 3-4 s)


def test_a_project_output_rendered_from_the_chains_files_is_not_linked_but_data_further_down_is(tmp_path):
    """The project's videos of its own policy are not the chain's: a chain stage that reads them finds
    none (not the project's). Data recorded with the policy and fitted further down (the measured logs
    and what sysid identifies from them) is linked. A done stage named in --again runs again."""
    project = tmp_path / "project"
    (project / "videos").mkdir(parents=True)
    (project / "videos" / "project_policy.gif").write_text("not the chain's policy")
    (project / "fit.txt").write_text("fitted from the project's logs\n")
    (project / "params.yaml").write_text("{}\n")
    (project / "dvc.yaml").write_text(yaml.safe_dump({"stages": {
        "train": {"cmd": "echo chain > model.txt", "outs": ["model.txt"]},
        "render": {"cmd": "mkdir -p videos && cp model.txt videos/x.gif", "deps": ["model.txt"], "outs": ["videos"]},
        "record": {"cmd": "cp model.txt logs.txt", "deps": ["model.txt"], "outs": ["logs.txt"]},
        "fit": {"cmd": "cp logs.txt fit.txt", "deps": ["logs.txt"], "outs": ["fit.txt"]},
        "report": {"cmd": "(ls videos 2>/dev/null | wc -l; cat fit.txt) > report.txt", "deps": ["model.txt", "videos", "fit.txt"],
                   "outs": ["report.txt"]}}}))  # fmt: skip
    profile = tmp_path / "none.yaml"
    profile.write_text("overrides: {}\n")
    args = ["--profile", profile, "--minutes", 1, "--stages", "train", "report", "--work", tmp_path / "w",
            "--out", tmp_path / "o"]
    first = _chain(project, *args)
    assert first.returncode == 0, first.stdout + first.stderr
    assert "not linked from the project: videos (the project's render writes it from its model.txt" in first.stdout
    assert (tmp_path / "w" / "report.txt").read_text() == "0\nfitted from the project's logs\n"
    again = _chain(project, *args, "--again", "report")
    assert "train:" not in again.stdout and "report: done in an earlier call, runs again: named to run again" in again.stdout


def test_the_published_left_out_list_holds_every_calls_but_what_the_last_parts_brought_back(tmp_path):
    """A call on a fresh machine lists only what it left out itself; the published list is over every call."""
    _spec_p = importlib.util.spec_from_file_location("publish_chain", REPO / "tools" / "publish_chain.py")
    publish_chain = importlib.util.module_from_spec(_spec_p)
    _spec_p.loader.exec_module(publish_chain)
    record = lambda left_out, packed=(), copies=None: {"left_out": left_out, "packed": list(packed),  # noqa: E731
                                                      "copied_from_the_project": copies or {}}
    calls = {"chain.call1.json": record(["flow/checkpoint.pt (199 MiB)", "expert/checkpoint.pt (7 MiB)", "scratch.pt (6 MiB)"]),
             "chain.call10.json": record(["residual.pt (22 MiB)"]),
             "chain.call2.json": record(["flow/checkpoint.pt (199 MiB)"])}
    last = record(["scratch.pt (5 MiB)"], packed=["residual.pt"], copies={"expert/checkpoint.pt": "shipped/checkpoint.pt"})
    for name, rec in calls.items():
        (tmp_path / name).write_text(json.dumps(rec))
    (tmp_path / "chain.json").write_text(json.dumps(last))
    assert publish_chain.left_out_over_calls(tmp_path, last) == ["flow/checkpoint.pt (199 MiB)", "scratch.pt (5 MiB)"]


def test_an_overlay_applies_a_table4_row_over_the_chain_s_variant():
    base = gpu_chain.chain_params(REPO / "profiles" / "gpu_chain.yaml", "three_shipped")
    row = gpu_chain.chain_params(REPO / "profiles" / "gpu_chain.yaml", "three_shipped",
                                 overlays=(str(REPO / "profiles" / "ablation.yaml") + ":pt-mc",))
    assert base["posttrain"]["adr"] and not row["posttrain"]["adr"] and not row["posttrain"]["ps"]
    assert row["posttrain"] | {"adr": True, "ps": True} == base["posttrain"]  # the row's flags, nothing else
    assert {k: v for k, v in row.items() if k != "posttrain"} == {k: v for k, v in base.items() if k != "posttrain"}
    with pytest.raises(gpu_chain.ChainError, match="expected PROFILE:VARIANT"):
        gpu_chain.chain_params(REPO / "profiles" / "gpu_chain.yaml", "three_shipped", overlays=("pt-mc",))
    with pytest.raises(gpu_chain.ChainError, match="unknown variant"):
        gpu_chain.chain_params(REPO / "profiles" / "gpu_chain.yaml", None, overlays=(f"{REPO}/profiles/ablation.yaml:pt-x",))


def test_a_done_stage_named_again_and_stopped_at_the_deadline_runs_on_in_the_next_call(tmp_path):
    """A done stage run again (--again) and stopped at a deadline is no longer done: the next call,
    which does not name it, resumes it, and the stage that reads its output runs again after it; its
    wall time is that of its new runs only."""
    project = tmp_path / "project"
    project.mkdir()
    (project / "params.yaml").write_text("nap: {seconds: 0}\n")
    (project / "dvc.yaml").write_text(yaml.safe_dump({"stages": {
        "nap": {"cmd": "sleep ${nap.seconds} && date +%s%N > rested", "outs": ["rested"]},
        "copy": {"cmd": "cp rested copied", "deps": ["rested"], "outs": ["copied"]}}}))  # fmt: skip
    profile = tmp_path / "none.yaml"
    profile.write_text("overrides: {}\n")
    args = ["--profile", profile, "--stages", "nap", "copy", "--work", tmp_path / "w", "--out", tmp_path / "o"]
    assert _chain(project, *args, "--minutes", 1).returncode == 0
    (project / "params.yaml").write_text("nap: {seconds: 3}\n")
    stopped = _chain(project, *args, "--minutes", 1.5 / 60, "--again", "nap")
    assert "nap: stopped at the deadline" in stopped.stdout, stopped.stdout + stopped.stderr
    assert yaml.safe_load((tmp_path / "o" / "chain.json").read_text())["pending"] == ["nap", "copy"]
    finished = _chain(project, *args, "--minutes", 1)
    assert "nap: exit 0" in finished.stdout and "copy: exit 0" in finished.stdout, finished.stdout + finished.stderr
    w = tmp_path / "w"
    assert (w / "copied").read_text() == (w / "rested").read_text()
    wall_s = yaml.safe_load((tmp_path / "o" / "chain.json").read_text())["done"]["nap"]["wall_s"]
    assert 4.0 <= wall_s < 20.0  # 1.5 s stopped + 3 s finished, the first 0 s run not counted
