"""tools/fanout.py on a local Ray instance (CPU workers) and a small DVC project of its own: a
fan-out of resumable stages behind an upstream stage, as the experts behind the retargeting."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from tests.test_pipeline import _env, _run

pytest.importorskip("ray")

FANOUT = Path(__file__).resolve().parent.parent / "tools" / "fanout.py"
ITEMS = ["a", "b", "c"]

# Each work stage takes `steps` steps of a running checksum, checkpointing after each (a persist
# output, so a rerun resumes), and logs the step each invocation started at (outside DVC's view).
# The checkpoint is written to a temporary file and renamed, as omx_lib.io writes the real ones: a
# stage killed with its worker must leave the last whole checkpoint, not a truncated one.
STEP_PY = """
import json, os, sys, time
from pathlib import Path
item, steps, delay = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
ck = Path("ckpt") / f"{item}.json"
state = json.loads(ck.read_text()) if ck.exists() else {"step": 0, "acc": int(Path("src.txt").read_text())}
Path("logs").mkdir(exist_ok=True)
with open(f"logs/{item}.log", "a") as log:
    log.write(f"{os.getpid()} {state['step']}\\n")
while state["step"] < steps:
    state["acc"] = (state["acc"] * 31 + state["step"] + ord(item)) % 1000003
    state["step"] += 1
    ck.parent.mkdir(exist_ok=True)
    Path(f"{ck}.tmp").write_text(json.dumps(state))
    os.replace(f"{ck}.tmp", ck)
    time.sleep(delay)
Path("out").mkdir(exist_ok=True)
Path("out", f"{item}.txt").write_text(f"{state['acc']}\\n")
"""


def expected_checksum(item: str, steps: int, source: int = 7) -> str:
    acc = source
    for step in range(steps):
        acc = (acc * 31 + step + ord(item)) % 1000003
    return f"{acc}\n"


def _dvc(cwd: Path, tmp: Path, *args: str) -> str:
    return _run([sys.executable, "-m", "dvc", *args], cwd, tmp).stdout


def make_project(root: Path, tmp: Path, steps: int, delay_s: float) -> Path:
    root.mkdir()
    (root / "step.py").write_text(STEP_PY)
    (root / "params.yaml").write_text(yaml.safe_dump({"items": ITEMS, "steps": steps, "delay": delay_s}))
    work = {
        "foreach": "${items}",
        "do": {
            "cmd": "python step.py ${item} ${steps} ${delay}",
            "deps": ["step.py", "src.txt"],
            "params": ["steps"],
            "outs": ["out/${item}.txt", {"ckpt/${item}.json": {"persist": True}}],
        },
    }
    source = {"cmd": "python -c \"open('src.txt', 'w').write('7')\"", "outs": ["src.txt"]}
    (root / "dvc.yaml").write_text(yaml.safe_dump({"stages": {"source": source, "work": work}}, sort_keys=False))
    _run(["git", "init", "-q"], root, tmp)
    _dvc(root, tmp, "init", "-q")
    _run(["git", "add", "-A"], root, tmp)
    _run(["git", "commit", "-qm", "project"], root, tmp)
    return root


def _lock(root: Path) -> dict:
    return yaml.safe_load((root / "dvc.lock").read_text())["stages"]


def _fanout(root: Path, tmp: Path) -> subprocess.CompletedProcess:
    return _run([sys.executable, str(FANOUT), "work@*"], root, tmp)


def test_the_fanout_leaves_what_a_serial_repro_leaves_and_a_second_call_runs_nothing(tmp_path):
    serial = make_project(tmp_path / "serial", tmp_path, steps=5, delay_s=0.0)
    fanned = tmp_path / "fanned"
    shutil.copytree(serial, fanned)
    _dvc(serial, tmp_path, "repro", "-q")
    first = _fanout(fanned, tmp_path)
    assert "bringing source up to date first" in first.stdout
    for item in ITEMS:
        assert f"work@{item} done and committed" in first.stdout
        assert (fanned / "out" / f"{item}.txt").read_text() == expected_checksum(item, 5)
    assert _lock(fanned) == _lock(serial)  # the same deps, params and output hashes, stage by stage
    assert json.loads(_dvc(fanned, tmp_path, "status", "--json")) == {}
    second = _fanout(fanned, tmp_path)
    assert "up to date; nothing to run" in second.stdout


def _ray_worker_of(pid: int) -> int:
    """The Ray worker process above a stage's process (its command line names the task)."""
    while pid > 1:
        cmdline = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")
        if b"ray::" in cmdline or b"default_worker.py" in cmdline:
            return pid
        pid = int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])
    raise AssertionError("no Ray worker above the stage's process")


def test_a_stage_whose_worker_is_killed_is_retried_and_resumes_from_its_checkpoint(tmp_path):
    root = make_project(tmp_path / "project", tmp_path, steps=40, delay_s=0.1)
    fanout = subprocess.Popen(
        [sys.executable, str(FANOUT), "work@*"], cwd=root, env=_env(tmp_path), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        text=True,
    )  # fmt: skip
    try:
        ckpt = root / "ckpt" / "a.json"
        deadline = time.time() + 120
        while not (ckpt.exists() and ckpt.read_text() and json.loads(ckpt.read_text())["step"] >= 8):
            assert time.time() < deadline and fanout.poll() is None, "stage a never got going"
            time.sleep(0.05)
        stage_pid = int((root / "logs" / "a.log").read_text().split()[0])
        os.kill(_ray_worker_of(stage_pid), signal.SIGKILL)
        out, _ = fanout.communicate(timeout=240)
    finally:
        fanout.kill()
    assert fanout.returncode == 0, out
    starts = [int(line.split()[1]) for line in (root / "logs" / "a.log").read_text().splitlines()]
    assert starts[0] == 0 and len(starts) == 2 and 8 <= starts[1] < 40  # resumed, not restarted
    assert (root / "out" / "a.txt").read_text() == expected_checksum("a", 40)
    assert json.loads(_dvc(root, tmp_path, "status", "--json")) == {}


@pytest.mark.parametrize(("breakage", "said"), [("exit", "failed (exit 3)"), ("no_output", "ran but could not be committed")])
def test_a_failing_stage_is_named_and_not_committed_while_the_others_are(tmp_path, breakage, said):
    root = make_project(tmp_path / "project", tmp_path, steps=3, delay_s=0.0)
    broken = {"exit": "import sys; sys.exit(3)", "no_output": "import sys; sys.exit(0)"}[breakage]
    (root / "step.py").write_text(f"import sys\nif sys.argv[1] == 'b':\n    {broken}\n" + STEP_PY)
    proc = _run([sys.executable, str(FANOUT), "work@*"], root, tmp_path, check=False)
    assert proc.returncode == 1 and f"work@b {said}" in proc.stderr and "1 stages failed: work@b" in proc.stderr
    committed = _lock(root)
    assert {"work@a", "work@c"} <= set(committed) and "work@b" not in committed
