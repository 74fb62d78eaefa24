"""Same seed, same bytes: stages rerun in separate processes, one beside a CPU-burning process, with
another PYTHONHASHSEED and at a git commit, write identical checkpoints, curves, metrics and ONNX files,
whose metadata names the code that made them."""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

from omx_lib.deploy import onnx_metadata
from omx_lib.motion.bvh import human_from_clip
from omx_lib.motion.retarget import RetargetConfig, retarget_human
from omx_lib.motion.synthetic import generate
from tests.conftest import REPO
from tests.test_pipeline import _env, _run, workdir  # noqa: F401  (fixture)

sys.path.insert(0, str(REPO / "tools"))
import stage_deps

COMPARED = {
    "models/experts/squat": ("checkpoint.pt", "policy.onnx", "curve.csv", "metrics.json", "config.json"),
    "models/mlp_unified": ("checkpoint.pt", "policy.onnx", "curve.csv", "metrics.json"),
}


def _stage(work: Path, tmp: Path, hash_seed: str, *args: str) -> None:
    env = _env(tmp) | {"PYTHONHASHSEED": hash_seed}
    proc = subprocess.run([sys.executable, "-m", *args], cwd=work, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]


def test_expert_dagger_round_and_evaluation_are_bit_identical_across_processes(workdir, tmp_path):  # noqa: F811
    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    motion.save(workdir / "data" / "retargeted" / "squat.npz")
    params = yaml.safe_load((workdir / "params.yaml").read_text())
    params["expert_motions"] = ["squat"]
    params["expert"] |= {"num_envs": 8, "iterations": 3, "eval_rollouts": 2, "log_every": 1, "source": "train"}
    params["dagger"] |= {"num_envs": 4, "rounds": 1, "steps_per_round": 20, "epochs": 1, "batch_size": 32, "eval_rollouts": 2}
    (workdir / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    copies = [workdir, tmp_path / "second"]
    shutil.copytree(workdir, copies[1])
    # Only the second copy is at a commit: an output recording the commit would differ.
    _run(["git", "add", "-A"], copies[1], tmp_path)
    _run(["git", "commit", "-qm", "a commit"], copies[1], tmp_path)
    for work, hash_seed in zip(copies, ("0", "4242"), strict=True):
        # The second copy runs while another process keeps a core busy.
        burner = subprocess.Popen([sys.executable, "-c", "while True: pass"]) if hash_seed != "0" else None
        try:
            _stage(work, tmp_path, hash_seed, "pipeline.train_expert", "squat")
            _stage(work, tmp_path, hash_seed, "pipeline.distill", "mlp_unified")
        finally:
            if burner:
                burner.kill()
    for folder, names in COMPARED.items():
        for name in names:
            first, second = (c / folder / name for c in copies)
            assert first.read_bytes() == second.read_bytes(), f"{folder}/{name} differs between the two runs"
    for folder, stage in (("models/experts/squat", "pipeline.train_expert"), ("models/mlp_unified", "pipeline.distill")):
        code = onnx_metadata(workdir / folder / "policy.onnx")["code"]
        closure = stage_deps.import_closure(stage, workdir)
        assert set(code["files"]) == {p.relative_to(workdir).as_posix() for p in closure}, f"{folder}: not the stage's imports"
        for rel, file_digest in code["files"].items():
            assert file_digest == hashlib.sha256((workdir / rel).read_bytes()).hexdigest()[:16], rel


def test_a_stage_process_runs_the_avx2_kernels_of_numpy_and_scipys_openblas():
    # OpenBLAS reads OPENBLAS_CORETYPE once, when numpy or scipy first loads it: the pin must come first.
    # On a host whose OpenBLAS would pick its AVX-512 (SkylakeX) kernels, this fails without the pin.
    probe = (
        "import pipeline, ctypes, glob, os, numpy, scipy.linalg\n"
        "for pkg, pattern, name in ((numpy, 'numpy.libs/libscipy_openblas64_*.so', 'scipy_openblas_get_corename64_'),"
        " (scipy, 'scipy.libs/libscipy_openblas-*.so', 'scipy_openblas_get_corename')):\n"
        "    lib = ctypes.CDLL(glob.glob(os.path.join(os.path.dirname(pkg.__file__), '..', pattern))[0])\n"
        "    getattr(lib, name).restype = ctypes.c_char_p\n"
        "    print(getattr(lib, name)().decode())\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_CORETYPE"}
    out = subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True, text=True, check=True).stdout
    assert out.split() == ["Haswell", "Haswell"]
