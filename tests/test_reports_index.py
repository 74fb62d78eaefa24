"""reports/README.md: every report, record and GPU run folder in reports/ is in the index, and nothing else."""

from __future__ import annotations

import re
import subprocess

from tests.conftest import REPO


def test_the_reports_index_names_every_committed_entry_of_reports_and_no_other():
    tracked = subprocess.run(["git", "ls-files", "reports"], cwd=REPO, capture_output=True, text=True, check=True).stdout
    entries = {p.split("/")[1] + ("/" if p.count("/") > 1 else "") for p in tracked.split()} - {"README.md"}
    index = (REPO / "reports" / "README.md").read_text()
    named = {m for m in re.findall(r"^- `([^`]+)`", index, flags=re.M)}
    named |= {m for line in index.splitlines() if line.startswith("- ") for m in re.findall(r"`([\w.-]+/?)`", line)
              if m.endswith(("/", ".md"))}  # fmt: skip
    assert entries - named == set(), "in reports/ but not in reports/README.md"
    assert {n for n in named if (n.endswith("/") or n.endswith(".md"))} - entries == set(), "in the index, not in reports/"
