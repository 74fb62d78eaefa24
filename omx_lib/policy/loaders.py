"""Policies from the pipeline's model folders, ready to act: the loaders every stage shares."""

from __future__ import annotations

import json
from dataclasses import asdict, replace
from pathlib import Path

import torch
from tensordict import TensorDict
from torch import nn

from omx_lib.errors import InputError
from omx_lib.io import read_torch
from omx_lib.policy.flow import PAPER_FLOW, FlowPolicy, FlowPolicyConfig, parameter_count
from omx_lib.policy.mlp import MlpPolicy, MlpPolicyConfig, matched_hidden
from omx_lib.sim.obs_layout import ACTOR_DIM
from omx_lib.train.ppo import PpoConfig

FLOW_PRESETS = {"small": FlowPolicyConfig(), "paper": PAPER_FLOW}


def load_actor(checkpoint: Path, obs_dim: int, ppo: PpoConfig, device: str = "cpu") -> nn.Module:
    """The deterministic actor (normalizer + MLP) of an rsl-rl PPO checkpoint, as rsl-rl builds it:
    observation (N, obs_dim) -> action (N, 29)."""
    from rsl_rl.models import MLPModel

    obs = TensorDict({"actor": torch.zeros(1, obs_dim)}, batch_size=[1])
    model = MLPModel(
        obs, {"actor": ["actor"]}, "actor", 29, list(ppo.hidden_dims), ppo.activation, obs_normalization=True,
        distribution_cfg={"class_name": "GaussianDistribution", "init_std": 1.0},
    )  # fmt: skip
    state = read_torch(checkpoint, "cpu")
    model.load_state_dict(state["actor_state_dict"])
    return model.as_jit().eval().to(device)


def load_expert(folder: Path, device: str = "cpu") -> nn.Module:
    """The actor of an expert folder (or the from-scratch policy's): actor observation (N, ACTOR_DIM)
    -> action (N, 29)."""
    return load_actor(folder / "checkpoint.pt", ACTOR_DIM, PpoConfig(), device)


def flow_config(values: dict, where: Path) -> FlowPolicyConfig:
    """A flow policy config from params: a preset (small | paper) and any field overridden."""
    values = dict(values)
    preset = values.pop("preset", "small")
    if preset not in FLOW_PRESETS:
        raise InputError(where, f"flow.preset: '{preset}' is not one of {sorted(FLOW_PRESETS)}")
    for key in ("token_mlp", "head_mlp"):
        if key in values:
            values[key] = tuple(values[key])
    unknown = sorted(set(values) - set(asdict(FlowPolicyConfig())))
    if unknown:
        raise InputError(where, f"flow: unknown keys {unknown}")
    return replace(FLOW_PRESETS[preset], **values)


def build_student(kind: str, flow_cfg: FlowPolicyConfig, mlp_depth: int) -> tuple[nn.Module, dict]:
    """A fresh student: the flow policy, or the MSE MLP with the flow policy's parameter count."""
    flow = FlowPolicy(flow_cfg)
    if kind == "flow":
        return flow, asdict(flow_cfg)
    cfg = MlpPolicyConfig(hidden=matched_hidden(MlpPolicyConfig(), parameter_count(flow), mlp_depth))
    return MlpPolicy(cfg), asdict(cfg)


def load_student(folder: Path, device: str = "cpu") -> FlowPolicy | MlpPolicy:
    """The distilled student of a student folder (config.json + checkpoint.pt): flow or MLP."""
    config = json.loads((folder / "config.json").read_text())
    values = {k: tuple(v) if isinstance(v, list) else v for k, v in config["student_cfg"].items()}
    policy = FlowPolicy(FlowPolicyConfig(**values)) if config["student"] == "flow" else MlpPolicy(MlpPolicyConfig(**values))
    policy.load_state_dict(read_torch(folder / "checkpoint.pt", device)["student"])
    return policy.to(device).eval()


def load_flow(folder: Path, device: str = "cpu") -> FlowPolicy:
    """The distilled flow policy of a student folder; an error if the folder holds another kind."""
    policy = load_student(folder, device)
    if not isinstance(policy, FlowPolicy):
        raise InputError(folder / "config.json", "the student here is not a flow policy")
    return policy
