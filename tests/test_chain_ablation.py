"""tools/chain_ablation.py: Table 4 from post-training rows published from the GPU chain."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import yaml

from tests.conftest import REPO

PARAMS = yaml.safe_load((REPO / "params.yaml").read_text())


def _published(folder: Path, flags: dict, seed: int, base_success: float, success: float, iterations: int = 94) -> Path:
    """A published chain folder with post-training run under `flags` (posttrain keys) for `iterations`."""
    params = json.loads(json.dumps(PARAMS))
    params["posttrain"] |= flags | {"seed": seed}
    cell = {"mpjpe_mm": 50.0, "dvel_mm_per_frame": 1.0, "dacc_mm_per_frame2": 1.0, "torque_clipped_share": 0.05,
            "knee_braking_share": 0.02, "episodes": 30}  # fmt: skip
    metrics = {"aggressive": {"base": cell | {"success_rate": base_success}, "posttrained": cell | {"success_rate": success}}}
    (folder / "models" / "residual").mkdir(parents=True)
    (folder / "params.yaml").write_text(yaml.safe_dump(params))
    (folder / "models" / "residual" / "metrics.json").write_text(json.dumps(metrics))
    steps = 98_304
    curve = "iteration,env_steps,return\n" + "".join(f"{i},{i * steps},1.0\n" for i in (10, iterations))
    (folder / "models" / "residual" / "curve.csv").write_text(curve)
    (folder / "provenance.json").write_text(json.dumps({"machine": "test GPU", "date": "2026-12-24", "commit": "abc1234"}))
    return folder


def _render(tmp_path: Path, *folders: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(REPO / "tools" / "chain_ablation.py"), "--runs", *map(str, folders),
                           "--out", str(tmp_path / "t4.md")], capture_output=True, text=True, cwd=REPO)


MC = {"mc": True, "adr": False, "ps": False, "actuator": "nominal"}
FULL = {"mc": True, "adr": True, "ps": True, "actuator": "nominal"}


def test_rows_are_named_by_their_flags_in_the_papers_order_each_beside_its_own_base(tmp_path):
    full = _published(tmp_path / "full", FULL, 0, 0.2, 0.1)
    mc = _published(tmp_path / "mc", MC, 0, 0.5, 0.6)  # another session: another base
    done = _render(tmp_path, full, mc)
    assert done.returncode == 0, done.stderr
    rows = [line.split(" | ")[:4] for line in (tmp_path / "t4.md").read_text().splitlines() if line.startswith("| None")
            or line.startswith("| pt-")]  # fmt: skip
    assert rows == [["| None (base only)", "abc1234", "0", "50.0"], ["| pt-mc (MC)", "abc1234", "0", "60.0"],
                    ["| None (base only)", "abc1234", "0", "20.0"], ["| pt-full (MC+ADR+PS)", "abc1234", "0", "10.0"]]
    report = (tmp_path / "t4.md").read_text()
    assert "Not every variant post-trained the same base policy" in report and "pt-mc-seed0, test GPU, 2026-12-24" in report


def test_a_folder_without_post_training_or_of_no_row_is_refused_naming_the_file(tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    refused = _render(tmp_path, empty)
    assert refused.returncode == 2 and "params.yaml: missing" in refused.stderr and not (tmp_path / "t4.md").exists()
    odd = _published(tmp_path / "odd", {"mc": False, "adr": True, "ps": False, "actuator": "nominal"}, 0, 0.1, 0.1)
    refused = _render(tmp_path, odd)
    assert refused.returncode == 2 and "match no row of ablation.yaml" in refused.stderr
    a, b = _published(tmp_path / "a", MC, 1, 0.1, 0.2), _published(tmp_path / "b", MC, 1, 0.1, 0.3)
    refused = _render(tmp_path, a, b)
    assert refused.returncode == 2 and f"{b}" in refused.stderr and "pt-mc-seed1: the same row and seed twice" in refused.stderr


def test_each_row_s_training_iterations_are_given_and_a_difference_is_flagged(tmp_path):
    """Time-budgeted rows trained 134 (MC) and 64 (MC+ADR) iterations on 2026-12-24/25: the caption says so."""
    mc = _published(tmp_path / "mc", MC, 0, 0.2, 0.2, iterations=134)
    adr = _published(tmp_path / "adr", MC | {"adr": True}, 0, 0.2, 0.2, iterations=64)
    assert _render(tmp_path, mc, adr).returncode == 0
    report = (tmp_path / "t4.md").read_text()
    assert f"`{mc}` 134 (13.2 M env steps); `{adr}` 64 (6.3 M env steps)" in report
    assert "differ in training as well as in their flags" in report
    same = _published(tmp_path / "adr100", MC | {"adr": True}, 0, 0.2, 0.2, iterations=134)
    assert _render(tmp_path, mc, same).returncode == 0
    assert "differ in training" not in (tmp_path / "t4.md").read_text()
    (same / "models" / "residual" / "curve.csv").unlink()
    refused = _render(tmp_path, mc, same)
    assert refused.returncode == 2 and "curve.csv: missing" in refused.stderr
