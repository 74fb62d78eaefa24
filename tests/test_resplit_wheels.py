"""tools/resplit_wheels.sh: the warp wheel re-split into parts that fit beside the tree, joined byte for byte."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

from tests.conftest import REPO

MIB = 1024 * 1024


def _git(cwd: Path, *args: str) -> None:
    subprocess.run(["git", *args], cwd=cwd, check=True, capture_output=True)


def test_resplit_parts_fit_beside_the_tree_and_join_to_the_wheel(tmp_path):
    repo = tmp_path / "repo"
    (repo / "tools").mkdir(parents=True)
    shutil.copy(REPO / "tools" / "resplit_wheels.sh", repo / "tools")
    (repo / "big.bin").write_bytes(os.urandom(40 * MIB))  # a tree of 40 MiB leaves 22 MiB per part
    _git(repo, "init", "-q")
    _git(repo, "add", "-A")
    wheel = os.urandom(100 * MIB + 12345)
    quarter = -(-len(wheel) // 4)
    for i in range(4):  # as ../shared/device/stage-wheels.sh leaves them
        folder = repo / ".devwheels" / f"p{i + 2}"
        folder.mkdir(parents=True)
        (folder / f"warp.part.0{i}").write_bytes(wheel[i * quarter : (i + 1) * quarter])
    (repo / ".devwheels" / "p5" / "WARP_WHEEL_NAME").write_text("warp_lang-1.19.0-py3-none-any.whl\n")
    install = "cp .devwheels/{0}/warp.part.* .devwheels/{0}/WARP_WHEEL_NAME /tmp/w/\n"  # the shared script's first line
    (repo / ".devwheels" / "p5" / "install-wheels.sh").write_text(install.format("p5"))
    (repo / ".devwheels" / "w7").mkdir()  # an earlier split's, for a larger tree
    (repo / ".devwheels" / "warp_cache").mkdir()  # another folder kept there (a name that also starts with w)
    (repo / ".devwheels" / "warp_cache" / "kernels.tgz").write_bytes(b"kept")
    proc = subprocess.run(["bash", "tools/resplit_wheels.sh"], cwd=repo, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert (repo / ".devwheels" / "warp_cache" / "kernels.tgz").read_bytes() == b"kept"
    folders = sorted((repo / ".devwheels").glob("w[0-9]*"), key=lambda p: int(p.name[1:]))
    assert len(folders) == 5 and proc.stdout.count("command: cp .devwheels/w") == 4
    assert f"bash .devwheels/w{len(folders)}/install.sh" in proc.stdout
    tree = (repo / "big.bin").stat().st_size
    for folder in folders:  # every call: the tree, one folder and the 2 MiB margin fit under 64 MiB
        assert tree + sum(f.stat().st_size for f in folder.iterdir()) <= 62 * MIB
    parts = sorted((p for f in folders for p in f.glob("warp.part.*")), key=lambda p: p.name)
    assert b"".join(p.read_bytes() for p in parts) == wheel
    assert (folders[-1] / "WARP_WHEEL_NAME").read_text().strip() == "warp_lang-1.19.0-py3-none-any.whl"
    assert (folders[-1] / "install.sh").read_text() == install.format(folders[-1].name)  # it reads the last folder


def test_resplit_refuses_a_tree_that_leaves_no_room(tmp_path):
    repo = tmp_path / "repo"
    (repo / "tools").mkdir(parents=True)
    shutil.copy(REPO / "tools" / "resplit_wheels.sh", repo / "tools")
    (repo / "big.bin").write_bytes(b"\0" * (60 * MIB))
    _git(repo, "init", "-q")
    _git(repo, "add", "-A")
    (repo / ".devwheels" / "p5").mkdir(parents=True)
    (repo / ".devwheels" / "p5" / "WARP_WHEEL_NAME").write_text("w.whl\n")
    proc = subprocess.run(["bash", "tools/resplit_wheels.sh"], cwd=repo, capture_output=True, text=True)
    assert proc.returncode == 1 and proc.stderr.count("\n") == 1 and "leaves no room" in proc.stderr
