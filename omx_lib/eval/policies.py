"""The four methods of the paper's Table 1, loaded from their model folders with what an evaluation
needs to run them: the PD-target convention each was trained with and, for the post-trained
policy, the env wrapper that runs the frozen flow base under the residual."""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass, replace

from omx_lib.eval.rollout import Policy
from omx_lib.layout import RESIDUAL_DIR, SCRATCH_DIR, STUDENT_DIRS, TABLE1_METHODS
from omx_lib.motion.canonical import Motion
from omx_lib.policy.loaders import load_actor, load_expert, load_flow, load_student
from omx_lib.sim.config import EnvConfig, distillation
from omx_lib.sim.env import TrackingEnv
from omx_lib.sim.obs_layout import student_inputs
from omx_lib.train.posttrain import RESIDUAL_ACTOR_DIM, RESIDUAL_PPO, ResidualEnv


@dataclass(frozen=True)
class EvaluateStageConfig:
    """Table 1's evaluation conditions (params `evaluate`), shared by every method and the videos."""

    rollouts: int = 10  # per clip (the paper's 10)
    seed: int = 0
    actuator_model: bool = False  # True: the actuator model instead of ideal PD servos
    backend: str = "batch"
    device: str = "cpu"
    torch_threads: int = 1

    def problem(self) -> str | None:
        """What makes these values unusable (None: nothing)."""
        if self.rollouts < 1:
            return f"evaluate.rollouts must be at least 1, not {self.rollouts}"
        return None

    def env_config(self, action_prior: bool) -> EnvConfig:
        """The distillation env (training noise, base randomization, the paper's terminations)."""
        cfg = distillation(action_prior, self.seed, num_envs=self.rollouts, backend=self.backend, device=self.device)
        return replace(cfg, actuator_model=self.actuator_model)


@dataclass
class LoadedPolicy:
    act: Policy
    action_prior: bool  # the PD-target convention it was trained with (the env must use the same)
    make_env: Callable[[EnvConfig, list[Motion]], TrackingEnv | ResidualEnv]


def _trained_action_prior(folder) -> bool:
    return bool(json.loads((folder / "config.json").read_text())["env"]["action_prior"])


def load_policy(name: str, device: str = "cpu") -> LoadedPolicy:
    """Method `name` of TABLE1_METHODS, ready to act on the env's observation groups."""
    if name == "scratch":
        actor = load_expert(SCRATCH_DIR, device)
        return LoadedPolicy(lambda obs: actor(obs["actor"]), _trained_action_prior(SCRATCH_DIR), TrackingEnv)
    if name in ("flow", "mlp_unified"):
        student = load_student(STUDENT_DIRS[name], device)
        return LoadedPolicy(lambda obs: student.act(*student_inputs(obs)), _trained_action_prior(STUDENT_DIRS[name]), TrackingEnv)
    if name == "flow_posttrain":
        base = load_flow(STUDENT_DIRS["flow"], device)
        residual = load_actor(RESIDUAL_DIR / "checkpoint.pt", RESIDUAL_ACTOR_DIM, RESIDUAL_PPO, device)

        def make_env(cfg: EnvConfig, motions: list[Motion]) -> ResidualEnv:
            return ResidualEnv(TrackingEnv(cfg, motions), base)

        return LoadedPolicy(lambda obs: residual(obs["actor"]), _trained_action_prior(STUDENT_DIRS["flow"]), make_env)
    raise ValueError(f"unknown policy {name!r}: one of {list(TABLE1_METHODS)}")
