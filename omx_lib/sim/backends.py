"""Physics backends of the tracking environment: one interface, torch tensors in and out.

- `BatchBackend`: `mujoco.batch.Batch` on the CPU (threaded, live numpy views of the state rows).
- `WarpBackend`: `mujoco_warp` on a GPU (or, slowly, Warp's CPU device), the physics substeps of one
  control step captured in a CUDA graph, the actuator model's kernel (`omx_lib.sim.actuator_warp`)
  inside it when the actuators are torque motors driven by an `ActuatorModel`.

The environment only sees `PhysicsBackend`: it writes PD targets and per-world randomization and
reads the robot state; which backend runs is a config choice.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import mujoco
import numpy as np
import torch

from omx_lib.sim.actuator import ActuatorModel
from omx_lib.sim.actuator_warp import WarpActuator


@dataclass
class RobotState:
    """Robot state of every world, float32 on the backend's device; bodies in MuJoCo order, world excluded."""

    qpos: torch.Tensor  # (N, 7 + 29): root pos (m), root quat (w, x, y, z), joints (rad)
    qvel: torch.Tensor  # (N, 6 + 29): root lin vel (world, m/s), root ang vel (body frame, rad/s), joints
    body_pos_w: torch.Tensor  # (N, B, 3) m
    body_quat_w: torch.Tensor  # (N, B, 4)
    body_lin_vel_w: torch.Tensor  # (N, B, 3) m/s, of the body origin
    body_ang_vel_w: torch.Tensor  # (N, B, 3) rad/s
    contact_force_n: torch.Tensor  # (N, B) magnitude of the external contact force on each body (N)
    joint_torque_nm: torch.Tensor  # (N, 29) actuator torque on each joint in the last substep


# (q_target, q, qdot) -> joint torque (N m), all (N, 29) float32: an actuator model evaluated
# every physics substep; the model's actuators are then torque motors (ctrl = torque).
TorqueModel = Callable[[torch.Tensor, torch.Tensor, torch.Tensor], torch.Tensor]


class PhysicsBackend(Protocol):
    model: mujoco.MjModel
    num_envs: int
    device: torch.device

    def step(
        self, target_new: torch.Tensor, target_old: torch.Tensor, delay_substeps: torch.Tensor, substeps: int
    ) -> torch.Tensor:
        """Advance `substeps` physics steps; world i holds `target_old` for its first delay_substeps[i]
        substeps, then `target_new` (PD joint targets, rad). Returns the (N,) mask of worlds whose
        physics diverged (NaN/inf, or MuJoCo's own reset after an unstable step)."""

    def state(self) -> RobotState: ...

    def set_state(self, mask: torch.Tensor, qpos: torch.Tensor, qvel: torch.Tensor) -> None:
        """Worlds where the (N,) mask is set take rows of the (N, nq) qpos and (N, nv) qvel; their
        kinematics and body velocities are recomputed (contact forces are left to the next step)."""

    def set_friction(self, env_ids: torch.Tensor, geom_ids: list[int], friction: torch.Tensor) -> None:
        """Sliding friction coefficient of the given geoms in the given worlds (one value per world)."""

    def set_body_com(self, env_ids: torch.Tensor, body_id: int, com_local: torch.Tensor) -> None:
        """Local centre-of-mass position (m) of one body in the given worlds."""

    def set_contact_damping_ratio(self, env_ids: torch.Tensor, damping_ratio: torch.Tensor) -> None:
        """Contact damping ratio (solref) of every geom of the given worlds: below 1 contacts bounce."""


def _origin_velocity(cvel: torch.Tensor, xpos: torch.Tensor, subtree_com_root: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(angular, linear) velocity of each body origin from MuJoCo's com-based cvel = [ang, lin] at
    the root subtree's centre of mass: v = v_c + w x (x - c)."""
    ang = cvel[..., :3]
    offset = xpos - subtree_com_root[..., None, :]
    return ang, cvel[..., 3:] + torch.cross(ang, offset, dim=-1)


class BatchBackend:
    """MuJoCo 4.0's threaded `mujoco.batch.Batch`, on the CPU."""

    def __init__(self, model: mujoco.MjModel, num_envs: int, nthread: int = 0, torque_model: TorqueModel | None = None) -> None:
        from mujoco.batch import Batch

        self.model = model
        self.torque_model = torque_model
        self.num_envs = num_envs
        self.device = torch.device("cpu")
        self.batch = Batch(model, nsim=num_envs, nthread=nthread or 2, persistent=True)
        b = self.batch
        self._qpos, self._qvel, self._ctrl = b.bind("qpos"), b.bind("qvel"), b.bind("ctrl")
        self._xpos, self._xquat, self._cvel = b.bind("xpos"), b.bind("xquat"), b.bind("cvel")
        self._subtree_com, self._cfrc_ext = b.bind("subtree_com"), b.bind("cfrc_ext")
        self._time, self._actuator_force = b.bind("time"), b.bind("actuator_force")
        self._friction = b.expand("geom_friction")
        self._ipos = b.expand("body_ipos")
        self._solref = b.expand("geom_solref")
        self._qpos[:] = model.qpos0
        b.forward(stage=mujoco.mjtStage.mjSTAGE_VEL)
        # Float64 torch views of the live state rows: state() converts in torch, ~2x numpy's time
        # at 64 worlds, same float32 values. Some views are read-only: torch warns, and they are only read.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            self._state_t = {
                k: torch.from_numpy(getattr(self, f"_{k}"))
                for k in ("qpos", "qvel", "xpos", "xquat", "cvel", "subtree_com", "cfrc_ext", "actuator_force")
            }

    def step(
        self, target_new: torch.Tensor, target_old: torch.Tensor, delay_substeps: torch.Tensor, substeps: int
    ) -> torch.Tensor:
        from mujoco.batch import SimulationError

        new, old = target_new.double().numpy(), target_old.double().numpy()
        delay = delay_substeps.numpy()
        expected_time = self._time.copy() + substeps * self.model.opt.timestep
        failed = np.zeros(self.num_envs, dtype=bool)
        # Without delays or a torque model one call runs all substeps; otherwise one call each.
        one_call = not delay.any() and self.torque_model is None
        chunks = [(substeps, None)] if one_call else [(1, s) for s in range(substeps)]
        for i, (nstep, s) in enumerate(chunks):
            target = new if s is None else np.where((delay > s)[:, None], old, new)
            if self.torque_model is not None:
                q = torch.from_numpy(self._qpos[:, 7:].astype(np.float32))
                qdot = torch.from_numpy(self._qvel[:, 6:].astype(np.float32))
                target = self.torque_model(torch.from_numpy(target.astype(np.float32)), q, qdot).double().numpy()
            self._ctrl[:] = target
            # Only the last call computes the derived fields that state() reads.
            stage = mujoco.mjtStage.mjSTAGE_VEL if i == len(chunks) - 1 else mujoco.mjtStage.mjSTAGE_NONE
            try:
                self.batch.step(nstep=nstep, stage=stage)
            except SimulationError as e:
                failed[e.ids] = True
        # MuJoCo resets a world's data (time included) when its state blows up: the clock shows it.
        reset_by_mujoco = np.abs(self._time - expected_time) > 0.5 * self.model.opt.timestep
        finite = np.isfinite(self._qpos).all(-1) & np.isfinite(self._qvel).all(-1)
        return torch.from_numpy(failed | reset_by_mujoco | ~finite)

    def state(self) -> RobotState:
        t = self._state_t
        ang, lin = _origin_velocity(t["cvel"][:, 1:], t["xpos"][:, 1:], t["subtree_com"][:, 1])
        return RobotState(
            qpos=t["qpos"].float(),
            qvel=t["qvel"].float(),
            body_pos_w=t["xpos"][:, 1:].float(),
            body_quat_w=t["xquat"][:, 1:].float(),
            body_lin_vel_w=lin.float(),
            body_ang_vel_w=ang.float(),
            contact_force_n=torch.linalg.vector_norm(t["cfrc_ext"][:, 1:, 3:], dim=-1).float(),
            joint_torque_nm=t["actuator_force"].float(),
        )

    def set_state(self, mask: torch.Tensor, qpos: torch.Tensor, qvel: torch.Tensor) -> None:
        ids = mask.numpy().nonzero()[0]
        if not ids.size:
            return
        self._qpos[ids] = qpos[ids].double().numpy()
        self._qvel[ids] = qvel[ids].double().numpy()
        self.batch.forward(ids=ids, stage=mujoco.mjtStage.mjSTAGE_VEL)

    def set_friction(self, env_ids: torch.Tensor, geom_ids: list[int], friction: torch.Tensor) -> None:
        self._friction[np.ix_(env_ids.numpy(), geom_ids, [0])] = friction.double().numpy()[:, None, None]

    def set_body_com(self, env_ids: torch.Tensor, body_id: int, com_local: torch.Tensor) -> None:
        self._ipos[env_ids.numpy(), body_id] = com_local.double().numpy()

    def set_contact_damping_ratio(self, env_ids: torch.Tensor, damping_ratio: torch.Tensor) -> None:
        self._solref[env_ids.numpy(), :, 1] = damping_ratio.double().numpy()[:, None]


class WarpBackend:
    """`mujoco_warp` on a CUDA device (CUDA graph per control step) or Warp's CPU device (a loop).

    Per-world friction and body CoM are batched model fields (mujoco_warp indexes a model field
    with a leading world axis by world id), allocated before the graph is captured and written in place.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        num_envs: int,
        device: str = "cuda:0",
        nconmax: int = 64,
        njmax: int = 256,
        torque_model: TorqueModel | None = None,
    ) -> None:
        import mujoco_warp as mjw
        import warp as wp

        wp.init()
        self.torque_model = torque_model
        self._wp, self._mjw = wp, mjw
        self.model = model
        self.num_envs = num_envs
        self.device = torch.device(device)
        self._wp_device = "cpu" if self.device.type == "cpu" else f"cuda:{self.device.index or 0}"
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        with wp.ScopedDevice(self._wp_device):
            self.m = mjw.put_model(model)
            # cfrc_ext (the contact-force reward term) is only computed on request.
            self.m.opt.run_rne_postconstraint = True
            self.d = mjw.put_data(model, data, nworld=num_envs, nconmax=nconmax, njmax=njmax)
            self.m.geom_friction = wp.array(np.tile(model.geom_friction, (num_envs, 1, 1)), dtype=wp.vec3)
            self.m.body_ipos = wp.array(np.tile(model.body_ipos, (num_envs, 1, 1)), dtype=wp.vec3)
            self.m.geom_solref = wp.array(np.tile(model.geom_solref, (num_envs, 1, 1)), dtype=wp.vec2)
            nu = model.nu
            self._new = wp.zeros((num_envs, nu), dtype=float)
            self._old = wp.zeros((num_envs, nu), dtype=float)
            self._delay = wp.zeros(num_envs, dtype=int)
        t = wp.to_torch
        self._qpos, self._qvel, self._ctrl = t(self.d.qpos), t(self.d.qvel), t(self.d.ctrl)
        self._xpos, self._xquat, self._cvel = t(self.d.xpos), t(self.d.xquat), t(self.d.cvel)
        self._subtree_com, self._cfrc_ext = t(self.d.subtree_com), t(self.d.cfrc_ext)
        self._friction, self._ipos, self._solref = t(self.m.geom_friction), t(self.m.body_ipos), t(self.m.geom_solref)
        self._actuator_force = t(self.d.actuator_force)
        self._new_t, self._old_t, self._delay_t = t(self._new), t(self._old), t(self._delay)
        self._graphs: dict[str, object] = {}
        self._actuator: WarpActuator | None = None

    def _substeps(self, substeps: int, actuator: WarpActuator | None = None) -> None:
        """The substeps of a control step: ctrl from the delayed targets, through the actuator's
        kernel when there is one, then the physics."""
        wp, mjw = self._wp, self._mjw
        for s in range(substeps):
            if actuator is None:
                inputs = [self._new, self._old, self._delay, s, self.d.ctrl]
                wp.launch(_select_ctrl_kernel(), dim=(self.num_envs, self.model.nu), inputs=inputs)
            else:
                actuator.launch(self._new, self._old, self._delay, s, self.d.qpos, self.d.qvel, self.d.ctrl)
            mjw.step(self.m, self.d)
        self._kinematics()

    def _kinematics(self) -> None:
        """Body poses, subtree CoMs and body velocities at the current qpos/qvel (what MuJoCo's
        forward computes up to the velocity stage, without collision or the constraint solve)."""
        mjw = self._mjw
        mjw.kinematics(self.m, self.d)
        mjw.com_pos(self.m, self.d)
        mjw.com_vel(self.m, self.d)

    def _launch(self, key: str, fn) -> None:
        """Run `fn` directly on the CPU device; on a GPU, capture it once as a CUDA graph and replay it."""
        wp = self._wp
        with wp.ScopedDevice(self._wp_device):
            if self.device.type == "cpu":
                fn()
                return
            if key not in self._graphs:
                fn()  # compiles the kernels outside the capture
                with wp.ScopedCapture() as capture:
                    fn()
                self._graphs[key] = capture.graph
            wp.capture_launch(self._graphs[key])

    def step(
        self, target_new: torch.Tensor, target_old: torch.Tensor, delay_substeps: torch.Tensor, substeps: int
    ) -> torch.Tensor:
        if isinstance(self.torque_model, ActuatorModel):
            actuator = self._warp_actuator(self.torque_model)
            self._new_t.copy_(target_new)
            self._old_t.copy_(target_old)
            self._delay_t.copy_(delay_substeps)
            self._launch(f"actuated{substeps}", lambda: self._substeps(substeps, actuator))
            self.torque_model.substeps += substeps
        elif self.torque_model is not None:
            # Another torque model (e.g. a plant under identification) is torch: substeps run one
            # graph launch each, the torque between them.
            delay = delay_substeps.to(self.device)[:, None]
            for s in range(substeps):
                target = torch.where(delay > s, target_old, target_new)
                self._ctrl.copy_(self.torque_model(target, self._qpos[:, 7:], self._qvel[:, 6:]))
                self._launch("step", lambda: self._mjw.step(self.m, self.d))
            self._launch("kinematics", self._kinematics)
        else:
            self._new_t.copy_(target_new)
            self._old_t.copy_(target_old)
            self._delay_t.copy_(delay_substeps)
            self._launch(f"step{substeps}", lambda: self._substeps(substeps))
        return ~(torch.isfinite(self._qpos).all(-1) & torch.isfinite(self._qvel).all(-1))

    def _warp_actuator(self, model: ActuatorModel) -> WarpActuator:
        """The kernel form of `model`, made once per model object."""
        if self._actuator is None or self._actuator.model is not model:
            self._actuator = WarpActuator(model, self.num_envs, self._wp_device)
            self._graphs = {k: g for k, g in self._graphs.items() if not k.startswith("actuated")}  # hold the old arrays
        return self._actuator

    def state(self) -> RobotState:
        ang, lin = _origin_velocity(self._cvel[:, 1:], self._xpos[:, 1:], self._subtree_com[:, 1])
        return RobotState(
            qpos=self._qpos.clone(),
            qvel=self._qvel.clone(),
            body_pos_w=self._xpos[:, 1:].clone(),
            body_quat_w=self._xquat[:, 1:].clone(),
            body_lin_vel_w=lin,
            body_ang_vel_w=ang.clone(),
            contact_force_n=torch.linalg.norm(self._cfrc_ext[:, 1:, 3:], dim=-1),
            joint_torque_nm=self._actuator_force.clone(),
        )

    def set_state(self, mask: torch.Tensor, qpos: torch.Tensor, qvel: torch.Tensor) -> None:
        # Masked writes and a kinematics pass over all worlds: no host sync, no index lists.
        m = mask.to(self.device)[:, None]
        self._qpos.copy_(torch.where(m, qpos.to(self.device, torch.float32), self._qpos))
        self._qvel.copy_(torch.where(m, qvel.to(self.device, torch.float32), self._qvel))
        self._launch("kinematics", self._kinematics)

    def set_friction(self, env_ids: torch.Tensor, geom_ids: list[int], friction: torch.Tensor) -> None:
        rows, cols = env_ids.to(self.device)[:, None], torch.tensor(geom_ids, device=self.device)[None, :]
        self._friction[rows, cols, 0] = friction.to(self.device, torch.float32)[:, None]

    def set_body_com(self, env_ids: torch.Tensor, body_id: int, com_local: torch.Tensor) -> None:
        self._ipos[env_ids.to(self.device), body_id] = com_local.to(self.device, torch.float32)

    def set_contact_damping_ratio(self, env_ids: torch.Tensor, damping_ratio: torch.Tensor) -> None:
        self._solref[env_ids.to(self.device), :, 1] = damping_ratio.to(self.device, torch.float32)[:, None]


_KERNEL = None


def _select_ctrl_kernel():
    """Warp kernel writing ctrl = old while the world's delay lasts, else new (built on first use)."""
    global _KERNEL
    if _KERNEL is None:
        import warp as wp

        @wp.kernel
        def select_ctrl(
            target_new: wp.array2d(dtype=float),
            target_old: wp.array2d(dtype=float),
            delay: wp.array(dtype=int),
            substep: int,
            ctrl: wp.array2d(dtype=float),
        ):
            w, j = wp.tid()
            ctrl[w, j] = wp.where(delay[w] > substep, target_old[w, j], target_new[w, j])

        _KERNEL = select_ctrl
    return _KERNEL
