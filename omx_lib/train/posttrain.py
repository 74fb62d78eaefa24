"""Residual post-training on top of the frozen flow policy (paper Sec. "Actuation-Aware
Post-Training", appendix "Residual policy training").

`ResidualEnv` wraps the tracking env: each step the frozen base policy acts from its own inputs
(its proprioception carries the previous *base* action, as the paper conditions it), the
residual's action is added, and the env steps with the total. The residual's observations:

| group | terms | dim |
|---|---|---|
| actor | proprioception with the previous total action | 90 |
|       | reference torso orientation in the robot torso frame, 6D | 6 |
|       | reference joint positions and velocities | 58 |
|       | base action | 29 |
| critic | the env's privileged critic group, then the base action | 286 + 29 |

Noise: the env's actor-group noise, i.e. the base policy's. The residual actor is an MLP
[1024, 512, 256, 128, 64] whose last layer starts at zero, so training starts from the base policy.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import torch

from omx_lib.io import read_torch, write_json
from omx_lib.policy.flow import FlowPolicy
from omx_lib.sim.env import TrackingEnv
from omx_lib.sim.obs_layout import PROPRIO_DIM, History, command, proprio, term_columns
from omx_lib.train.ppo import PpoConfig, make_runner, save_checkpoint

RESIDUAL_PPO = PpoConfig(hidden_dims=(1024, 512, 256, 128, 64), init_noise_std=0.1)
_LAST_ACTION = term_columns(("last_action",))
_REFERENCE = term_columns(("anchor_ori_b", "ref_joint_pos", "ref_joint_vel"))
RESIDUAL_ACTOR_DIM = PROPRIO_DIM + len(_REFERENCE) + 29  # proprioception, reference, base action


class ResidualEnv:
    """The tracking env driven by base + residual; `step(residual)`, observations for the residual."""

    def __init__(self, env: TrackingEnv, base: FlowPolicy) -> None:
        self.env = env
        self.base = base.eval()
        for p in self.base.parameters():
            p.requires_grad_(False)
        self.cfg = env.cfg
        self.num_envs = env.num_envs
        self.device = env.device
        self.tracked, self.anchor, self.actuator = env.tracked, env.anchor, env.actuator
        self.base_history = History(env.num_envs, env.cfg.history_steps, env.device)
        self.prev_base_action = torch.zeros(env.num_envs, 29, device=env.device)
        self.base_action = torch.zeros_like(self.prev_base_action)
        self.last_step_state = None
        self._last_action_index = torch.tensor(_LAST_ACTION, device=env.device)
        self._reference_index = torch.tensor(_REFERENCE, device=env.device)

    @property
    def episode_length_buf(self) -> torch.Tensor:
        return self.env.episode_length_buf

    def _observe(self, obs: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        """Run the base policy on this state and build the residual's observation groups."""
        actor = obs["actor"]
        fresh = self.env.episode_length_buf == 0
        self.prev_base_action = torch.where(fresh[:, None], 0.0, self.prev_base_action)
        base_proprio = proprio(actor.index_copy(-1, self._last_action_index, self.prev_base_action))
        history = self.base_history.advance(base_proprio, fresh)
        with torch.no_grad():
            self.base_action = self.base.act(base_proprio, command(actor), history)
        reference = actor.index_select(-1, self._reference_index)
        return {
            "actor": torch.cat([proprio(actor), reference, self.base_action], dim=-1),
            "critic": torch.cat([obs["critic"], self.base_action], dim=-1),
        }

    def reset(self) -> dict[str, torch.Tensor]:
        return self._observe(self.env.reset())

    def start_episodes(self, ids: torch.Tensor, motion: torch.Tensor, start: torch.Tensor, stop: torch.Tensor) -> dict:
        return self._observe(self.env.start_episodes(ids, motion, start, stop))

    def step(self, residual: torch.Tensor):
        total = self.base_action + residual.to(self.device)
        self.prev_base_action = self.base_action
        obs, reward, terminated, time_out, info = self.env.step(total)
        self.last_step_state = self.env.last_step_state
        return self._observe(obs), reward, terminated, time_out, info


def make_residual_runner(env: ResidualEnv, cfg: PpoConfig = RESIDUAL_PPO):
    """rsl-rl PPO for the residual, its actor's last layer zeroed: the first total action is the base's."""
    runner, vec = make_runner(env, cfg)
    last = runner.alg.actor.mlp[-1]
    torch.nn.init.zeros_(last.weight)
    torch.nn.init.zeros_(last.bias)
    return runner, vec


def train_residual(
    runner, vec, iterations: int, max_train_minutes: float, steps_per_iteration: int,
    out: Path, fingerprint: str, checkpoint_every: int,
) -> list[dict]:  # fmt: skip
    """PPO on the residual for `iterations` (or until `max_train_minutes`), resumed from
    `out/checkpoint.pt` when that was written under `fingerprint` (the stage's config minus its
    budget, and the digests of what it trains on). The checkpoint and `timing.json` are written
    every `checkpoint_every` iterations and at the end, so a stage stopped mid-training loses at
    most that many iterations. `max_train_minutes` bounds the training time summed over the runs
    resumed (`timing.json`'s train_wall_s): a stage stopped in its evaluation, after the budget was
    spent, does not train again. Returns the curve: a row every 10 iterations and at the end, no
    wall-clock fields."""
    checkpoint, timing_file = out / "checkpoint.pt", out / "timing.json"
    curve: list[dict] = []
    timing = {"train_wall_s": 0.0}
    if checkpoint.exists():
        state = read_torch(checkpoint, runner.device)
        if state["extra"].get("fingerprint") == fingerprint:
            runner.alg.load(state, load_cfg=None, strict=True)
            runner.current_learning_iteration = state["iter"]
            curve = state["extra"]["curve"]
            if timing_file.exists():
                timing = json.loads(timing_file.read_text())
            print(f"residual: resuming at iteration {runner.current_learning_iteration}")
    earlier_wall_s, start = timing["train_wall_s"], time.time()

    def save() -> None:
        out.mkdir(parents=True, exist_ok=True)
        save_checkpoint(runner, checkpoint, {"fingerprint": fingerprint, "curve": curve})
        write_json(timing_file, timing)

    def log(iteration: int) -> None:
        curve.append({"iteration": iteration, "env_steps": iteration * steps_per_iteration} | vec.stats.summary())
        vec.stats.clear()
        row = curve[-1]
        ret, length_s, wall_s = row["return"], row["length_s"], timing["train_wall_s"]
        print(f"residual it {iteration:4d}  return {ret:7.3f}  episode {length_s:5.2f} s  ({wall_s:.0f} s)", flush=True)

    budget_s = 60.0 * max_train_minutes if max_train_minutes else float("inf")
    if earlier_wall_s >= budget_s:
        print(f"residual: its {max_train_minutes} min budget was spent in the runs resumed; not training again")
        return curve
    for it in range(runner.current_learning_iteration, iterations):
        runner.learn(1)
        runner.current_learning_iteration = it + 1
        timing["train_wall_s"] = round(earlier_wall_s + time.time() - start, 1)
        spent = timing["train_wall_s"] > budget_s
        if spent:
            print(f"residual: stopping at iteration {it + 1}, the {max_train_minutes} min budget is spent")
        if spent or (it + 1) % 10 == 0 or it + 1 == iterations:
            log(it + 1)
        if spent or (it + 1) % checkpoint_every == 0 or it + 1 == iterations:
            save()
        if spent:
            break
    return curve
