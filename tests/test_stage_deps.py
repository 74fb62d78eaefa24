"""Each DVC stage depends on exactly the project files its script imports (tools/stage_deps.py)."""

from __future__ import annotations

import sys
from pathlib import Path

import yaml

from tests.conftest import REPO

sys.path.insert(0, str(REPO / "tools"))
import stage_deps


def test_every_stage_depends_on_exactly_its_import_closure():
    dvc = yaml.safe_load((REPO / "dvc.yaml").read_text())
    assert stage_deps.differences(dvc) == []


def test_the_closure_follows_imports_inside_functions_and_package_inits(tmp_path: Path):
    (tmp_path / "pipeline").mkdir()
    (tmp_path / "omx_lib" / "sub").mkdir(parents=True)
    for f in ("pipeline/__init__.py", "omx_lib/__init__.py", "omx_lib/sub/__init__.py", "omx_lib/unused.py"):
        (tmp_path / f).write_text("")
    (tmp_path / "pipeline" / "stage.py").write_text("import numpy\nfrom omx_lib.sub import leaf\n")
    (tmp_path / "omx_lib" / "sub" / "leaf.py").write_text("def f():\n    from omx_lib import late\n    return late\n")
    (tmp_path / "omx_lib" / "late.py").write_text("")
    deps = stage_deps.code_deps("python -m pipeline.stage --x 1", tmp_path)
    assert deps == [
        "omx_lib/__init__.py", "omx_lib/late.py", "omx_lib/sub/__init__.py", "omx_lib/sub/leaf.py",
        "pipeline/__init__.py", "pipeline/stage.py",
    ]  # fmt: skip


def test_a_missing_or_extra_code_dep_is_reported(tmp_path: Path):
    (tmp_path / "pipeline").mkdir()
    (tmp_path / "pipeline" / "__init__.py").write_text("")
    (tmp_path / "pipeline" / "a.py").write_text("")
    (tmp_path / "pipeline" / "b.py").write_text("")
    body = {"cmd": "python -m pipeline.a ${item}", "deps": ["data/in", "pipeline/b.py"]}
    dvc = {"stages": {"s": {"foreach": ["x"], "do": body}}}
    assert stage_deps.differences(dvc, tmp_path) == [
        "s: imports pipeline/__init__.py but does not depend on it",
        "s: imports pipeline/a.py but does not depend on it",
        "s: depends on pipeline/b.py but does not import it",
    ]
    fixed = yaml.safe_load(stage_deps.rewrite(yaml.safe_dump(dvc, sort_keys=False), tmp_path))
    assert fixed["stages"]["s"]["do"]["deps"] == ["data/in", "pipeline/__init__.py", "pipeline/a.py"]
    assert stage_deps.differences(fixed, tmp_path) == []


def test_the_rewrite_keeps_dvc_yaml_s_comments_and_data_deps_as_written(tmp_path: Path):
    (tmp_path / "pipeline").mkdir()
    for f in ("__init__.py", "a.py", "b.py"):
        (tmp_path / "pipeline" / f).write_text("")
    text = (
        "stages:\n"
        "  s:\n"
        "    foreach: [x]\n"
        "    do:\n"
        "      cmd: python -m pipeline.a ${item}\n"
        "      deps:\n"
        "      - data/in  # the clips\n"
        "      - pipeline/b.py\n"
        "      params:\n"
        "      - motions.${item}  # its BVH unit\n"
        "  t:\n"
        "    cmd: python -m pipeline.b\n"
        "    deps:\n"
        "    - pipeline/__init__.py\n"
        "    - pipeline/b.py\n"
        "    outs:\n"
        "    - out\n"
    )
    fixed = stage_deps.rewrite(text, tmp_path)
    assert "      - data/in  # the clips\n      - pipeline/__init__.py\n      - pipeline/a.py\n      params:" in fixed
    assert "- motions.${item}  # its BVH unit\n" in fixed and fixed.endswith("    - pipeline/b.py\n    outs:\n    - out\n")
    assert stage_deps.differences(yaml.safe_load(fixed), tmp_path) == []
    assert stage_deps.rewrite(fixed, tmp_path) == fixed


def test_a_motion_s_retarget_stage_declares_its_own_entry_and_no_other():
    """The BVH unit and up_axis live in the motion's entry, which the command line does not carry: each
    retarget stage declares that entry as a param (so DVC reruns it when the entry changes), not the whole
    `motions` table, which would rerun every motion when one is edited."""
    declared = yaml.safe_load((REPO / "dvc.yaml").read_text())["stages"]["retarget"]["do"]["params"]
    assert "motions.${key}" in declared and "motions" not in declared
    lock = yaml.safe_load((REPO / "dvc.lock").read_text())["stages"]
    retargets = {name.split("@")[1]: stage for name, stage in lock.items() if name.startswith("retarget@")}
    assert retargets
    for motion, stage in retargets.items():
        assert [k for k in stage["params"]["params.yaml"] if k.startswith("motions")] == [f"motions.{motion}"]
