"""The true plant of system identification: the nominal actuator model plus per-joint effects.

Synthetic logs are generated through it (`omx_lib.sysid.benchlog`), and the identified effects are
replayed through it (`omx_lib.sysid.replay`).

Effects the nominal model does not declare (parameters per joint, 0 = absent):

| effect | parameter | true plant |
|---|---|---|
| torque gain error | `torque_gain` | tau_applied = (1 + g) tau |
| extra Coulomb + viscous friction | `coulomb_nm`, `viscous_nm_s_rad` | tau -= Fc tanh(qdot / 0.01) + Fv qdot |
| command delay | `delay_samples` | the PD target acts `d` samples late |
| armature error | `armature_kg_m2` | added rotor inertia |
| encoder bias | `encoder_bias_rad` | q_measured = q + b |
| backlash / deadband | `backlash_rad` | the PD sees q through a play of +-b/2 |
| lower torque ceiling | `torque_ceiling_scale` | the envelope scaled by (1 - s) |
| position-dependent spring (outside the library) | `spring_nm_rad` | tau -= k (q - q0) |
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np
import torch

from omx_lib.robot import g1
from omx_lib.robot.model import g1_spec
from omx_lib.sim.actuator import ActuatorParams, friction_torque_nm, stop_cap_nm, torque_limit_nm

JOINT_GROUPS: dict[str, tuple[str, ...]] = {
    "left_leg": tuple(j for j in g1.JOINT_NAMES if j.startswith("left_") and ("hip" in j or "knee" in j or "ankle" in j)),
    "right_leg": tuple(j for j in g1.JOINT_NAMES if j.startswith("right_") and ("hip" in j or "knee" in j or "ankle" in j)),
    "waist": tuple(j for j in g1.JOINT_NAMES if j.startswith("waist")),
    "left_arm": tuple(j for j in g1.JOINT_NAMES if j.startswith("left_") and ("shoulder" in j or "elbow" in j or "wrist" in j)),
    "right_arm": tuple(j for j in g1.JOINT_NAMES if j.startswith("right_") and ("shoulder" in j or "elbow" in j or "wrist" in j)),
    "all": g1.JOINT_NAMES,
}


@dataclass(frozen=True)
class Effects:
    """Per-joint deviations of the true plant from the nominal model (dict joint -> value; absent = 0)."""

    torque_gain: dict[str, float] = field(default_factory=dict)
    coulomb_nm: dict[str, float] = field(default_factory=dict)
    viscous_nm_s_rad: dict[str, float] = field(default_factory=dict)
    delay_samples: int = 0
    armature_kg_m2: dict[str, float] = field(default_factory=dict)
    encoder_bias_rad: dict[str, float] = field(default_factory=dict)
    backlash_rad: dict[str, float] = field(default_factory=dict)
    torque_ceiling_scale: dict[str, float] = field(default_factory=dict)
    spring_nm_rad: dict[str, float] = field(default_factory=dict)
    # Out-of-library: a cogging torque A sin(n q), A = cogging_nm, n = cogging_periods (per rad of joint angle).
    cogging_nm: dict[str, float] = field(default_factory=dict)
    cogging_periods: dict[str, float] = field(default_factory=dict)

    def vector(self, name: str) -> np.ndarray:
        values = getattr(self, name)
        return np.array([values.get(j, 0.0) for j in g1.JOINT_NAMES])


def fixed_base_model(rate_hz: float, armature_extra: np.ndarray) -> mujoco.MjModel:
    """The hoisted G1: pelvis welded to the world, torque motors, physics at the log rate."""
    spec = g1_spec(floor=False, torque_actuators=True)
    spec.delete(spec.joint("floating_base_joint"))
    spec.option.timestep = 1.0 / rate_hz
    for name, extra in zip(g1.JOINT_NAMES, armature_extra, strict=True):
        spec.joint(name).armature = float(spec.joint(name).armature + extra)
    return spec.compile()


def true_torque(
    effects: Effects,
    params: ActuatorParams,
    target: np.ndarray,
    q: np.ndarray,
    qdot: np.ndarray,
    dt_s: float,
    kp: np.ndarray,
    kd: np.ndarray,
) -> np.ndarray:
    """The true plant's joint torque for one step (nominal actuator model + the effects) under the PD
    gains `kp` (N m/rad) and `kd` (N m s/rad) per joint, (29,)."""
    q_seen = q.copy()
    play = 0.5 * effects.vector("backlash_rad")
    # A deadband of +-play between motor and joint: inside it the motor's PD sees no error.
    err = target - q_seen
    err = np.sign(err) * np.maximum(np.abs(err) - play, 0.0)
    tau_c = kp * err - kd * qdot
    t = torch.from_numpy
    limit = torque_limit_nm(t(qdot).float(), t(tau_c).float(), params).double().numpy()
    limit *= 1.0 - effects.vector("torque_ceiling_scale")
    tau = np.clip(tau_c, -limit, limit) * (1.0 + effects.vector("torque_gain"))
    cap = stop_cap_nm(t(qdot).float(), t(g1.ARMATURE).float(), dt_s).double().numpy()
    friction = np.clip(friction_torque_nm(t(qdot).float(), params).double().numpy(), -cap, cap)
    extra = effects.vector("coulomb_nm") * np.tanh(qdot / 0.01) + effects.vector("viscous_nm_s_rad") * qdot
    extra = np.clip(extra, -cap, cap)
    spring = effects.vector("spring_nm_rad") * (q - g1.DEFAULT_JOINT_POS)
    cogging = effects.vector("cogging_nm") * np.sin(effects.vector("cogging_periods") * q)
    return tau - friction - extra - spring + cogging
