"""Run a DVC pipeline's out-of-date stages as Ray tasks, then record them with `dvc commit`.

    python tools/fanout.py 'train_expert@*'                          # a local Ray instance on this machine
    python tools/fanout.py 'train_expert@*' --address auto --gpus 1  # an existing cluster, one GPU per stage

DVC stays the record and Ray is only the executor: the stages matching the patterns that
`dvc status` reports out of date are run, each as one Ray task running the stage's own command
in the repository root; each finished stage is recorded with `dvc commit`, so that the cache and
`dvc.lock` are what a serial `dvc repro` would leave, and a second call runs nothing. Their
upstream stages (e.g. `retarget@*` for the experts) are brought up to date first, serially, with
`dvc repro`. A task whose worker or node is lost is retried (`--retries`); the stage resumes from
its own checkpoint (its checkpoints are `persist` outputs). A stage that fails (non-zero exit) is
not retried: the others finish and are committed, and the call exits 1 naming it.

Files move between nodes through a shared filesystem: every node must see the repository at the
same path (README, "Several machines").
"""

from __future__ import annotations

import argparse
import ctypes
import fnmatch
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import networkx as nx
import ray
from dvc.exceptions import DvcException
from dvc.repo import Repo

_PR_SET_PDEATHSIG = 1


def _die_with_parent() -> None:
    """In the stage's process: be killed when the Ray worker that started it dies, so that a lost
    worker's stage does not run on beside its retry."""
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)


@ray.remote
def run_stage(address: str, cmd: str, root: str, python_dir: str) -> int:
    """One stage's command in the repository root; its output is printed line by line (Ray streams a
    task's stdout to the driver). Returns the exit code."""
    env = os.environ | {"PATH": f"{python_dir}{os.pathsep}{os.environ.get('PATH', '')}", "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen(
        cmd, shell=True, cwd=root, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
        preexec_fn=_die_with_parent,
    )  # fmt: skip
    for line in proc.stdout:
        print(f"[{address}] {line}", end="", flush=True)
    return proc.wait()


def selected_stages(repo: Repo, patterns: list[str]) -> list:
    """Stages whose address (`train_expert@walk`) or name matches one of the shell patterns."""
    stages = [s for s in repo.index.stages if any(fnmatch.fnmatchcase(s.addressing, p) for p in patterns)]
    if not stages:
        sys.exit(f"error: no stage of dvc.yaml matches {patterns}")
    return stages


def out_of_date(repo: Repo, stages: list) -> list:
    return [s for s in stages if repo.status(targets=[s.addressing])]


def upstream(repo: Repo, stages: list) -> list[str]:
    """Addresses of the stages the given ones depend on, outside the given set (DVC's graph points
    from a stage to the stages it depends on)."""
    chosen = {s.addressing for s in stages}
    graph = repo.index.graph
    return sorted({d.addressing for s in stages for d in nx.descendants(graph, s)} - chosen)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("patterns", nargs="+", help="stage addresses or shell patterns, e.g. 'train_expert@*'")
    ap.add_argument("--address", default=None, help="Ray cluster address (default: start a local instance)")
    ap.add_argument("--gpus", type=float, default=0.0, help="GPUs per stage")
    ap.add_argument("--cpus", type=float, default=1.0, help="CPUs per stage")
    ap.add_argument("--retries", type=int, default=3, help="reruns of a stage whose worker or node is lost")
    args = ap.parse_args()
    root = Path.cwd()
    repo = Repo(str(root))
    stages = selected_stages(repo, args.patterns)
    for address in upstream(repo, stages):
        if repo.status(targets=[address]):
            print(f"fanout: bringing {address} up to date first (dvc repro)", flush=True)
            repo.reproduce(address)
    todo = out_of_date(repo, stages)
    if not todo:
        print(f"fanout: the {len(stages)} stages matching {args.patterns} are up to date; nothing to run")
        return
    print(f"fanout: {len(todo)} of {len(stages)} stages out of date: {', '.join(s.addressing for s in todo)}", flush=True)
    ray.init(address=args.address, include_dashboard=False)
    python_dir = str(Path(sys.executable).parent)
    task = run_stage.options(num_gpus=args.gpus, num_cpus=args.cpus, max_retries=args.retries)
    pending = {task.remote(s.addressing, s.cmd, str(root), python_dir): s for s in todo}
    failed = []
    t0 = time.time()
    while pending:
        done, _ = ray.wait(list(pending), num_returns=1)
        stage = pending.pop(done[0])
        try:
            rc = ray.get(done[0])
        except ray.exceptions.RayError as err:  # retries exhausted: the worker or node kept dying
            print(f"fanout: {stage.addressing} lost: {err}", file=sys.stderr, flush=True)
            failed.append(stage.addressing)
            continue
        if rc != 0:
            print(f"fanout: {stage.addressing} failed (exit {rc}); not committed", file=sys.stderr, flush=True)
            failed.append(stage.addressing)
            continue
        try:
            repo.commit(stage.addressing, force=True)
        except DvcException as err:  # e.g. the command exited 0 without writing an output
            print(f"fanout: {stage.addressing} ran but could not be committed: {err}", file=sys.stderr, flush=True)
            failed.append(stage.addressing)
            continue
        print(f"fanout: {stage.addressing} done and committed ({time.time() - t0:.0f} s)", flush=True)
    ray.shutdown()
    if failed:
        sys.exit(f"error: {len(failed)} stages failed: {', '.join(failed)}")


if __name__ == "__main__":
    main()
