"""The actuator model of `omx_lib.sim.actuator` as a Warp kernel, so that the Warp backend runs the
actuator and the physics of every substep of a control step in one CUDA graph (the torch
`ActuatorModel` between single-substep graphs cost 42 % of the post-training env's rate on an
H100). The torch model stays the reference: tests/test_actuator.py checks that both agree.
"""

from __future__ import annotations

import torch

from omx_lib.sim.actuator import ActuatorModel

_KERNELS: dict[str, object] = {}


def _kernels() -> dict[str, object]:
    """The two kernels, built on first use (importing warp is slow and only the Warp backend needs it)."""
    if _KERNELS:
        return _KERNELS
    import warp as wp

    @wp.kernel
    def actuator_torque(
        target_new: wp.array2d(dtype=float),
        target_old: wp.array2d(dtype=float),
        delay: wp.array(dtype=int),
        substep: int,
        qpos: wp.array2d(dtype=float),
        qvel: wp.array2d(dtype=float),
        joint: wp.array2d(dtype=float),  # (13, 29): kp kd Y1 Y2 X1 X2 Fs Va Fd gain armature spring q0
        harmonics: wp.array(dtype=float),
        sin_nm: wp.array2d(dtype=float),
        cos_nm: wp.array2d(dtype=float),
        dt_s: float,
        ctrl: wp.array2d(dtype=float),
        clipped: wp.array(dtype=int),
    ):
        w, j = wp.tid()
        target = wp.where(delay[w] > substep, target_old[w, j], target_new[w, j])
        q = qpos[w, 7 + j]
        qdot = qvel[w, 6 + j]
        tau_c = joint[0, j] * (target - q) - joint[1, j] * qdot
        ceiling = wp.where(qdot * tau_c > 0.0, joint[2, j], joint[3, j])
        limit = ceiling * wp.clamp((joint[5, j] - wp.abs(qdot)) / (joint[5, j] - joint[4, j]), 0.0, 1.0)
        if wp.abs(tau_c) > limit:
            wp.atomic_max(clipped, w, 1)
        cap = joint[10, j] * wp.abs(qdot) / dt_s
        friction = wp.clamp(joint[6, j] * wp.tanh(qdot / joint[7, j]) + joint[8, j] * qdot, -cap, cap)
        tau = wp.clamp(tau_c, -limit, limit) * joint[9, j]
        # Warp: a variable changed inside a loop is declared through its type's constructor.
        periodic_sin = float(0.0)  # noqa: UP018
        periodic_cos = float(0.0)  # noqa: UP018
        for h in range(harmonics.shape[0]):
            angle = q * harmonics[h]
            periodic_sin += wp.sin(angle) * sin_nm[j, h]
            periodic_cos += wp.cos(angle) * cos_nm[j, h]
        tau += periodic_sin + periodic_cos + joint[11, j] * (q - joint[12, j])
        ctrl[w, j] = tau - friction

    @wp.kernel
    def count_clipped(clipped: wp.array(dtype=int), clipped_substeps: wp.array(dtype=float)):
        w = wp.tid()
        clipped_substeps[w] += float(clipped[w])
        clipped[w] = 0

    _KERNELS.update(torque=actuator_torque, count=count_clipped)
    return _KERNELS


class WarpActuator:
    """One `ActuatorModel`'s parameters as Warp arrays on its device; `launch` writes one substep's
    torques into ctrl and counts the worlds whose envelope clipped into the model's own
    `clipped_substeps` (the torch tensor, shared, so `reset_counts` and readers see it)."""

    def __init__(self, model: ActuatorModel, num_envs: int, wp_device: str) -> None:
        import warp as wp

        self._wp = wp
        self.model = model
        p = model.p
        ones = torch.ones_like(p.mu_s_nm)
        gain = p.torque_gain if p.torque_gain is not None else ones
        pos = p.position_torque
        spring, q0 = (pos.spring_nm_rad, pos.q0_rad) if pos is not None else (0 * ones, 0 * ones)
        rows = [model.kp, model.kd, p.tau_y1_nm, p.tau_y2_nm, p.v_x1_rad_s, p.v_x2_rad_s]
        rows += [p.mu_s_nm, p.v_act_rad_s, p.mu_d_nm_s_rad, gain, model.armature, spring, q0]
        device = model.clipped_substeps.device
        # The arrays are kept: a captured graph holds their addresses.
        self._joint = torch.stack([r.to(device, torch.float32) for r in rows]).contiguous()
        harmonics = pos.harmonics if pos is not None else torch.zeros(0)
        self._harmonics = harmonics.to(device, torch.float32).contiguous()
        empty = torch.zeros(29, 0)
        self._sin = (pos.sin_nm if pos is not None else empty).to(device, torch.float32).contiguous()
        self._cos = (pos.cos_nm if pos is not None else empty).to(device, torch.float32).contiguous()
        t = wp.from_torch
        self.joint, self.harmonics, self.sin_nm, self.cos_nm = t(self._joint), t(self._harmonics), t(self._sin), t(self._cos)
        self.clipped_substeps = t(model.clipped_substeps)
        self.num_envs = num_envs
        with wp.ScopedDevice(wp_device):
            self.clipped = wp.zeros(num_envs, dtype=int)

    def launch(self, target_new, target_old, delay, substep: int, qpos, qvel, ctrl) -> None:
        """ctrl = this substep's joint torques (N m) of every world (Warp arrays, the backend's)."""
        wp, k = self._wp, _kernels()
        inputs = [target_new, target_old, delay, substep, qpos, qvel, self.joint, self.harmonics, self.sin_nm, self.cos_nm]
        wp.launch(k["torque"], dim=(self.num_envs, 29), inputs=[*inputs, self.model.dt_s, ctrl, self.clipped])
        wp.launch(k["count"], dim=self.num_envs, inputs=[self.clipped, self.clipped_substeps])
