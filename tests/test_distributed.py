"""Distillation in several processes (gloo on the CPU): the same update as one process, each
process's own part of a round, resumption."""

from __future__ import annotations

import shutil

import numpy as np
import pyarrow.parquet as pq
import pytest
import torch

from omx_lib.errors import InputError
from omx_lib.motion.bvh import human_from_clip
from omx_lib.motion.retarget import RetargetConfig, retarget_human
from omx_lib.motion.synthetic import generate
from omx_lib.policy.flow import FlowPolicy, FlowPolicyConfig
from omx_lib.policy.mlp import MlpPolicy, MlpPolicyConfig
from omx_lib.sim.config import EnvConfig
from omx_lib.sim.env import TrackingEnv
from omx_lib.sim.obs_layout import ACTOR_DIM, HISTORY_STEPS
from omx_lib.train.dagger import DaggerConfig, DistillResult, ExpertPanel, distill, train_on_rounds
from omx_lib.train.dagger_data import Rows, partition_path, write_round
from omx_lib.train.distributed import Ranks, launch
from pipeline.distill import distill_config

# 8 full batches and one of 3 rows, which two processes share 2 : 1.
ROWS, BATCH = 8 * 256 + 3, 256


def _rows(n: int) -> Rows:
    rng = np.random.default_rng(0)
    step = (np.arange(n) % 50).astype(np.int32)
    return Rows(
        actor=rng.standard_normal((n, ACTOR_DIM), dtype=np.float32),
        expert_action=rng.standard_normal((n, 29), dtype=np.float32),
        student_action=np.zeros((n, 29), np.float32),
        expert_acted=np.zeros(n, bool),
        episode=(np.arange(n) // 50).astype(np.int64),
        step=step,
        clip=np.zeros(n, np.int32),
        frame=step.copy(),
        terminated=np.zeros(n, bool),
        time_out=step == 49,
    )


def _student() -> MlpPolicy:
    torch.manual_seed(0)
    return MlpPolicy(MlpPolicyConfig(hidden=(64, 64)))


def _train(ranks: Ranks, root, cfg: DaggerConfig) -> tuple[dict, float, float]:
    torch.set_num_threads(1)
    student = _student()
    loss = train_on_rounds(student, torch.optim.Adam(student.parameters(), lr=1e-3), root, [0], cfg, seed=0, ranks=ranks)
    flat = torch.cat([p.detach().reshape(-1) for p in student.parameters()])
    rank0 = flat.clone()
    torch.distributed.broadcast(rank0, src=0)
    return student.state_dict(), loss, float((flat - rank0).abs().max())


def test_two_processes_make_the_one_process_update(tmp_path):
    rows = _rows(ROWS)
    write_round(tmp_path, 0, ["walk", "squat"], rows.episode % 2, rows)
    cfg = DaggerConfig(epochs=2, batch_size=BATCH)
    one = _student()
    torch.set_num_threads(1)
    one_loss = train_on_rounds(one, torch.optim.Adam(one.parameters(), lr=1e-3), tmp_path, [0], cfg, seed=0)
    two_state, two_loss, ranks_apart = launch(_train, 2, "cpu", tmp_path, cfg)
    assert ranks_apart == 0.0  # both processes stepped alike
    moved = max(float((v - _student().state_dict()[k]).abs().max()) for k, v in one.state_dict().items())
    apart = max(float((v - one.state_dict()[k]).abs().max()) for k, v in two_state.items())
    # Rounding, which Adam's normalization amplifies, leaves ~3e-4 of the movement here; the 3-row
    # batch's shares left unweighted left 0.4 of it, gradients not averaged 1.3.
    assert moved > 1e-2 and apart < 0.01 * moved, (moved, apart)
    assert two_loss == pytest.approx(one_loss, rel=1e-5)


@pytest.fixture(scope="module")
def squat():
    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    return motion


def _distill(ranks: Ranks, motion, root, rounds: int) -> DistillResult:
    torch.set_num_threads(1)
    torch.manual_seed(0)
    expert = torch.nn.Sequential(torch.nn.Linear(ACTOR_DIM, 29), torch.nn.Tanh())
    env = TrackingEnv(EnvConfig(num_envs=2, history_steps=HISTORY_STEPS, seed=ranks.rank), [motion])
    cfg = DaggerConfig(rounds=rounds, steps_per_round=20, epochs=1, batch_size=32)
    experts = ExpertPanel([expert])
    data, checkpoint = root / "data", root / "ck.pt"
    return distill(env, _student(), experts, ["squat"], cfg, data, checkpoint, "fp", "test", ranks, root / "timing.json")


def test_distillation_in_two_processes_writes_a_part_each_and_resumes(squat, tmp_path, capfd):
    curve = launch(_distill, 2, "cpu", squat, tmp_path, 2).curve
    assert [row["rows"] for row in curve] == [2 * 2 * 20] * 2  # both processes' worlds counted
    episodes = []
    for part in (0, 1):
        table = pq.read_table(partition_path(tmp_path / "data", 1, "squat", part))
        assert table.num_rows == 2 * 20
        episodes.append(set(table.column("episode").to_pylist()))
    assert not episodes[0] & episodes[1]  # episode ids are unique over the round
    first_round = partition_path(tmp_path / "data", 0, "squat", 1).read_bytes()
    resumed = launch(_distill, 2, "cpu", squat, tmp_path, 3)
    assert "resuming after round 2" in capfd.readouterr().out
    assert len(resumed.curve) == 3 and partition_path(tmp_path / "data", 0, "squat", 1).read_bytes() == first_round
    assert resumed.timing["round"] == [1, 2, 3]  # the earlier call's rounds are kept beside the checkpoint


def test_worlds_that_do_not_split_evenly_are_refused():
    with pytest.raises(InputError, match="num_envs 5 is not a multiple of processes 2"):
        distill_config({"num_envs": 5, "processes": 2})


def test_an_unknown_matmul_precision_is_refused():
    with pytest.raises(InputError, match=r"params.yaml.*matmul_precision 'fast' is not one of"):
        distill_config({"matmul_precision": "fast"})


def _flow_distill(motion, root, rounds: int, keep_rounds: int = 1) -> tuple[DistillResult, bytes]:
    torch.set_num_threads(1)
    torch.manual_seed(0)  # as the stage does once per process, before building the student
    expert = torch.nn.Sequential(torch.nn.Linear(ACTOR_DIM, 29), torch.nn.Tanh())
    student = FlowPolicy(FlowPolicyConfig(token_mlp=(16, 16), embed_dim=32, head_mlp=(32,), transformer_heads=2))
    env = TrackingEnv(EnvConfig(num_envs=2, history_steps=HISTORY_STEPS), [motion])
    cfg = DaggerConfig(rounds=rounds, steps_per_round=20, epochs=1, batch_size=32, keep_rounds=keep_rounds)
    result = distill(env, student, ExpertPanel([expert]), ["squat"], cfg, root / "data", root / "ck.pt", "fp", "test")
    return result, (root / "ck.pt").read_bytes()


def test_a_resumed_distillation_is_the_uninterrupted_one(squat, tmp_path):
    """Stopped after round 2 and resumed in a new env and student (a new process's), the rounds after it
    are those of a run that was never stopped: the flow's sampling noise, the env's random draws and
    its adaptive-sampling counts carry over through the checkpoint."""
    straight, straight_ck = _flow_distill(squat, tmp_path / "straight", 3)
    _flow_distill(squat, tmp_path / "resumed", 2)
    resumed, resumed_ck = _flow_distill(squat, tmp_path / "resumed", 3)
    assert repr(resumed.curve) == repr(straight.curve)  # repr: a round without ended episodes has a NaN mean length
    assert resumed_ck == straight_ck
    for r in range(3):
        paths = [partition_path(tmp_path / run / "data", r, "squat", 0) for run in ("straight", "resumed")]
        assert paths[0].read_bytes() == paths[1].read_bytes(), f"round {r} differs"


def test_a_resume_without_the_kept_rounds_rows_says_it_trains_on_fewer(squat, tmp_path, capfd):
    """keep_rounds=2 trains round 3 on rounds 2 and 3; resumed where round 2's rows are gone (a fresh
    machine), the run says so rather than silently differing from an uninterrupted one."""
    _flow_distill(squat, tmp_path, 2, keep_rounds=2)
    capfd.readouterr()
    _flow_distill(squat, tmp_path, 2, keep_rounds=2)  # resumed with every kept row there: no warning
    assert "warning" not in capfd.readouterr().err
    shutil.rmtree(partition_path(tmp_path / "data", 1, "squat", 0).parent.parent)
    _flow_distill(squat, tmp_path, 3, keep_rounds=2)
    err = capfd.readouterr().err
    assert "rows of rounds [2]" in err and "keep_rounds=2" in err
