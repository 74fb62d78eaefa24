"""Actuator model of the paper's appendix ("Actuator Modeling"): PD torque, torque-speed envelope,
Coulomb + viscous friction, per joint from the joint-to-motor table.

    tau_c = kp (q_tar - q) - kd qdot
    L     = Y1 while motoring (qdot * tau_c > 0), else Y2 (braking, and at qdot = 0),
            flat up to |qdot| = X1, then falling linearly to 0 at X2
    tau   = clip(tau_c, -L, L) - Fs tanh(qdot / Va) - Fd qdot

Ankles and waist roll/pitch are driven by two 5020 motors through a linkage taken at a 1:1
nominal ratio (as mjlab/BeyondMimic do for armature and gains): the joint sees twice one motor's
torque ceilings and friction, and the motor's speed breakpoints. The armature is part of the
MuJoCo model (`omx_lib.robot.model`), not of this function.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from omx_lib.robot import g1


@dataclass(frozen=True)
class ActuatorParams:
    """Per-joint parameters, (29,) tensors in MuJoCo joint order."""

    tau_y1_nm: torch.Tensor
    tau_y2_nm: torch.Tensor
    v_x1_rad_s: torch.Tensor
    v_x2_rad_s: torch.Tensor
    mu_s_nm: torch.Tensor
    v_act_rad_s: torch.Tensor
    mu_d_nm_s_rad: torch.Tensor

    @staticmethod
    def g1_nominal(device: torch.device | str = "cpu") -> ActuatorParams:
        def per_joint(attr: str, scaled: bool) -> torch.Tensor:
            values = [getattr(g1.motor_of(j), attr) * (g1.motors_per_joint(j) if scaled else 1) for j in g1.JOINT_NAMES]
            return torch.tensor(values, dtype=torch.float32, device=device)

        return ActuatorParams(
            tau_y1_nm=per_joint("tau_y1_nm", True),
            tau_y2_nm=per_joint("tau_y2_nm", True),
            v_x1_rad_s=per_joint("v_x1_rad_s", False),
            v_x2_rad_s=per_joint("v_x2_rad_s", False),
            mu_s_nm=per_joint("mu_s_nm", True),
            v_act_rad_s=per_joint("v_act_rad_s", False),
            mu_d_nm_s_rad=per_joint("mu_d_nm_s_rad", True),
        )


def torque_limit_nm(qdot: torch.Tensor, tau_c: torch.Tensor, p: ActuatorParams) -> torch.Tensor:
    """Envelope L(qdot, tau_c) >= 0: Y1 motoring, Y2 braking or at rest, tapered from X1 to X2."""
    motoring = qdot * tau_c > 0
    ceiling = torch.where(motoring, p.tau_y1_nm, p.tau_y2_nm)
    taper = ((p.v_x2_rad_s - qdot.abs()) / (p.v_x2_rad_s - p.v_x1_rad_s)).clamp(0.0, 1.0)
    return ceiling * taper


def friction_torque_nm(qdot: torch.Tensor, p: ActuatorParams) -> torch.Tensor:
    """Coulomb (tanh-smoothed) plus viscous friction, opposing qdot."""
    return p.mu_s_nm * torch.tanh(qdot / p.v_act_rad_s) + p.mu_d_nm_s_rad * qdot


def joint_torque_nm(
    q_target: torch.Tensor, q: torch.Tensor, qdot: torch.Tensor, kp: torch.Tensor, kd: torch.Tensor, p: ActuatorParams
) -> torch.Tensor:
    """Torque the actuator applies to the joint for one physics substep."""
    tau_c = kp * (q_target - q) - kd * qdot
    limit = torque_limit_nm(qdot, tau_c, p)
    return torch.clamp(tau_c, -limit, limit) - friction_torque_nm(qdot, p)
