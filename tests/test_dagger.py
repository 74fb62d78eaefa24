"""DAgger data: Parquet round trip, history rebuilt from rows, expert labels, the loop's mixture."""

from __future__ import annotations

import threading

import numpy as np
import pyarrow.parquet as pq
import pytest
import torch

from omx_lib.motion.bvh import human_from_clip
from omx_lib.motion.retarget import RetargetConfig, retarget_human
from omx_lib.motion.synthetic import generate
from omx_lib.policy.export import export_actor_onnx
from omx_lib.policy.loaders import load_expert
from omx_lib.policy.mlp import MlpPolicy, MlpPolicyConfig
from omx_lib.sim.config import EnvConfig
from omx_lib.sim.env import TrackingEnv
from omx_lib.sim.obs_layout import HISTORY_STEPS, PROPRIO_COLUMNS, proprio
from omx_lib.train import dagger_data
from omx_lib.train.dagger import DaggerConfig, ExpertPanel, collect_round
from omx_lib.train.dagger_data import (
    SCHEMA_VERSION,
    Rows,
    history_index,
    iter_batches,
    partition_path,
    prefetch,
    read_partition,
    round_files,
    write_round,
)
from omx_lib.train.ppo import PpoConfig, make_runner, save_checkpoint


def _random_rows(n: int, seed: int) -> Rows:
    rng = np.random.default_rng(seed)
    step = np.concatenate([np.arange(k) for k in rng.integers(1, 40, size=n)])[:n].astype(np.int32)
    return Rows(
        actor=rng.standard_normal((n, 160), dtype=np.float32),
        expert_action=rng.standard_normal((n, 29), dtype=np.float32),
        student_action=rng.standard_normal((n, 29), dtype=np.float32),
        expert_acted=rng.random(n) < 0.3,
        episode=np.cumsum(step == 0).astype(np.int64),
        step=step,
        clip=(step // 7).astype(np.int32),
        frame=step + 3,
        terminated=rng.random(n) < 0.1,
        time_out=rng.random(n) < 0.05,
    )


def test_parquet_round_trip_and_one_partition_returns_exactly_its_rows(tmp_path, monkeypatch):
    # Row groups of 700 rows: the squat file's ~1500 rows are gathered and written in three parts.
    monkeypatch.setattr(dagger_data, "ROW_GROUP_ROWS", 700)
    rows = _random_rows(3000, 0)
    motion = np.random.default_rng(1).integers(0, 2, size=3000)
    write_round(tmp_path, 4, ["walk", "squat"], motion, rows)
    assert pq.ParquetFile(partition_path(tmp_path, 4, "squat")).num_row_groups == 3
    back = read_partition(partition_path(tmp_path, 4, "squat"))
    expected = rows.take(np.flatnonzero(motion == 1))
    for name, column in vars(expected).items():
        assert np.array_equal(getattr(back, name), column), name
        assert getattr(back, name).dtype == column.dtype
    meta = pq.read_schema(partition_path(tmp_path, 4, "walk")).metadata
    assert meta[b"omx.schema_version"] == str(SCHEMA_VERSION).encode()
    assert pq.read_schema(partition_path(tmp_path, 4, "walk")).field("actor").type.byte_width == 160 * 4


def test_schema_version_mismatch_is_refused(tmp_path):
    rows = _random_rows(10, 0)
    write_round(tmp_path, 0, ["walk"], np.zeros(10, int), rows)
    path = partition_path(tmp_path, 0, "walk")
    table = pq.read_table(path)
    pq.write_table(table.replace_schema_metadata({b"omx.schema_version": b"0"}), path)
    with pytest.raises(ValueError, match="schema version 0"):
        read_partition(path)


def test_streamed_batches_hold_every_row_once_with_its_history(tmp_path):
    rows = _random_rows(5000, 2)
    write_round(tmp_path, 0, ["walk"], np.zeros(5000, int), rows)
    p = rows.actor[:, PROPRIO_COLUMNS]
    expected_history = p[history_index(rows.step, 0)]
    # Small record batches force histories to be rebuilt across batch boundaries.
    batches = list(iter_batches(round_files(tmp_path, [0]), batch_size=256, shuffle_rows=1000, read_rows=700))
    proprio_seen = torch.cat([b.proprio for b in batches]).numpy()
    history_seen = torch.cat([b.history for b in batches]).numpy()
    assert proprio_seen.shape[0] == 5000
    order = np.lexsort(proprio_seen.T[::-1])
    ref_order = np.lexsort(p.T[::-1])
    assert np.array_equal(proprio_seen[order], p[ref_order])
    assert np.array_equal(history_seen[order], expected_history[ref_order])


def test_prefetched_batches_are_the_streams_own_in_its_order(tmp_path):
    write_round(tmp_path, 0, ["walk"], np.zeros(3000, int), _random_rows(3000, 3))
    stream = dict(batch_size=128, shuffle_rows=500, read_rows=400, seed=7)
    direct = list(iter_batches(round_files(tmp_path, [0]), **stream))
    ahead = list(prefetch(iter_batches(round_files(tmp_path, [0]), **stream), depth=3, pin_memory=False))
    assert len(ahead) == len(direct) > 20
    for a, b in zip(ahead, direct, strict=True):
        for name in ("proprio", "command", "history", "expert_action"):
            assert torch.equal(getattr(a, name), getattr(b, name)), name


def test_prefetch_reraises_the_streams_error_and_stops_when_left(tmp_path):
    def failing():
        yield from iter_batches(round_files(tmp_path, [0]), batch_size=64)
        raise OSError("disk gone")

    write_round(tmp_path, 0, ["walk"], np.zeros(300, int), _random_rows(300, 4))
    with pytest.raises(OSError, match="disk gone"):
        list(prefetch(failing(), pin_memory=False))
    produced = []

    def endless():
        while True:
            produced.append(1)
            yield next(iter_batches(round_files(tmp_path, [0]), batch_size=64))

    ahead = prefetch(endless(), depth=2, pin_memory=False)
    next(ahead)
    ahead.close()  # the consumer leaves (an exception in the training step): the thread must end
    count = len(produced)
    assert not any(t.name == "dagger-prefetch" for t in threading.enumerate())
    assert len(produced) == count <= 4


def test_history_index_uses_the_episode_only():
    p = np.arange(6, dtype=np.float32)[:, None]  # row i has proprio i
    step = np.array([0, 1, 2, 0, 1, 2], np.int32)  # two episodes of three rows
    h = p[history_index(step, 0)][..., 0]
    assert h.shape == (6, HISTORY_STEPS)
    assert np.all(h[0] == 0) and np.all(h[3] == 3)  # at step 0: the first row stands in
    assert list(h[2, -2:]) == [0, 1] and np.all(h[2, :-2] == 0)
    assert list(h[5, -2:]) == [3, 4] and np.all(h[5, :-2] == 3)  # nothing of the previous episode


@pytest.fixture(scope="module")
def squat():
    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    return motion


class _RecordingStudent(MlpPolicy):
    """An MLP student that records the histories it was given."""

    def __init__(self) -> None:
        super().__init__(MlpPolicyConfig())
        self.histories: list[torch.Tensor] = []

    def act(self, proprio, command, history):
        self.histories.append(history.clone())
        return 0.1 * torch.tanh(super().act(proprio, command, history))


def test_collected_round_stores_expert_labels_and_the_env_history(squat, tmp_path):
    import onnxruntime as ort

    cfg = EnvConfig(num_envs=4, history_steps=HISTORY_STEPS, action_prior=True, seed=3)
    # An expert after one PPO update (its observation normalizer has moved off the identity).
    expert_env = TrackingEnv(EnvConfig(num_envs=8, action_prior=True), [squat])
    runner, _ = make_runner(expert_env, PpoConfig(num_steps_per_env=8))
    runner.learn(1)
    save_checkpoint(runner, tmp_path / "checkpoint.pt", {})
    export_actor_onnx(runner, tmp_path / "expert.onnx")
    expert = load_expert(tmp_path)

    torch.manual_seed(0)
    student = _RecordingStudent()
    steps = 40
    rows, motion = collect_round(TrackingEnv(cfg, [squat]), student, ExpertPanel([expert]), steps, beta=0.5, seed=0)
    write_round(tmp_path / "dagger", 0, ["squat"], motion, rows)
    stored = read_partition(partition_path(tmp_path / "dagger", 0, "squat"))
    assert stored.step.shape[0] == 4 * steps

    # The labels are the exported expert's outputs on the stored observations.
    sess = ort.InferenceSession(str(tmp_path / "expert.onnx"))
    for i in range(0, 4 * steps, 17):
        onnx_action = sess.run(None, {"obs": stored.actor[i : i + 1]})[0][0]
        assert np.allclose(stored.expert_action[i], onnx_action, atol=1e-4)
    # Both actions were recorded and the mixture executed the expert's about half the time.
    assert 0.3 < stored.expert_acted.mean() < 0.7
    assert not np.allclose(stored.student_action, stored.expert_action)
    # The history the env gave the student equals the one rebuilt from the stored rows.
    env_history = torch.stack(student.histories).transpose(0, 1).reshape(4 * steps, HISTORY_STEPS, -1).numpy()
    rebuilt = proprio(torch.from_numpy(stored.actor)).numpy()[history_index(stored.step, 0)]
    assert np.allclose(env_history, rebuilt, atol=1e-6)
    assert (stored.step == 0).sum() > 4  # episodes ended and restarted inside the round
    assert np.all(np.diff(stored.step)[np.diff(stored.episode) == 0] == 1)


def test_beta_schedule():
    cfg = DaggerConfig(beta_start=0.8, beta_decay=0.5)
    assert [cfg.beta(r) for r in range(3)] == [0.8, 0.4, 0.2]
    assert DaggerConfig().beta(0) == 0.0


def test_a_file_whose_episode_lacks_its_start_is_refused_not_given_wrapped_histories(tmp_path):
    """A history reaches back to the episode's step 0 in the same file; before the binary schema a
    file cut mid-episode silently gave that episode histories from the end of the file."""
    rows = _random_rows(300, 3)
    write_round(tmp_path, 0, ["walk"], np.zeros(298, int), rows.take(np.arange(2, 300)))
    first = rows.step[2]
    assert first > 0  # the cut falls inside an episode
    with pytest.raises(ValueError, match=r"motion=walk.*do not start at step 0"):
        list(iter_batches(round_files(tmp_path, [0]), batch_size=64))
