"""Replay of a hoisted (fixed-base) log through the nominal model, and its residuals.

- `replay_fixed_base`: open loop, the logged PD targets drive the nominal actuator model on the
  fixed-base G1 from the first measured state; residual = measured - simulated, per joint.
- `dynamics_residual`: inverse dynamics of the fixed-base model on the measured motion; residual =
  measured effort - M(q) qddot - bias(q, qdot), per joint. It is blind to actuator effects (the
  effort is the torque the joint got) and shows what the rigid-body model gets wrong (armature).
- `replay_windows`: floating-base logs, whose base the model cannot replay open loop for long (it
  falls its own way): short windows, each re-initialized from the measured state (base pose, its
  velocity from the pose track, the gyro, the joints), run open loop on the logged targets.
- `noise_floor`: per-joint white-noise level of a measured signal, estimated from the data alone
  (second differences of a smooth signal are dominated by its noise: std(d2) / sqrt(6)).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from scipy.ndimage import binary_dilation
from scipy.signal import savgol_coeffs, savgol_filter

from omx_lib.robot.model import SIM_DT_S, g1_model
from omx_lib.sim.actuator import ActuatorParams
from omx_lib.sysid.mcap_log import JointLog
from omx_lib.sysid.plant import Effects, fixed_base_model, true_torque


@dataclass
class Residuals:
    """measured - model, (T, J) each, with the simulated signals they came from."""

    position_rad: np.ndarray
    velocity_rad_s: np.ndarray
    torque_nm: np.ndarray
    sim_position: np.ndarray
    sim_velocity: np.ndarray
    sim_torque: np.ndarray

    def rmse(self) -> dict[str, np.ndarray]:
        """Per-joint RMS of each residual."""
        return {k: np.sqrt(np.mean(getattr(self, k) ** 2, axis=0)) for k in ("position_rad", "velocity_rad_s", "torque_nm")}


def replay_fixed_base(
    log: JointLog, params: ActuatorParams, effects: Effects | None = None, segment_starts: np.ndarray | None = None
) -> Residuals:
    """Simulate the log's commands through the model (nominal, or with `effects` added) and
    return the residuals against the measurements; at each of `segment_starts` (rows where the log
    does not continue the previous sample, e.g. `JointLog.excerpt` windows) the simulation restarts
    from the measured state."""
    if log.base_mode != "fixed":
        raise ValueError(f"open-loop replay needs a fixed-base (hoisted) log, this one is '{log.base_mode}'")
    effects = effects or Effects()
    model = fixed_base_model(log.control_rate_hz, effects.vector("armature_kg_m2"))
    data = mujoco.MjData(model)
    bias = effects.vector("encoder_bias_rad")
    dt = 1.0 / log.control_rate_hz
    kp, kd = log.gains()
    n = log.num_samples
    restarts = {0, *np.asarray(segment_starts if segment_starts is not None else []).tolist()}
    segment = 0
    q, qd, tau = np.zeros((n, model.nq)), np.zeros((n, model.nv)), np.zeros((n, model.nu))
    for k in range(n):
        if k in restarts:
            segment = k
            data.qpos[:], data.qvel[:] = log.position[k] - bias, log.velocity[k]
            mujoco.mj_forward(model, data)
        q[k], qd[k] = data.qpos, data.qvel
        active = log.command_position[max(k - effects.delay_samples, segment)].astype(np.float64)
        tau[k] = true_torque(effects, params, active, data.qpos.copy(), data.qvel.copy(), dt, kp[k], kd[k])
        data.ctrl[:] = tau[k]
        mujoco.mj_step(model, data)
    q_measured_model = q + bias
    return Residuals(
        position_rad=log.position - q_measured_model,
        velocity_rad_s=log.velocity - qd,
        torque_nm=log.effort - tau,
        sim_position=q_measured_model,
        sim_velocity=qd,
        sim_torque=tau,
    )


def replay_windows(log: JointLog, params: ActuatorParams, effects: Effects | None = None, window_s: float = 0.2) -> Residuals:
    """Floating-base replay: windows of `window_s`, each from the measured state at its first
    sample, the logged targets held per sample through the model (physics at 5 ms, on a flat
    floor); residuals measured - simulated at every sample (zero at the window starts)."""
    if log.base_mode != "floating" or log.base_pose is None or log.imu_angular_velocity is None:
        raise ValueError("windowed replay needs a floating-base log with /base_pose and /imu")
    effects = effects or Effects()
    model = g1_model(torque_actuators=True)
    data = mujoco.MjData(model)
    substeps = max(1, round(1.0 / (log.control_rate_hz * SIM_DT_S)))
    bias = effects.vector("encoder_bias_rad")
    kp, kd = log.gains()
    n = log.num_samples
    window = max(2, round(window_s * log.control_rate_hz))
    pose = log.base_pose.astype(np.float64)
    # Base velocity from the pose track (central differences), world frame.
    base_vel = np.gradient(pose[:, :3], axis=0) * log.control_rate_hz
    q, qd, tau = np.zeros((n, 29)), np.zeros((n, 29)), np.zeros((n, 29))
    for start in range(0, n, window):
        data.qpos[:7], data.qpos[7:] = pose[start], log.position[start] - bias
        data.qvel[:3], data.qvel[3:6], data.qvel[6:] = base_vel[start], log.imu_angular_velocity[start], log.velocity[start]
        mujoco.mj_forward(model, data)
        for k in range(start, min(start + window, n)):
            q[k], qd[k] = data.qpos[7:], data.qvel[6:]
            active = log.command_position[max(k - effects.delay_samples, start)].astype(np.float64)
            for sub in range(substeps):
                torque = true_torque(effects, params, active, data.qpos[7:].copy(), data.qvel[6:].copy(), SIM_DT_S, kp[k], kd[k])
                if sub == 0:
                    tau[k] = torque
                data.ctrl[:] = torque
                mujoco.mj_step(model, data)
    return Residuals(
        position_rad=log.position - (q + bias),
        velocity_rad_s=log.velocity - qd,
        torque_nm=log.effort - tau,
        sim_position=q + bias,
        sim_velocity=qd,
        sim_torque=tau,
    )


# Savitzky-Golay smoothing of velocity and effort before differentiating: 21 samples (42 ms at
# 500 Hz, cubic) keep a 6 Hz chirp intact and cut the differentiated velocity noise ~20x.
SMOOTHING_SAMPLES = 21


@dataclass
class DynamicsResidual:
    """(T, 29) inverse-dynamics torque residual and the joint accelerations it was computed with;
    `valid` (T,) marks the rows it holds on: away from joint-limit contacts (whose soft-constraint
    forces do not survive smoothing) and from the log's ends."""

    torque_nm: np.ndarray
    qacc_rad_s2: np.ndarray
    valid: np.ndarray


def dynamics_residual(log: JointLog, window: int = SMOOTHING_SAMPLES) -> DynamicsResidual:
    if log.base_mode != "fixed":
        raise ValueError(f"the inverse-dynamics residual needs a fixed-base (hoisted) log, this one is '{log.base_mode}'")
    model = fixed_base_model(log.control_rate_hz, np.zeros(len(log.joint_names)))
    data = mujoco.MjData(model)
    velocity = savgol_filter(log.velocity.astype(np.float64), window, 3, axis=0)
    effort = savgol_filter(log.effort.astype(np.float64), window, 3, axis=0)
    # Forward differences: MuJoCo's semi-implicit Euler step is qdot[k+1] = qdot[k] + dt qddot[k].
    qacc = np.zeros_like(velocity)
    qacc[:-1] = np.diff(velocity, axis=0) * log.control_rate_hz
    qacc[-1] = qacc[-2]
    inverse = np.zeros_like(velocity)
    constrained = np.zeros(log.num_samples, dtype=bool)
    for k in range(log.num_samples):
        data.qpos[:], data.qvel[:], data.qacc[:] = log.position[k], velocity[k], qacc[k]
        mujoco.mj_inverse(model, data)
        inverse[k] = data.qfrc_inverse
        constrained[k] = data.nefc > 0
    valid = ~binary_dilation(constrained, iterations=window)
    valid[:window] = valid[-window:] = False
    return DynamicsResidual(torque_nm=effort - inverse, qacc_rad_s2=qacc, valid=valid)


def dynamics_noise_floor(log: JointLog, window: int = SMOOTHING_SAMPLES) -> np.ndarray:
    """(29,) std of the dynamics residual that white effort and velocity noise alone would give:
    the smoothing kernel's gain on the effort noise, and the smoothed-difference kernel's gain on
    the velocity noise times the joint's own inertia (diagonal of M at the log's mean pose)."""
    model = fixed_base_model(log.control_rate_hz, np.zeros(len(log.joint_names)))
    data = mujoco.MjData(model)
    data.qpos[:] = log.position.mean(axis=0)
    mujoco.mj_forward(model, data)
    inertia = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, inertia)
    smooth = savgol_coeffs(window, 3)
    difference = (np.append(smooth, 0.0) - np.insert(smooth, 0, 0.0)) * log.control_rate_hz
    effort_part = noise_floor(log.effort) * np.linalg.norm(smooth)
    velocity_part = np.diag(inertia) * noise_floor(log.velocity) * np.linalg.norm(difference)
    return np.hypot(effort_part, velocity_part)


def noise_floor(signal: np.ndarray) -> np.ndarray:
    """Per-column std of white measurement noise on a smooth (T, J) signal: the second difference
    of white noise of std s has std s sqrt(6); the smooth part's is negligible at high rates."""
    d2 = np.diff(signal, n=2, axis=0)
    return np.std(d2, axis=0) / np.sqrt(6.0)
