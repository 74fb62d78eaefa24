"""Replay of a hoisted (fixed-base) log through the nominal model, and its residuals.

- `replay_fixed_base`: open loop, the logged PD targets drive the nominal actuator model on the
  fixed-base G1 from the first measured state; residual = measured - simulated, per joint.
- `noise_floor`: per-joint white-noise level of a measured signal, estimated from the data alone
  (second differences of a smooth signal are dominated by its noise: std(d2) / sqrt(6)).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from omx_lib.sim.actuator import ActuatorParams
from omx_lib.sysid.benchlog import Effects, fixed_base_model, true_torque
from omx_lib.sysid.mcap_log import JointLog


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


def replay_fixed_base(log: JointLog, params: ActuatorParams, effects: Effects | None = None) -> Residuals:
    """Simulate the log's commands through the model (nominal, or with `effects` added) and
    return the residuals against the measurements."""
    if log.base_mode != "fixed":
        raise ValueError(f"open-loop replay needs a fixed-base (hoisted) log, this one is '{log.base_mode}'")
    effects = effects or Effects()
    model = fixed_base_model(log.control_rate_hz, effects.vector("armature_kg_m2"))
    data = mujoco.MjData(model)
    bias = effects.vector("encoder_bias_rad")
    data.qpos[:] = log.position[0] - bias
    data.qvel[:] = log.velocity[0]
    mujoco.mj_forward(model, data)
    dt = 1.0 / log.control_rate_hz
    n = log.num_samples
    q, qd, tau = np.zeros((n, model.nq)), np.zeros((n, model.nv)), np.zeros((n, model.nu))
    for k in range(n):
        q[k], qd[k] = data.qpos, data.qvel
        active = log.command_position[max(k - effects.delay_samples, 0)].astype(np.float64)
        tau[k] = true_torque(effects, params, active, data.qpos.copy(), data.qvel.copy(), dt)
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


def noise_floor(signal: np.ndarray) -> np.ndarray:
    """Per-column std of white measurement noise on a smooth (T, J) signal: the second difference
    of white noise of std s has std s sqrt(6); the smooth part's is negligible at high rates."""
    d2 = np.diff(signal, n=2, axis=0)
    return np.std(d2, axis=0) / np.sqrt(6.0)
