"""Synthetic "measured" logs: the hoisted (fixed-base) G1 driven by a per-joint-group chirp
excitation, or the G1 on the ground tracking a motion with an expert policy (floating base), through
a *true* actuator that differs from the nominal model by declared effects, with sensor noise. Logs
are labelled synthetic in their metadata (and file names).

The effects are `omx_lib.sysid.plant.Effects`.

Hoisted logs: the simulation runs at the log rate (one physics step per sample), so
`delay_samples` is in log samples. On-ground logs: the tracking env (5 ms physics, 50 Hz control)
with the true actuator as its torque model, one sample per control step (state and torque at the
step's first substep); armature and delay are not injected there. The logged effort is the
actuator's net joint torque (after the envelope, gain and friction), as the model applies it.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace

import mujoco
import numpy as np
import torch

from omx_lib.motion.canonical import Motion
from omx_lib.robot import g1
from omx_lib.sim.actuator import ActuatorParams
from omx_lib.sim.config import EnvConfig, TerminationConfig
from omx_lib.sysid.mcap_log import JointLog
from omx_lib.sysid.plant import JOINT_GROUPS, Effects, fixed_base_model, true_torque


@dataclass(frozen=True)
class BenchConfig:
    group: str = "left_leg"
    duration_s: float = 10.0
    rate_hz: float = 500.0
    amplitude_rad: float = 0.4  # chirp amplitude around the default pose
    f0_hz: float = 0.2
    f1_hz: float = 3.0  # end frequency: joint speeds reach the envelope's knee
    position_noise_rad: float = 2e-4
    velocity_noise_rad_s: float = 0.02
    effort_noise_nm: float = 0.1
    gain_scale: float = 1.0  # the robot's PD gains (run and recorded in the log) over the built-in ones
    gain_change_s: float = 0.0  # > 0: the gains change at this time (s) to gain_change_scale x the built-in ones
    gain_change_scale: float = 1.0
    seed: int = 0


def chirp_targets(cfg: BenchConfig, t_s: np.ndarray) -> np.ndarray:
    """(T, 29) PD targets: the default pose, the group's joints following phase-shifted chirps."""
    targets = np.tile(g1.DEFAULT_JOINT_POS, (t_s.shape[0], 1))
    k = (cfg.f1_hz - cfg.f0_hz) / cfg.duration_s
    phase = 2 * np.pi * (cfg.f0_hz * t_s + 0.5 * k * t_s**2)
    for i, name in enumerate(JOINT_GROUPS[cfg.group]):
        j = g1.JOINT_NAMES.index(name)
        targets[:, j] += cfg.amplitude_rad * np.sin(phase + i * np.pi / 3) * np.clip(t_s / 0.5, 0, 1)
    return targets


def generate_bench_log(cfg: BenchConfig, effects: Effects) -> JointLog:
    """Simulate the hoisted robot under `effects` and return the noisy "measured" log."""
    rng = np.random.default_rng(cfg.seed)
    model = fixed_base_model(cfg.rate_hz, effects.vector("armature_kg_m2"))
    data = mujoco.MjData(model)
    data.qpos[:] = g1.DEFAULT_JOINT_POS
    mujoco.mj_forward(model, data)
    n = round(cfg.duration_s * cfg.rate_hz)
    t_s = np.arange(n) / cfg.rate_hz
    commands = chirp_targets(cfg, t_s)
    params = ActuatorParams.g1_nominal()
    dt = 1.0 / cfg.rate_hz
    changes = np.array([cfg.gain_change_s]) if cfg.gain_change_s > 0 else np.zeros(0)
    changed = (cfg.gain_change_s > 0) & (t_s >= cfg.gain_change_s)
    scale = np.where(changed, cfg.gain_change_scale, cfg.gain_scale)
    q_log, qd_log, tau_log = np.zeros((n, 29)), np.zeros((n, 29)), np.zeros((n, 29))
    for k in range(n):
        q, qdot = data.qpos.copy(), data.qvel.copy()
        active = commands[max(k - effects.delay_samples, 0)]
        tau = true_torque(effects, params, active, q, qdot, dt, scale[k] * g1.KP, scale[k] * g1.KD)
        q_log[k], qd_log[k], tau_log[k] = q, qdot, tau
        data.ctrl[:] = tau
        mujoco.mj_step(model, data)
    measured_q = q_log + effects.vector("encoder_bias_rad") + rng.normal(0, cfg.position_noise_rad, q_log.shape)
    f32 = np.float32
    return JointLog(
        joint_names=list(g1.JOINT_NAMES),
        t_s=t_s,
        position=measured_q.astype(f32),
        velocity=(qd_log + rng.normal(0, cfg.velocity_noise_rad_s, qd_log.shape)).astype(f32),
        effort=(tau_log + rng.normal(0, cfg.effort_noise_nm, tau_log.shape)).astype(f32),
        command_position=commands.astype(f32),
        kp=(cfg.gain_scale * g1.KP).astype(f32),
        kd=(cfg.gain_scale * g1.KD).astype(f32),
        control_rate_hz=cfg.rate_hz,
        base_mode="fixed",
        gain_change_t_s=changes,
        gain_change_kp=(cfg.gain_change_scale * g1.KP[None]).repeat(changes.size, 0).astype(f32),
        gain_change_kd=(cfg.gain_change_scale * g1.KD[None]).repeat(changes.size, 0).astype(f32),
        metadata={"synthetic": "true", "bench": json.dumps(asdict(cfg)), "injected_effects": json.dumps(asdict(effects))},
    )


@dataclass(frozen=True)
class TrackingLogConfig:
    motion: str = "walk"  # the expert motion's name (for the metadata)
    duration_s: float = 10.0  # at most; the log ends where the episode ends (fall or motion end)
    position_noise_rad: float = 2e-4
    velocity_noise_rad_s: float = 0.02
    effort_noise_nm: float = 0.1
    gyro_noise_rad_s: float = 0.005
    base_position_noise_m: float = 0.001  # a motion-capture grade base pose
    seed: int = 0


class TruePlant:
    """The true actuator as the env's per-substep torque model (one world); remembers each
    substep's (target, q, qdot, torque) so that the log can hold what the joints really got."""

    def __init__(self, effects: Effects, params: ActuatorParams, dt_s: float) -> None:
        self.effects, self.params, self.dt_s = effects, params, dt_s
        self.substeps: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []

    def __call__(self, target: torch.Tensor, q: torch.Tensor, qdot: torch.Tensor) -> torch.Tensor:
        t, qq, qd = (x[0].double().numpy() for x in (target, q, qdot))
        tau = true_torque(self.effects, self.params, t, qq, qd, self.dt_s, g1.KP, g1.KD)  # the env's gains
        self.substeps.append((t, qq, qd, tau))
        return torch.from_numpy(tau).float()[None]


def generate_tracking_log(
    policy: Callable[[dict[str, torch.Tensor]], torch.Tensor],
    motion: Motion,
    env_cfg: EnvConfig,
    cfg: TrackingLogConfig,
    effects: Effects,
) -> JointLog:
    """The floating-base G1 tracking `motion` from its first frame with `policy` (an expert's
    actor on the env's observations), the true actuator in the loop; the noisy log of one
    continuous episode. Terminations are off: a robot that falls goes on being logged (a real log
    does not teleport back), until the motion or `duration_s` ends."""
    from omx_lib.sim.env import TrackingEnv

    effects = replace(effects, delay_samples=0, armature_kg_m2={})  # not injected on the ground (see above)
    never = TerminationConfig(anchor_z_m=1e9, anchor_gravity=1e9, end_effector_z_m=1e9)
    env_cfg = replace(
        env_cfg, num_envs=1, actuator_model=True, randomize=False, observation_noise=False, adaptive_sampling=False,
        terminations=never,
    )  # fmt: skip
    env = TrackingEnv(env_cfg, [motion])
    plant = TruePlant(effects, ActuatorParams.g1_nominal(), env_cfg.sim_dt_s)
    env.backend.torque_model = plant  # the true plant instead of the nominal actuator model
    ids = torch.zeros(1, dtype=torch.long)
    obs = env.start_episodes(ids, ids, ids, ids + motion.num_frames - 1)
    rows, poses, gyros = [], [], []
    for _ in range(round(cfg.duration_s / env_cfg.control_dt_s)):
        state = env.backend.state()
        poses.append(state.qpos[0, :7].double().numpy())
        gyros.append(state.qvel[0, 3:6].double().numpy())
        first = len(plant.substeps)
        with torch.inference_mode():
            obs, _, terminated, time_out, _ = env.step(policy(obs))
        rows.append(plant.substeps[first])
        if bool(terminated[0] | time_out[0]):
            break
    rng = np.random.default_rng(cfg.seed)
    target, q, qdot, tau = (np.array([r[k] for r in rows]) for k in range(4))
    noisy = lambda x, s: (x + rng.normal(0, s, x.shape)).astype(np.float32)  # noqa: E731
    pose = np.array(poses)
    pose[:, :3] += rng.normal(0, cfg.base_position_noise_m, pose[:, :3].shape)
    return JointLog(
        joint_names=list(g1.JOINT_NAMES),
        t_s=np.arange(len(rows)) * env_cfg.control_dt_s,
        position=noisy(q + effects.vector("encoder_bias_rad"), cfg.position_noise_rad),
        velocity=noisy(qdot, cfg.velocity_noise_rad_s),
        effort=noisy(tau, cfg.effort_noise_nm),
        command_position=target.astype(np.float32),
        kp=g1.KP.astype(np.float32),
        kd=g1.KD.astype(np.float32),
        control_rate_hz=1.0 / env_cfg.control_dt_s,
        base_mode="floating",
        imu_angular_velocity=noisy(np.array(gyros), cfg.gyro_noise_rad_s),
        base_pose=pose.astype(np.float32),
        metadata={
            "synthetic": "true", "tracking": json.dumps(asdict(cfg)),
            "injected_effects": json.dumps(asdict(effects)),
        },
    )  # fmt: skip
