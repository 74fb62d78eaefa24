"""DAgger distillation of per-motion experts into one student (paper Alg. 1).

Each round: roll out the current student over the motion library in the env (moderate
randomization), label every visited state with its motion's expert, write the round as Parquet,
then train the student on the last `keep_rounds` rounds (1 = Alg. 1's buffer reset). In early
rounds the expert may act instead of the student with probability beta (a beta mixture).

With several processes (`omx_lib.train.distributed`) each rolls out its own worlds and writes its
own part of the round, and all train together on every part.
"""

from __future__ import annotations

import json
import shutil
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np
import torch
from torch import nn

from omx_lib.motion.clips import CLIP_LENGTH_S
from omx_lib.sim.env import TrackingEnv
from omx_lib.sim.obs_layout import student_inputs
from omx_lib.train.dagger_data import Rows, iter_batches, prefetch, round_files
from omx_lib.train.distributed import SINGLE, Ranks, rank_seed


@dataclass(frozen=True)
class DaggerConfig:
    rounds: int = 10
    steps_per_round: int = 250  # control steps per world per round
    keep_rounds: int = 1  # train on the last K rounds; 1 = Alg. 1 (the buffer is reset each round)
    beta_start: float = 0.0  # probability that the expert acts in round 0 ...
    beta_decay: float = 0.5  # ... times decay**round afterwards
    epochs: int = 2  # passes over the kept rounds after each round
    batch_size: int = 1024
    learning_rate: float = 3e-4
    seed: int = 0

    def beta(self, round_index: int) -> float:
        return self.beta_start * self.beta_decay**round_index


class Student(Protocol):
    def act(self, proprio: torch.Tensor, command: torch.Tensor, history: torch.Tensor) -> torch.Tensor: ...

    def loss(
        self, proprio: torch.Tensor, command: torch.Tensor, history: torch.Tensor, expert_action: torch.Tensor
    ) -> torch.Tensor: ...


class ExpertPanel:
    """One expert per motion of the env's library; labels each world with its own motion's expert."""

    def __init__(self, experts: list[nn.Module]) -> None:
        self.experts = experts

    @torch.no_grad()
    def __call__(self, actor_obs: torch.Tensor, motion_id: torch.Tensor) -> torch.Tensor:
        out = torch.zeros(actor_obs.shape[0], 29, device=actor_obs.device)
        for m, expert in enumerate(self.experts):
            mask = motion_id == m
            if mask.any():
                out[mask] = expert(actor_obs[mask])
        return out


def collect_round(
    env: TrackingEnv, student: Student, experts: ExpertPanel, steps: int, beta: float, seed: int, ranks: Ranks = SINGLE
) -> tuple[Rows, np.ndarray]:
    """Roll out `steps` control steps in every world from a full reset; rows in world-major order
    (each world's episodes one after another, so every episode's rows are contiguous and start at
    step 0). Returns the rows and each row's motion index. Episode ids are unique over the
    processes' worlds (each process has as many)."""
    gen = torch.Generator(device=env.device).manual_seed(seed)
    obs = env.reset()
    n = env.num_envs
    n_total = n * ranks.world_size
    clip_frames = round(CLIP_LENGTH_S * 50)
    episode = torch.arange(n, device=env.device) + ranks.rank * n
    log: dict[str, list[torch.Tensor]] = {
        k: []
        for k in (
            "actor",
            "expert_action",
            "student_action",
            "expert_acted",
            "episode",
            "step",
            "frame",
            "motion",
            "terminated",
            "time_out",
        )
    }
    with torch.no_grad():
        for _ in range(steps):
            student_action = student.act(*student_inputs(obs))
            expert_action = experts(obs["actor"], env.motion_id)
            expert_acted = torch.rand(n, generator=gen, device=env.device) < beta
            local_frame = env.frame - env.lib.start[env.motion_id]
            for k, v in (
                ("actor", obs["actor"]), ("expert_action", expert_action), ("student_action", student_action),
                ("expert_acted", expert_acted), ("episode", episode), ("step", env.episode_length_buf.clone()),
                ("frame", local_frame), ("motion", env.motion_id.clone()),
            ):  # fmt: skip
                log[k].append(v)
            obs, _, terminated, time_out, _ = env.step(torch.where(expert_acted[:, None], expert_action, student_action))
            log["terminated"].append(terminated)
            log["time_out"].append(time_out)
            episode = torch.where(terminated | time_out, episode + n_total, episode)

    def world_major(key: str, dtype) -> np.ndarray:
        x = torch.stack(log[key]).cpu().numpy()  # (T, N, ...)
        return np.ascontiguousarray(np.swapaxes(x, 0, 1)).reshape(n * steps, *x.shape[2:]).astype(dtype)

    frame = world_major("frame", np.int32)
    rows = Rows(
        actor=world_major("actor", np.float32),
        expert_action=world_major("expert_action", np.float32),
        student_action=world_major("student_action", np.float32),
        expert_acted=world_major("expert_acted", bool),
        episode=world_major("episode", np.int64),
        step=world_major("step", np.int32),
        clip=(frame // clip_frames).astype(np.int32),
        frame=frame,
        terminated=world_major("terminated", bool),
        time_out=world_major("time_out", bool),
    )
    return rows, world_major("motion", np.int64)


def train_on_rounds(
    student: nn.Module,
    optimizer: torch.optim.Optimizer,
    root: Path,
    rounds: list[int],
    cfg: DaggerConfig,
    seed: int,
    ranks: Ranks = SINGLE,
) -> float:
    """`cfg.epochs` passes over the given rounds' Parquet files; returns the mean loss of the last
    pass. With several processes each streams every file and trains on its share of each batch,
    its loss weighted by that share, so the averaged gradient is the whole batch's."""
    files = round_files(root, rounds)
    device = next(student.parameters()).device
    student.train()
    mean = float("nan")
    for epoch in range(cfg.epochs):
        total, count = 0.0, 0
        batches = iter_batches(files, cfg.batch_size, seed=seed * 1000 + epoch)
        for b in prefetch(batches) if device.type == "cuda" else batches:
            rows = b.proprio.shape[0]
            if rows < ranks.world_size:  # a last batch too small to give every process a row
                continue
            share = ranks.batch_share(rows)
            batch = (b.proprio, b.command, b.history, b.expert_action)
            proprio, command, history, expert_action = (x[share].to(device, non_blocking=True) for x in batch)
            loss = student.loss(proprio, command, history, expert_action)
            if not torch.isfinite(loss):
                raise FloatingPointError(f"distillation loss is {loss.item()} in epoch {epoch}; stopping")
            optimizer.zero_grad()
            (loss * (proprio.shape[0] * ranks.world_size / rows)).backward()  # one process: exactly 1.0
            ranks.average_gradients(student)
            nn.utils.clip_grad_norm_(student.parameters(), 1.0)
            optimizer.step()
            total += loss.item() * proprio.shape[0]
            count += proprio.shape[0]
        total, count = ranks.sum([total, count])
        mean = total / max(count, 1)
    student.eval()
    return mean


def round_summary(rows: Rows, ranks: Ranks = SINGLE) -> dict[str, float]:
    """Episode statistics of a round's rollout (all processes') and the student-expert action gap."""
    ended = rows.terminated | rows.time_out
    gap = (rows.student_action - rows.expert_action).astype(np.float64)
    sums = [rows.step.shape[0], ended.sum(), rows.terminated.sum(), rows.step[ended].sum(), (gap**2).sum(), gap.size]
    n_rows, n_ended, n_terminated, ended_steps, gap_sq, gap_size = ranks.sum([float(v) for v in sums])
    return {
        "rows": int(n_rows),
        "episodes_ended": int(n_ended),
        "terminations": int(n_terminated),
        "mean_episode_steps": ended_steps / n_ended + 1 if n_ended else float("nan"),
        "student_expert_rmse": float(np.sqrt(gap_sq / max(gap_size, 1))),
    }


@dataclass
class DistillResult:
    curve: list[dict]  # one row per round, no wall-clock fields
    timing: dict  # collect_s and train_s per round, over every call (machine-dependent, kept apart)


def _random_state(env: TrackingEnv) -> dict:
    """The random streams the next rounds draw from: torch's default generators (the flow's sampling
    and training noise) and the env's own, so that a resumed run continues the uninterrupted one."""
    state = {"torch": torch.get_rng_state(), "env": env.sampling_state()}
    if env.device.type == "cuda":
        state["cuda"] = torch.cuda.get_rng_state(env.device)
    return state


def _load_random_state(env: TrackingEnv, state: dict) -> None:
    # The checkpoint is loaded onto the env's device; generator states must be CPU byte tensors.
    torch.set_rng_state(state["torch"].cpu())
    env.load_sampling_state(state["env"])
    if "cuda" in state:
        torch.cuda.set_rng_state(state["cuda"].cpu(), env.device)


def distill(
    env: TrackingEnv,
    student: nn.Module,
    experts: ExpertPanel,
    motions: list[str],
    cfg: DaggerConfig,
    data_dir: Path,
    checkpoint: Path,
    fingerprint: str,
    log_name: str,
    ranks: Ranks = SINGLE,
    timing_file: Path | None = None,
) -> DistillResult:
    """Alg. 1 for `cfg.rounds` rounds: collect a round with the student acting (the expert with
    probability beta), write it to `data_dir` as Parquet, train on the last `keep_rounds` rounds,
    checkpoint. A checkpoint whose `fingerprint` matches resumes after its last round, its random streams restored; rounds of
    another configuration, or one interrupted before its checkpoint, are deleted first. With
    several processes, rank 0 deletes, checkpoints and logs, and each process writes its own part.
    With `timing_file`, the rounds' wall-clock times are kept there (extended on resume) rather than
    in the checkpoint, whose bytes must not depend on the machine's speed."""
    from omx_lib.io import read_torch, write_json, write_torch
    from omx_lib.train.dagger_data import write_round

    optimizer = torch.optim.Adam(student.parameters(), lr=cfg.learning_rate)
    curve: list[dict] = []
    timing: dict = {"round": [], "collect_s": [], "train_s": []}
    start_round = 0
    if checkpoint.exists():
        state = read_torch(checkpoint, next(student.parameters()).device)
        if state["fingerprint"] == fingerprint and "random" in state:  # one without its random state: start over
            student.load_state_dict(state["student"])
            optimizer.load_state_dict(state["optimizer"])
            _load_random_state(env, state["random"])
            start_round = state["rounds_done"]
            # The keys as the same (interned) strings that new rows use, so that the pickled checkpoint
            # is the bytes of an uninterrupted run's (pickle refers back to a string it has seen).
            curve = [{sys.intern(k): v for k, v in row.items()} for row in state["curve"]]
            kept = json.loads(timing_file.read_text()) if timing_file and timing_file.exists() else {}
            if kept.get("round") == list(range(1, start_round + 1)):
                timing = kept
            if ranks.main:
                print(f"{log_name}: resuming after round {start_round}")
    ranks.broadcast_parameters(student)
    if ranks.main:
        if start_round == 0 and data_dir.exists():
            shutil.rmtree(data_dir)
        for stale in data_dir.glob("round=*") if data_dir.exists() else []:
            if int(stale.name.split("=")[1]) >= start_round:
                shutil.rmtree(stale)
    ranks.barrier()
    gone = [r for r in range(max(0, start_round + 1 - cfg.keep_rounds), start_round) if not round_files(data_dir, [r])]
    if gone and ranks.main:  # e.g. resumed on a fresh machine, which the rounds' rows did not travel to
        print(f"{log_name}: warning: the rows of rounds {[r + 1 for r in gone]}, which keep_rounds={cfg.keep_rounds} trains on "
              f"again, are not in {data_dir}: the next rounds train on fewer rows than an uninterrupted run", file=sys.stderr)
    student.eval()
    for r in range(start_round, cfg.rounds):
        t0 = time.time()
        seed = rank_seed(cfg.seed * 10_000 + r, ranks.rank)
        rows, motion_of_row = collect_round(env, student, experts, cfg.steps_per_round, cfg.beta(r), seed, ranks)
        write_round(data_dir, r, motions, motion_of_row, rows, part=ranks.rank)
        ranks.barrier()  # every part is on disk before anyone trains on the round
        t_collect = time.time() - t0
        kept = list(range(max(0, r + 1 - cfg.keep_rounds), r + 1))
        loss = train_on_rounds(student, optimizer, data_dir, kept, cfg, seed=r, ranks=ranks)
        row = {"round": r + 1, "beta": cfg.beta(r), **round_summary(rows, ranks), "loss": loss}
        curve.append(row)
        timing["round"].append(r + 1)
        timing["collect_s"].append(round(t_collect, 1))
        timing["train_s"].append(round(time.time() - t0 - t_collect, 1))
        if not ranks.main:
            continue
        print(
            f"{log_name} round {r + 1:3d}  loss {loss:.4f}  student-expert rmse {row['student_expert_rmse']:.3f}  "
            f"episode {row['mean_episode_steps']:.0f} steps  ({t_collect:.0f} s + {timing['train_s'][-1]:.0f} s)",
            flush=True,
        )
        state = {"fingerprint": fingerprint, "rounds_done": r + 1, "curve": curve}
        state |= {"student": student.state_dict(), "optimizer": optimizer.state_dict(), "random": _random_state(env)}
        write_torch(checkpoint, state)
        if timing_file:
            write_json(timing_file, timing)
    return DistillResult(curve, timing)
