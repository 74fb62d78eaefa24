"""Typed configuration of the tracking environment, with the numbers of the paper's appendix tables.

Reward weights and sigmas: "Reward function terms ... for Teacher Policy training". Noise,
randomization and termination thresholds: the "Moderate" column of "Configurations for noise,
domain randomization, and termination thresholds". Where the paper gives no number, the value is
BeyondMimic's and the field's comment says so.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from omx_lib.robot import g1
from omx_lib.sim.terrain import TerrainConfig

# BeyondMimic's tracked bodies (its G1 flat tracking task), MuJoCo names.
TRACKED_BODIES: tuple[str, ...] = (
    "pelvis", "left_hip_roll_link", "left_knee_link", "left_ankle_roll_link",
    "right_hip_roll_link", "right_knee_link", "right_ankle_roll_link", "torso_link",
    "left_shoulder_roll_link", "left_elbow_link", "left_wrist_yaw_link",
    "right_shoulder_roll_link", "right_elbow_link", "right_wrist_yaw_link",
)  # fmt: skip
END_EFFECTORS: tuple[str, ...] = g1.FOOT_BODIES + g1.HAND_BODIES
# Bodies allowed to touch the ground without the undesired-contact penalty.
CONTACT_ALLOWED: tuple[str, ...] = g1.FOOT_BODIES + g1.HAND_BODIES


@dataclass(frozen=True)
class RewardConfig:
    anchor_pos_weight: float = 0.5
    anchor_pos_sigma_m: float = 0.3
    anchor_ori_weight: float = 0.5
    anchor_ori_sigma_rad: float = 0.4
    body_pos_weight: float = 1.0
    body_pos_sigma_m: float = 0.3
    body_ori_weight: float = 1.0
    body_ori_sigma_rad: float = 0.4
    body_lin_vel_weight: float = 1.0
    body_lin_vel_sigma_m_s: float = 1.0
    body_ang_vel_weight: float = 1.0
    body_ang_vel_sigma_rad_s: float = 3.14
    action_rate_weight: float = -0.1
    joint_limit_weight: float = -10.0
    undesired_contact_weight: float = -0.1
    undesired_contact_threshold_n: float = 1.0
    # Power safety (post-training only; the paper's "Knee negative power penalty"): 0 = off, paper -10.
    knee_power_weight: float = 0.0
    knee_power_deadband_w: float = 150.0
    knee_power_norm_w: float = 500.0


@dataclass(frozen=True)
class NoiseConfig:
    """Uniform observation noise half-widths."""

    joint_pos_rad: float = 0.01
    joint_vel_rad_s: float = 0.5
    base_ang_vel_rad_s: float = 0.2
    anchor_rot6d: float = 0.05
    base_lin_vel_m_s: float = 0.5  # not in the paper; BeyondMimic
    anchor_pos_m: float = 0.25  # not in the paper; BeyondMimic


@dataclass(frozen=True)
class RandomizationConfig:
    com_offset_x_m: float = 0.025
    com_offset_yz_m: float = 0.05
    # MuJoCo has one Coulomb coefficient per geom, not a static and a dynamic one: it is drawn from
    # the paper's dynamic-friction range, the one that governs sliding, for the sole capsules (as
    # mjlab's foot_friction event; their priority makes theirs the contact's friction).
    friction_range: tuple[float, float] = (0.3, 1.2)
    action_delay_ms: tuple[float, float] = (0.0, 15.0)
    default_calibration_rad: float = 0.01
    init_joint_pos_rad: float = 0.1
    init_lin_vel_xy_m_s: float = 0.5
    init_lin_vel_z_m_s: float = 0.2
    init_ang_vel_rp_rad_s: float = 0.52
    init_ang_vel_y_rad_s: float = 0.78
    push_interval_s: tuple[float, float] = (1.0, 3.0)
    push_lin_vel_xy_m_s: float = 0.5
    push_lin_vel_z_m_s: float = 0.2
    push_ang_vel_rp_rad_s: float = 0.52
    push_ang_vel_y_rad_s: float = 0.78
    # Coefficient of restitution of the contacts, drawn per world (MuJoCo: the contact damping
    # ratio that makes a unit-mass bounce keep this share of its speed). Moderate column: none.
    restitution_range: tuple[float, float] = (0.0, 0.0)
    terrain: TerrainConfig = field(default_factory=TerrainConfig)  # flat unless heights > 0 (moderate: none)


# The paper's "Aggressive" column (post-training); the rest stays as in the moderate one.
AGGRESSIVE_RANDOMIZATION = RandomizationConfig(
    action_delay_ms=(5.0, 10.0),
    restitution_range=(0.0, 0.5),
    init_joint_pos_rad=0.15,
    init_lin_vel_xy_m_s=0.75,
    init_lin_vel_z_m_s=0.3,
    init_ang_vel_rp_rad_s=0.78,
    init_ang_vel_y_rad_s=1.17,
    terrain=TerrainConfig(surface_noise_m=0.01, step_height_m=0.01),
)


@dataclass(frozen=True)
class TerminationConfig:
    anchor_z_m: float = 0.25
    anchor_gravity: float = 0.8  # difference of the z components of the body-frame gravity vectors
    end_effector_z_m: float = 0.25


# Post-training's relaxed thresholds: 1.5 x the base values.
RELAXED_TERMINATIONS = TerminationConfig(anchor_z_m=0.375, anchor_gravity=1.2, end_effector_z_m=0.375)


@dataclass(frozen=True)
class EnvConfig:
    num_envs: int = 64
    backend: str = "batch"  # "batch" (CPU, mujoco.batch) or "warp" (mujoco_warp)
    device: str = "cpu"
    sim_dt_s: float = 0.005
    decimation: int = 4
    episode_length_s: float = 10.0
    anchor_body: str = g1.ANCHOR_BODY
    nthread: int = 0  # Batch threads; 0 = all cores
    action_prior: bool = False  # add the reference joint positions to the PD target (see env.step)
    adaptive_sampling: bool = True  # start episodes more often in phases that failed
    adaptive_bins: int = 50
    adaptive_uniform_ratio: float = 0.1
    observation_noise: bool = True
    randomize: bool = True
    seed: int = 0
    # Check actions for NaN/inf every this many steps: each check waits for the GPU (a host sync).
    action_check_every: int = 1
    # torch.compile the step's reward, termination, observation and episode-start terms (fused kernels; the first
    # step compiles, ~1 min on the CPU; needs a C++ compiler, or Triton on CUDA). Same math, float
    # rounding may differ in the last bits.
    compile: bool = False
    history_steps: int = 0  # > 0: observation group "history" for the distilled student (15 in the paper)
    # The paper's actuator model every substep (torque-speed envelope, friction; torque motors)
    # instead of MuJoCo position servos with the URDF torque limits.
    actuator_model: bool = False
    rewards: RewardConfig = field(default_factory=RewardConfig)
    noise: NoiseConfig = field(default_factory=NoiseConfig)
    randomization: RandomizationConfig = field(default_factory=RandomizationConfig)
    terminations: TerminationConfig = field(default_factory=TerminationConfig)

    @property
    def control_dt_s(self) -> float:
        return self.sim_dt_s * self.decimation

    @property
    def max_episode_steps(self) -> int:
        return round(self.episode_length_s / self.control_dt_s)


# ---- named variants: the env each stage runs (mjlab's G1FlatEnvCfg / _PLAY style) ------------
# `placement` is where and how the env runs: num_envs, backend, device, nthread, action_check_every.


def expert_training(action_prior: bool, adaptive_sampling: bool = True, seed: int = 0, **placement) -> EnvConfig:
    """Teacher training: moderate randomization and noise, the paper's terminations."""
    return EnvConfig(action_prior=action_prior, adaptive_sampling=adaptive_sampling, seed=seed, **placement)


def distillation(action_prior: bool, seed: int = 0, **placement) -> EnvConfig:
    """DAgger rollouts: the teachers' env with the student's history group, every phase alike."""
    from omx_lib.sim.obs_layout import HISTORY_STEPS

    return EnvConfig(action_prior=action_prior, adaptive_sampling=False, history_steps=HISTORY_STEPS, seed=seed, **placement)


def post_training(
    action_prior: bool, mc: bool, adr: bool, ps: bool, knee_power_weight: float = -10.0, extra_delay_ms: float = 0.0,
    seed: int = 0, **placement,
) -> EnvConfig:  # fmt: skip
    """Residual post-training (paper Table 4's switches): `mc` the actuator model, `adr` the
    aggressive column with the relaxed terminations, `ps` the knee power penalty; `extra_delay_ms`
    (an identified command delay) shifts the delay range."""
    from omx_lib.sim.obs_layout import HISTORY_STEPS

    base = EnvConfig(action_prior=action_prior, history_steps=HISTORY_STEPS, seed=seed, actuator_model=mc, **placement)
    if adr:
        base = replace(base, randomization=AGGRESSIVE_RANDOMIZATION, terminations=RELAXED_TERMINATIONS)
    lo, hi = base.randomization.action_delay_ms
    base = replace(base, randomization=replace(base.randomization, action_delay_ms=(lo + extra_delay_ms, hi + extra_delay_ms)))
    return replace(base, rewards=RewardConfig(knee_power_weight=knee_power_weight if ps else 0.0))


@dataclass(frozen=True)
class EvalCondition:
    aggressive: bool  # the aggressive randomization column instead of the moderate one
    terminations: TerminationConfig
    label: str


# Where post-training is evaluated, always under the actuator model. The paper evaluates with the
# training thresholds (relaxed under ADR); every other report of this project uses the standard
# ones, so both are reported where they differ.
POSTTRAIN_EVAL_CONDITIONS: dict[str, EvalCondition] = {
    "actuator": EvalCondition(False, TerminationConfig(), "actuator model, moderate randomization, flat floor"),
    "aggressive": EvalCondition(
        True,
        TerminationConfig(),
        "actuator model + aggressive randomization (1 cm terrain noise and steps, 5-10 ms delay, restitution 0-0.5, "
        "larger initial noise)",
    ),
    "aggressive_relaxed": EvalCondition(
        True, RELAXED_TERMINATIONS, "the same, with the relaxed (1.5x, training) termination thresholds, as the paper evaluates"
    ),
}
