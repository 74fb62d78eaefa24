"""Actuator model of the paper's appendix ("Actuator Modeling"): PD torque, torque-speed envelope,
Coulomb + viscous friction, per joint from the joint-to-motor table.

    tau_c = kp (q_tar - q) - kd qdot
    L     = Y1 while motoring (qdot * tau_c > 0), else Y2 (braking, and at qdot = 0),
            flat up to |qdot| = X1, then falling linearly to 0 at X2
    tau   = clip(tau_c, -L, L) - Fs tanh(qdot / Va) - Fd qdot

Near qdot = 0 the tanh term is a damper of Fs / Va = 60-240 N m s/rad, far stiffer than an
explicit 5 ms step can integrate on joints whose inertia is mostly the motor armature (it flips
the velocity's sign every substep: chatter, measured in tests/test_actuator.py). `ActuatorModel`
therefore caps the friction torque at what stops the armature within one substep,
|tau_f| <= I_arm |qdot| / dt: friction can bring a joint to rest but never reverse it.

Ankles and waist roll/pitch are driven by two 5020 motors through a linkage taken at a 1:1
nominal ratio (as mjlab/BeyondMimic do for armature and gains): the joint sees twice one motor's
torque ceilings and friction, and the motor's speed breakpoints. The armature is part of the
MuJoCo model (`omx_lib.robot.model`; an identified one replaces it there), not of this function.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import torch

from omx_lib.robot import g1


@dataclass(frozen=True)
class PositionTorque:
    """A torque that depends on each joint's angle alone, added to the applied torque: an effect the
    paper's model lacks that system identification proposed (e.g. cogging),
    tau(q) = sum_n a_n sin(n q) + b_n cos(n q) + k (q - q0)."""

    harmonics: torch.Tensor  # (H,) periods per rad of joint angle
    sin_nm: torch.Tensor  # (29, H) a_n
    cos_nm: torch.Tensor  # (29, H) b_n
    spring_nm_rad: torch.Tensor  # (29,) k
    q0_rad: torch.Tensor  # (29,) the default pose

    def torque_nm(self, q: torch.Tensor) -> torch.Tensor:
        angle = q[..., None] * self.harmonics
        periodic = (torch.sin(angle) * self.sin_nm).sum(-1) + (torch.cos(angle) * self.cos_nm).sum(-1)
        return periodic + self.spring_nm_rad * (q - self.q0_rad)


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
    torque_gain: torch.Tensor | None = None  # applied / commanded torque (identified models; None = 1)
    # Reflected rotor inertia (kg m^2) where it differs from the robot model's (identified models).
    armature_kg_m2: torch.Tensor | None = None
    position_torque: PositionTorque | None = None  # adopted proposed effects (identified models)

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


def stop_cap_nm(qdot: torch.Tensor, armature: torch.Tensor, dt_s: float) -> torch.Tensor:
    """Largest friction torque that does not reverse qdot within one step of dt_s for inertia `armature`."""
    return armature * qdot.abs() / dt_s


class ActuatorModel:
    """The per-substep torque of every world's joints, for the physics backends; counts the
    substeps in which the envelope clipped the PD torque of some joint (per world)."""

    def __init__(self, p: ActuatorParams, num_envs: int, dt_s: float, device: torch.device | str = "cpu") -> None:
        self.p = p
        self.kp = torch.tensor(g1.KP, dtype=torch.float32, device=device)
        self.kd = torch.tensor(g1.KD, dtype=torch.float32, device=device)
        self.armature = torch.tensor(g1.ARMATURE, dtype=torch.float32, device=device)
        if p.armature_kg_m2 is not None:
            self.armature = p.armature_kg_m2.to(device)
        self.dt_s = dt_s
        self.clipped_substeps = torch.zeros(num_envs, device=device)
        self.substeps = 0

    def __call__(self, q_target: torch.Tensor, q: torch.Tensor, qdot: torch.Tensor) -> torch.Tensor:
        tau_c = self.kp * (q_target - q) - self.kd * qdot
        limit = torque_limit_nm(qdot, tau_c, self.p)
        self.clipped_substeps += (tau_c.abs() > limit).any(-1).float()
        self.substeps += 1
        cap = stop_cap_nm(qdot, self.armature, self.dt_s)
        friction = torch.clamp(friction_torque_nm(qdot, self.p), -cap, cap)
        tau = torch.clamp(tau_c, -limit, limit)
        if self.p.torque_gain is not None:
            tau = tau * self.p.torque_gain
        if self.p.position_torque is not None:
            tau = tau + self.p.position_torque.torque_nm(q)
        return tau - friction

    def reset_counts(self) -> None:
        self.clipped_substeps.zero_()
        self.substeps = 0


def identified_params(
    records: list[dict], device: torch.device | str = "cpu", proposed: bool = False
) -> tuple[ActuatorParams, float]:
    """The nominal parameters with the accepted effects of `models/actuator/identified.yaml`'s logs
    folded in, and the identified command delay (ms). Friction adds to Fs and Fd, a ceiling scale
    multiplies Y1 and Y2, a gain error scales the applied torque, an armature error adds to the
    joint's armature (the physics backends put it into the model); encoder bias and backlash are
    sensor/transmission effects the simulated actuator does not take. With `proposed`, the proposed
    new effects that are lookups in the joint angle (`position_lookup`) are added too (`PositionTorque`)."""
    p = ActuatorParams.g1_nominal(device)
    fields = {k: getattr(p, k).clone() for k in ("tau_y1_nm", "tau_y2_nm", "mu_s_nm", "mu_d_nm_s_rad")}
    gain = torch.ones_like(p.mu_s_nm)
    armature = torch.tensor(g1.ARMATURE, dtype=torch.float32, device=device)
    delay_ms = 0.0
    for record in records:
        rate_hz = float(record.get("control_rate_hz", 500.0))
        for e in record["accepted_effects"]:
            j = g1.JOINT_NAMES.index(e["joint"]) if e["joint"] else None
            v = e["params"]
            if e["effect"] == "friction":
                fields["mu_s_nm"][j] += v["Fc_nm"]
                fields["mu_d_nm_s_rad"][j] += v["Fv_nm_s_rad"]
            elif e["effect"] == "torque_ceiling":
                fields["tau_y1_nm"][j] *= 1 - v["s"]
                fields["tau_y2_nm"][j] *= 1 - v["s"]
            elif e["effect"] == "torque_gain":
                gain[j] *= 1 + v["g"]
            elif e["effect"] == "armature":
                armature[j] += v["dI_kg_m2"]
            elif e["effect"] == "delay":
                delay_ms = max(delay_ms, 1000.0 * v["d_samples"] / rate_hz)
    adopted = [e for _, e, is_lookup in proposed_effects(records) if is_lookup] if proposed else []
    lookups = [(g1.JOINT_NAMES.index(e["joint"]), e["position_lookup"]) for e in adopted]
    position = _position_torque(lookups, device) if lookups else None
    return replace(p, **fields, torque_gain=gain, armature_kg_m2=armature, position_torque=position), delay_ms


def proposed_effects(records: list[dict]) -> list[tuple[str, dict, bool]]:
    """(log, effect, adopted) of each proposed new effect of `identified.yaml`'s log records: adopted
    when it is a lookup in the joint angle, the one kind the simulated actuator can take."""
    return [(r["log"], e, bool(e.get("position_lookup"))) for r in records for e in r.get("proposed_effects", [])]


def _position_torque(lookups: list[tuple[int, dict]], device: torch.device | str) -> PositionTorque:
    """Per-joint lookups ({"harmonics", "sin_nm", "cos_nm", "spring_nm_rad"}) summed into one `PositionTorque`."""
    harmonics = sorted({n for _, lookup in lookups for n in lookup["harmonics"]})
    sin_nm, cos_nm, spring = (torch.zeros(29, len(harmonics)), torch.zeros(29, len(harmonics)), torch.zeros(29))
    for j, lookup in lookups:
        for n, a, b in zip(lookup["harmonics"], lookup["sin_nm"], lookup["cos_nm"], strict=True):
            sin_nm[j, harmonics.index(n)] += a
            cos_nm[j, harmonics.index(n)] += b
        spring[j] += lookup["spring_nm_rad"]
    as_device = lambda x: x.to(device=device, dtype=torch.float32)  # noqa: E731
    return PositionTorque(
        as_device(torch.tensor(harmonics, dtype=torch.float32)), as_device(sin_nm), as_device(cos_nm), as_device(spring),
        as_device(torch.tensor(g1.DEFAULT_JOINT_POS)),
    )  # fmt: skip
