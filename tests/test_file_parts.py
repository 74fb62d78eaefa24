"""tools/file_parts.py: a file too big for one device call, split into checked parts and joined back."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from tests.conftest import REPO


def _tool(*args: object, cwd: Path) -> subprocess.CompletedProcess:
    env = os.environ | {"PYTHONPATH": str(REPO)}
    return subprocess.run([sys.executable, str(REPO / "tools" / "file_parts.py"), *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, env=env)  # fmt: skip


def test_parts_of_a_file_join_to_its_bytes_and_a_changed_or_missing_part_is_refused(tmp_path):
    original = tmp_path / "checkpoint.pt"
    original.write_bytes(os.urandom(2_500_000) + b"tail")  # 3 parts of 1 MiB, the last short
    done = _tool("split", original, "--part-mib", 1, "--out", tmp_path / "parts", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    manifest = tmp_path / "parts" / "checkpoint.pt.manifest.json"
    record = json.loads(manifest.read_text())
    assert [p["size"] for p in record["parts"]] == [2**20, 2**20, 2_500_004 - 2 * 2**20]
    assert done.stdout.splitlines()[0].startswith(str(manifest))
    joined = tmp_path / "back" / "checkpoint.pt"
    done = _tool("join", manifest, "--to", joined, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert joined.read_bytes() == original.read_bytes()

    part1 = tmp_path / "parts" / "checkpoint.pt.part01"
    good = part1.read_bytes()
    part1.write_bytes(good[:-1] + bytes([good[-1] ^ 1]))  # one bit flipped, same size
    refused = _tool("join", manifest, "--to", tmp_path / "again.pt", cwd=tmp_path)
    assert refused.returncode == 2 and str(part1) in refused.stderr and "sha256" in refused.stderr
    assert refused.stderr.strip().count("\n") == 0 and not (tmp_path / "again.pt").exists()
    part1.unlink()
    refused = _tool("join", manifest, "--to", tmp_path / "again.pt", cwd=tmp_path)
    assert refused.returncode == 2 and "missing: part 2 of 3" in refused.stderr
    assert not list(tmp_path.glob("*again*")) and not list(tmp_path.glob(".again*"))  # no partial file either


def test_a_manifest_whose_whole_digest_disagrees_with_its_parts_is_refused(tmp_path):
    """Parts from two splits mixed under one manifest: each part matches its own entry, the whole does not."""
    original = tmp_path / "a.bin"
    original.write_bytes(b"x" * 3000)
    assert _tool("split", original, "--part-mib", 0.001, "--out", tmp_path / "p", cwd=tmp_path).returncode == 0
    manifest = tmp_path / "p" / "a.bin.manifest.json"
    record = json.loads(manifest.read_text())
    manifest.write_text(json.dumps(record | {"sha256": "0" * 64}))
    refused = _tool("join", manifest, "--to", tmp_path / "a2.bin", cwd=tmp_path)
    assert refused.returncode == 2 and "join to other bytes" in refused.stderr and not (tmp_path / "a2.bin").exists()
    for broken in ("{not json", json.dumps(record | {"parts": [{"file": "a.bin.part00"}]})):  # a part without its size
        manifest.write_text(broken)
        refused = _tool("join", manifest, "--to", tmp_path / "a2.bin", cwd=tmp_path)
        assert refused.returncode == 2 and str(manifest) in refused.stderr and "not a manifest" in refused.stderr
