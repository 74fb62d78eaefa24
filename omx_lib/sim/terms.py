"""The tracking env's observation groups and reward as tables of terms (mjlab's term tables, as plain
tuples): each term is defined once, and the observation layout, the noise vector, the
concatenation, the reward sum and its logging all derive from these tables.

An observation term is (name, size, function of the env and the current `TrackingFrame`, the
`NoiseConfig` field of its uniform noise half-width or None); a reward term is (name, function, the
`RewardConfig` field of its weight). A reward term whose weight is 0 is left out. The functions'
units are in `omx_lib.sim.mdp`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import torch

from omx_lib.sim import mdp
from omx_lib.sim.config import TRACKED_BODIES, NoiseConfig

if TYPE_CHECKING:
    from omx_lib.sim.env import TrackingEnv

TermFn = Callable[["TrackingEnv", mdp.TrackingFrame], torch.Tensor]


@dataclass(frozen=True)
class ObsTerm:
    name: str
    size: int
    fn: TermFn
    noise: str | None = None  # NoiseConfig field: uniform half-width


@dataclass(frozen=True)
class RewardTerm:
    name: str
    fn: TermFn
    weight: str  # RewardConfig field


def _joint_pos_rel(env: TrackingEnv, f: mdp.TrackingFrame) -> torch.Tensor:
    """Joint positions minus the default pose as the robot believes it (with its calibration error), rad."""
    return f.robot.qpos[:, 7:] - (env.q0 + env.calibration)


# Group "actor": what the expert sees (noise added), in this order.
ACTOR: tuple[ObsTerm, ...] = (
    ObsTerm("ref_joint_pos", 29, lambda env, f: f.ref.joint_pos),
    ObsTerm("ref_joint_vel", 29, lambda env, f: f.ref.joint_vel),
    ObsTerm("anchor_pos_b", 3, lambda env, f: mdp.anchor_pos_b(f), "anchor_pos_m"),
    ObsTerm("anchor_ori_b", 6, lambda env, f: mdp.anchor_ori_b(f), "anchor_rot6d"),
    ObsTerm("base_lin_vel_b", 3, lambda env, f: mdp.base_lin_vel_b(f), "base_lin_vel_m_s"),
    ObsTerm("base_ang_vel_b", 3, lambda env, f: mdp.base_ang_vel_b(f), "base_ang_vel_rad_s"),
    ObsTerm("joint_pos_rel", 29, _joint_pos_rel, "joint_pos_rad"),
    ObsTerm("joint_vel", 29, lambda env, f: f.robot.qvel[:, 6:], "joint_vel_rad_s"),
    ObsTerm("last_action", 29, lambda env, f: env.action),
)
# Group "critic": the actor terms without noise, then these privileged ones.
CRITIC_EXTRA: tuple[ObsTerm, ...] = (
    ObsTerm("body_pos_b", 3 * len(TRACKED_BODIES), lambda env, f: mdp.body_pos_anchor_b(f)),
    ObsTerm("body_ori_b", 6 * len(TRACKED_BODIES), lambda env, f: mdp.body_ori_anchor_b(f)),
)


def _knee_power(env: TrackingEnv, f: mdp.TrackingFrame) -> torch.Tensor:
    w = env.cfg.rewards
    knee_torque, knee_vel = f.robot.joint_torque_nm[:, env.knees], f.robot.qvel[:, 6:][:, env.knees]
    return mdp.negative_power_penalty(knee_torque, knee_vel, w.knee_power_deadband_w, w.knee_power_norm_w)


REWARDS: tuple[RewardTerm, ...] = (
    RewardTerm("anchor_pos", lambda env, f: mdp.anchor_pos_exp(f, env.cfg.rewards.anchor_pos_sigma_m), "anchor_pos_weight"),
    RewardTerm("anchor_ori", lambda env, f: mdp.anchor_ori_exp(f, env.cfg.rewards.anchor_ori_sigma_rad), "anchor_ori_weight"),
    RewardTerm("body_pos", lambda env, f: mdp.body_pos_exp(f, env.cfg.rewards.body_pos_sigma_m), "body_pos_weight"),
    RewardTerm("body_ori", lambda env, f: mdp.body_ori_exp(f, env.cfg.rewards.body_ori_sigma_rad), "body_ori_weight"),
    RewardTerm(
        "body_lin_vel", lambda env, f: mdp.body_lin_vel_exp(f, env.cfg.rewards.body_lin_vel_sigma_m_s), "body_lin_vel_weight"
    ),
    RewardTerm(
        "body_ang_vel", lambda env, f: mdp.body_ang_vel_exp(f, env.cfg.rewards.body_ang_vel_sigma_rad_s), "body_ang_vel_weight"
    ),
    RewardTerm("action_rate", lambda env, f: mdp.action_rate_l2(env.action, env.prev_action), "action_rate_weight"),
    RewardTerm(
        "joint_limit",
        lambda env, f: mdp.joint_limit_violation_rad(f.robot.qpos[:, 7:], env.soft_lower, env.soft_upper),
        "joint_limit_weight",
    ),
    RewardTerm(
        "undesired_contacts",
        lambda env, f: mdp.undesired_contacts(
            f.robot.contact_force_n, env.penalized_contacts, env.cfg.rewards.undesired_contact_threshold_n
        ),
        "undesired_contact_weight",
    ),
    RewardTerm("knee_power", _knee_power, "knee_power_weight"),  # post-training's power safety
)


def layout(terms: tuple[ObsTerm, ...]) -> tuple[tuple[str, int], ...]:
    """(name, size) of each term, in order: the group's column layout."""
    return tuple((t.name, t.size) for t in terms)


def noise_half_widths(terms: tuple[ObsTerm, ...], cfg: NoiseConfig) -> list[float]:
    """Per-column uniform noise half-width of a group."""
    return [w for t in terms for w in [getattr(cfg, t.noise) if t.noise else 0.0] * t.size]


def concatenate(terms: tuple[ObsTerm, ...], env: TrackingEnv, f: mdp.TrackingFrame) -> torch.Tensor:
    return torch.cat([t.fn(env, f) for t in terms], dim=-1)
