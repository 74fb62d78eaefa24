"""Observation, reward and termination terms of motion tracking (BeyondMimic's definitions with the
paper's weights). Each term is a small function of a `TrackingFrame`; units are in the names."""

from __future__ import annotations

from dataclasses import dataclass, field

import torch

from omx_lib.sim.backends import RobotState
from omx_lib.sim.tmath import quat_apply, quat_apply_inverse, quat_conj, quat_error_magnitude, quat_mul, rot6d, yaw_quat

GRAVITY_W = (0.0, 0.0, -1.0)


@dataclass
class Reference:
    """Reference motion state of every world at the current step (MuJoCo body order)."""

    joint_pos: torch.Tensor  # (N, 29) rad
    joint_vel: torch.Tensor  # (N, 29) rad/s
    body_pos_w: torch.Tensor  # (N, B, 3)
    body_quat_w: torch.Tensor  # (N, B, 4)
    body_lin_vel_w: torch.Tensor  # (N, B, 3)
    body_ang_vel_w: torch.Tensor  # (N, B, 3)


@dataclass
class TrackingFrame:
    robot: RobotState
    ref: Reference
    anchor: int  # body index of the anchor (torso)
    tracked: torch.Tensor  # body indices of the tracked bodies
    end_effectors: torch.Tensor  # body indices of feet and hands
    _relative: tuple[torch.Tensor, torch.Tensor] | None = field(default=None, repr=False)

    def robot_anchor(self) -> tuple[torch.Tensor, torch.Tensor]:
        return self.robot.body_pos_w[:, self.anchor], self.robot.body_quat_w[:, self.anchor]

    def ref_anchor(self) -> tuple[torch.Tensor, torch.Tensor]:
        return self.ref.body_pos_w[:, self.anchor], self.ref.body_quat_w[:, self.anchor]

    def ref_bodies_relative(self) -> tuple[torch.Tensor, torch.Tensor]:
        """Reference body poses moved so that the reference anchor sits on the robot anchor in x, y
        and heading (z and tilt stay the reference's), as BeyondMimic aligns them. Computed once."""
        if self._relative is None:
            self._relative = self._align_reference()
        return self._relative

    def _align_reference(self) -> tuple[torch.Tensor, torch.Tensor]:
        robot_pos, robot_quat = self.robot_anchor()
        ref_pos, ref_quat = self.ref_anchor()
        delta_pos = torch.cat([robot_pos[:, :2], ref_pos[:, 2:]], dim=-1)
        delta_yaw = yaw_quat(quat_mul(robot_quat, quat_conj(ref_quat)))
        n_bodies = self.ref.body_pos_w.shape[1]
        yaw_b = delta_yaw[:, None].expand(-1, n_bodies, -1)
        pos = delta_pos[:, None] + quat_apply(yaw_b, self.ref.body_pos_w - ref_pos[:, None])
        quat = quat_mul(yaw_b, self.ref.body_quat_w)
        return pos, quat


# ---- rewards ---------------------------------------------------------------------------------


def anchor_pos_exp(f: TrackingFrame, sigma_m: float) -> torch.Tensor:
    """exp(-|p_ref - p|^2 / sigma^2) of the anchor, world frame."""
    err = torch.sum((f.ref_anchor()[0] - f.robot_anchor()[0]) ** 2, dim=-1)
    return torch.exp(-err / sigma_m**2)


def anchor_ori_exp(f: TrackingFrame, sigma_rad: float) -> torch.Tensor:
    err = quat_error_magnitude(f.ref_anchor()[1], f.robot_anchor()[1]) ** 2
    return torch.exp(-err / sigma_rad**2)


def body_pos_exp(f: TrackingFrame, sigma_m: float) -> torch.Tensor:
    """Mean over tracked bodies of the squared position error to the anchor-aligned reference."""
    ref_pos, _ = f.ref_bodies_relative()
    err = torch.sum((ref_pos[:, f.tracked] - f.robot.body_pos_w[:, f.tracked]) ** 2, dim=-1)
    return torch.exp(-err.mean(-1) / sigma_m**2)


def body_ori_exp(f: TrackingFrame, sigma_rad: float) -> torch.Tensor:
    _, ref_quat = f.ref_bodies_relative()
    err = quat_error_magnitude(ref_quat[:, f.tracked], f.robot.body_quat_w[:, f.tracked]) ** 2
    return torch.exp(-err.mean(-1) / sigma_rad**2)


def body_lin_vel_exp(f: TrackingFrame, sigma_m_s: float) -> torch.Tensor:
    err = torch.sum((f.ref.body_lin_vel_w[:, f.tracked] - f.robot.body_lin_vel_w[:, f.tracked]) ** 2, dim=-1)
    return torch.exp(-err.mean(-1) / sigma_m_s**2)


def body_ang_vel_exp(f: TrackingFrame, sigma_rad_s: float) -> torch.Tensor:
    err = torch.sum((f.ref.body_ang_vel_w[:, f.tracked] - f.robot.body_ang_vel_w[:, f.tracked]) ** 2, dim=-1)
    return torch.exp(-err.mean(-1) / sigma_rad_s**2)


def action_rate_l2(action: torch.Tensor, prev_action: torch.Tensor) -> torch.Tensor:
    return torch.sum((action - prev_action) ** 2, dim=-1)


def joint_limit_violation_rad(joint_pos: torch.Tensor, lower: torch.Tensor, upper: torch.Tensor) -> torch.Tensor:
    """Sum over joints of how far (rad) each is outside [lower, upper]."""
    return torch.sum((joint_pos - upper).clamp_min(0.0) + (lower - joint_pos).clamp_min(0.0), dim=-1)


def undesired_contacts(contact_force_n: torch.Tensor, penalized: torch.Tensor, threshold_n: float) -> torch.Tensor:
    """Number of penalized bodies pressed by more than threshold_n (N)."""
    return torch.sum((contact_force_n[:, penalized] > threshold_n).float(), dim=-1)


def negative_power_penalty(torque_nm: torch.Tensor, joint_vel: torch.Tensor, deadband_w: float, norm_w: float) -> torch.Tensor:
    """sum_j (max(0, -tau_j qdot_j - deadband) / norm)^2 over the given joints: braking power (W)
    beyond the deadband (the paper's knee negative-power penalty)."""
    excess = (-(torque_nm * joint_vel) - deadband_w).clamp_min(0.0)
    return torch.sum((excess / norm_w) ** 2, dim=-1)


# ---- terminations ----------------------------------------------------------------------------


def anchor_z_error_m(f: TrackingFrame) -> torch.Tensor:
    return (f.ref_anchor()[0][:, 2] - f.robot_anchor()[0][:, 2]).abs()


def anchor_gravity_error(f: TrackingFrame) -> torch.Tensor:
    """|g_ref,z - g_z| of the unit gravity vector in the anchor frame (BeyondMimic's bad_anchor_ori)."""
    g = torch.tensor(GRAVITY_W, device=f.robot.qpos.device).expand(f.robot.qpos.shape[0], 3)
    return (quat_apply_inverse(f.ref_anchor()[1], g)[:, 2] - quat_apply_inverse(f.robot_anchor()[1], g)[:, 2]).abs()


def end_effector_z_error_m(f: TrackingFrame) -> torch.Tensor:
    """Largest |z_ref - z| over feet and hands, against the anchor-aligned reference."""
    ref_pos, _ = f.ref_bodies_relative()
    return (ref_pos[:, f.end_effectors, 2] - f.robot.body_pos_w[:, f.end_effectors, 2]).abs().max(dim=-1).values


# ---- observations ----------------------------------------------------------------------------


def anchor_pos_b(f: TrackingFrame) -> torch.Tensor:
    """Reference anchor position in the robot anchor frame (m)."""
    robot_pos, robot_quat = f.robot_anchor()
    return quat_apply_inverse(robot_quat, f.ref_anchor()[0] - robot_pos)


def anchor_ori_b(f: TrackingFrame) -> torch.Tensor:
    """6D rotation of the reference anchor in the robot anchor frame."""
    return rot6d(quat_mul(quat_conj(f.robot_anchor()[1]), f.ref_anchor()[1]))


def base_lin_vel_b(f: TrackingFrame) -> torch.Tensor:
    """Pelvis linear velocity in the pelvis frame (m/s), what an IMU-based estimator gives."""
    return quat_apply_inverse(f.robot.body_quat_w[:, 0], f.robot.body_lin_vel_w[:, 0])


def base_ang_vel_b(f: TrackingFrame) -> torch.Tensor:
    return quat_apply_inverse(f.robot.body_quat_w[:, 0], f.robot.body_ang_vel_w[:, 0])


def body_pos_anchor_b(f: TrackingFrame) -> torch.Tensor:
    """Tracked body positions in the robot anchor frame (privileged), flattened."""
    robot_pos, robot_quat = f.robot_anchor()
    n = f.tracked.shape[0]
    rel = f.robot.body_pos_w[:, f.tracked] - robot_pos[:, None]
    return quat_apply_inverse(robot_quat[:, None].expand(-1, n, -1), rel).reshape(rel.shape[0], -1)


def body_ori_anchor_b(f: TrackingFrame) -> torch.Tensor:
    robot_quat = f.robot_anchor()[1]
    n = f.tracked.shape[0]
    rel = quat_mul(quat_conj(robot_quat)[:, None].expand(-1, n, -1), f.robot.body_quat_w[:, f.tracked])
    return rot6d(rel).reshape(rel.shape[0], -1)
