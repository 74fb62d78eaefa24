"""The batched G1 motion-tracking environment (paper appendix "Teacher Training", BeyondMimic).

sim dt 0.005 s, decimation 4 (50 Hz control), 10 s episodes, anchor `torso_link`, PD targets
q_tar = q0 + alpha * a (the paper's; q_ref + alpha * a with `action_prior`). One environment for
both physics backends: everything here is torch on the backend's device, and only
`omx_lib.sim.backends` knows which physics runs.

Observation groups and the reward are the term tables of `omx_lib.sim.terms`: group "actor" (the
expert's observation, with noise), group "critic" (the actor terms without noise, then the 14
tracked bodies' positions (42) and 6D orientations (84) in the robot torso frame), and the reward
terms with their weights. With `history_steps` > 0, group "history" (N, history_steps, 90): the
student's proprioception (`omx_lib.sim.obs_layout`) of the previous steps, oldest first, as the
actor group carried it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch

from omx_lib.motion.canonical import Motion
from omx_lib.robot import g1
from omx_lib.robot.model import foot_geom_ids, g1_model
from omx_lib.sim import mdp, terms
from omx_lib.sim.actuator import ActuatorModel, ActuatorParams
from omx_lib.sim.backends import BatchBackend, PhysicsBackend, WarpBackend
from omx_lib.sim.config import CONTACT_ALLOWED, END_EFFECTORS, TRACKED_BODIES, EnvConfig
from omx_lib.sim.obs_layout import ACTOR_DIM, History, proprio
from omx_lib.sim.terrain import TerrainHeights, terrain_heights_m
from omx_lib.sim.tmath import quat_apply_inverse

DIVERGED_SPEED = 1000.0  # rad/s or m/s; the G1's joints stay below ~40 rad/s, a fall below ~10 m/s

CRITIC_EXTRA_TERMS: tuple[tuple[str, int], ...] = terms.layout(terms.CRITIC_EXTRA)


# Bodies whose reference origin is this low (m) rest on the floor at the start of an episode
# (a standing robot's ankles sit 3.5 cm up, a lying one's torso ~10 cm).
SPAWN_NEAR_FLOOR_M = 0.12


def rough_terrain_heights_m(cfg: EnvConfig) -> np.ndarray | None:
    """The floor's height field when randomization is on and a rough terrain configured (seed
    cfg.seed), else None (a plane)."""
    terrain = cfg.randomization.terrain
    return terrain_heights_m(terrain, cfg.seed) if cfg.randomize and not terrain.flat else None


def make_backend(cfg: EnvConfig, actuator: ActuatorModel | None = None) -> PhysicsBackend:
    """The configured physics; with an actuator model the actuators are torque motors driven by it.
    The floor is `rough_terrain_heights_m`'s height field where there is one."""
    heights = rough_terrain_heights_m(cfg)
    cell_m = cfg.randomization.terrain.cell_m
    model = g1_model(torque_actuators=actuator is not None, ground_heights_m=heights, ground_cell_m=cell_m)
    if actuator is not None and actuator.p.armature_kg_m2 is not None:
        model.dof_armature[6:] = actuator.p.armature_kg_m2.cpu().numpy()
    if cfg.backend == "batch":
        return BatchBackend(model, cfg.num_envs, nthread=cfg.nthread, torque_model=actuator)
    if cfg.backend == "warp":
        # A sphere on a height field touches several of its prisms: ~4x the contacts of a plane.
        limits = {} if heights is None else {"nconmax": 256, "njmax": 1024}
        return WarpBackend(model, cfg.num_envs, device=cfg.device, torque_model=actuator, **limits)
    raise ValueError(f"unknown physics backend {cfg.backend!r}: use 'batch' or 'warp'")


def restitution_damping_ratio(restitution: torch.Tensor) -> torch.Tensor:
    """Damping ratio of a linear spring-damper contact whose bounce keeps `restitution` of the
    impact speed: e = exp(-zeta pi / sqrt(1 - zeta^2)); e = 0 gives 1 (MuJoCo's default, no bounce)."""
    log_e = torch.log(restitution.clamp(1e-6, 1.0))
    return torch.where(restitution > 0, -log_e / torch.sqrt(torch.pi**2 + log_e**2), torch.ones_like(restitution))


# The reference fields of a frame, in the order of `mdp.Reference`, and their per-frame shapes.
REFERENCE_FIELDS: tuple[tuple[str, tuple[int, ...]], ...] = (
    ("joint_pos", (g1.NUM_JOINTS,)),
    ("joint_vel", (g1.NUM_JOINTS,)),
    ("body_pos_w", (len(g1.BODY_NAMES), 3)),
    ("body_quat_w", (len(g1.BODY_NAMES), 4)),
    ("body_lin_vel_w", (len(g1.BODY_NAMES), 3)),
    ("body_ang_vel_w", (len(g1.BODY_NAMES), 3)),
)


@dataclass
class MotionLibrary:
    """Reference motions concatenated along time, on the env's device: one (F, D) row per frame
    holding every `REFERENCE_FIELDS` field, so that a step gathers its frames in one indexing op."""

    frames: torch.Tensor  # (F, D)
    start: torch.Tensor  # (M,) first global frame of each motion
    length: torch.Tensor  # (M,) frames

    @staticmethod
    def from_motions(motions: list[Motion], device: torch.device) -> MotionLibrary:
        for m in motions:
            if m.joint_names != g1.JOINT_NAMES or m.body_names != g1.BODY_NAMES or abs(m.fps - 50.0) > 1e-6:
                raise ValueError(f"{m.source}: not a canonical 50 fps G1 motion")
        rows = [
            np.concatenate([getattr(m, key).reshape(m.num_frames, -1) for key, _ in REFERENCE_FIELDS], axis=1) for m in motions
        ]
        lengths = torch.tensor([m.num_frames for m in motions], device=device)
        frames = torch.from_numpy(np.concatenate(rows)).float().to(device)
        return MotionLibrary(frames, torch.cumsum(lengths, 0) - lengths, lengths)

    @property
    def joint_pos(self) -> torch.Tensor:
        """(F, 29) reference joint positions (rad)."""
        return self.frames[:, : g1.NUM_JOINTS]

    def at(self, frame: torch.Tensor) -> mdp.Reference:
        rows, fields, col = self.frames[frame], [], 0
        for _, shape in REFERENCE_FIELDS:
            width = math.prod(shape)
            fields.append(rows[:, col : col + width].reshape(-1, *shape))
            col += width
        return mdp.Reference(*fields)


class TrackingEnv:
    """Batched tracking env: `reset()`, then `step(actions)` -> (obs, reward, terminated, time_out, info);
    worlds that end are reset inside `step`."""

    def __init__(self, cfg: EnvConfig, motions: list[Motion], actuator_params: ActuatorParams | None = None) -> None:
        self.cfg = cfg
        # The actuator model (if on) counts envelope clipping per world: see `ActuatorModel`.
        self.actuator: ActuatorModel | None = None
        if cfg.actuator_model:
            params = actuator_params or ActuatorParams.g1_nominal(cfg.device)
            self.actuator = ActuatorModel(params, cfg.num_envs, cfg.sim_dt_s, cfg.device)
        self.backend = make_backend(cfg, self.actuator)
        self.device = self.backend.device
        self.num_envs = cfg.num_envs
        dev = self.device
        self.gen = torch.Generator(device=dev).manual_seed(cfg.seed)
        self.lib = MotionLibrary.from_motions(motions, dev)
        self.num_motions = len(motions)
        heights = rough_terrain_heights_m(cfg)
        self.terrain = None if heights is None else TerrainHeights(cfg.randomization.terrain, heights, dev)
        model = g1_model(floor=False, actuators=False)
        self.joint_lower = torch.tensor(model.jnt_range[1:, 0], dtype=torch.float32, device=dev)
        self.joint_upper = torch.tensor(model.jnt_range[1:, 1], dtype=torch.float32, device=dev)
        mid, half = (self.joint_upper + self.joint_lower) / 2, (self.joint_upper - self.joint_lower) / 2
        # Soft limits at 90 % of the range, as mjlab's G1 (soft_joint_pos_limit_factor = 0.9).
        self.soft_lower, self.soft_upper = mid - 0.9 * half, mid + 0.9 * half
        self.q0 = torch.tensor(g1.DEFAULT_JOINT_POS, dtype=torch.float32, device=dev)
        self.action_scale = torch.tensor(g1.ACTION_SCALE, dtype=torch.float32, device=dev)
        self.noise_half_width = torch.tensor(terms.noise_half_widths(terms.ACTOR, cfg.noise), device=dev)
        names = g1.BODY_NAMES
        self.anchor = names.index(cfg.anchor_body)
        self.tracked = torch.tensor([names.index(b) for b in TRACKED_BODIES], device=dev)
        self.end_effectors = torch.tensor([names.index(b) for b in END_EFFECTORS], device=dev)
        self.penalized_contacts = torch.tensor([i for i, b in enumerate(names) if b not in CONTACT_ALLOWED], device=dev)
        self.knees = torch.tensor([i for i, j in enumerate(g1.JOINT_NAMES) if j.endswith("_knee_joint")], device=dev)
        self.torso_body_id = names.index("torso_link") + 1  # MuJoCo id, world is 0
        self.torso_com_nominal = torch.tensor(model.body_ipos[self.torso_body_id], dtype=torch.float32, device=dev)
        n = self.num_envs
        self.motion_id = torch.zeros(n, dtype=torch.long, device=dev)
        self.frame = torch.zeros(n, dtype=torch.long, device=dev)  # global frame index into the library
        self.stop_frame = torch.zeros(n, dtype=torch.long, device=dev)  # the episode times out on reaching it
        self.episode_length_buf = torch.zeros(n, dtype=torch.long, device=dev)
        self.action = torch.zeros(n, g1.NUM_JOINTS, device=dev)
        self.prev_action = torch.zeros_like(self.action)
        self.target = self.q0.expand(n, -1).clone()
        self.calibration = torch.zeros(n, g1.NUM_JOINTS, device=dev)
        self.delay_substeps = torch.zeros(n, dtype=torch.int32, device=dev)
        self.push_timer_s = torch.zeros(n, device=dev)
        self.history = History(n, cfg.history_steps, dev)
        self.failures = torch.zeros(self.num_motions, cfg.adaptive_bins, device=dev)
        self.starts = torch.ones(self.num_motions, cfg.adaptive_bins, device=dev)
        self.nan_resets = torch.zeros((), dtype=torch.long, device=dev)  # worlds reset after a divergence
        self._bad_actions = torch.zeros((), dtype=torch.bool, device=dev)
        self._steps_since_check = 0
        self.termination_scale = 1.0
        # A host sync is free on the CPU, and skipping the reset work there when nothing ended pays; on
        # a GPU every step restarts its masked worlds (an empty mask changes nothing) rather than wait.
        self.skip_idle_restarts = self.device.type == "cpu"
        # On the CPU the compiled functions' Python wrappers (buffer allocation, size checks) are much of what
        # the step spends outside the physics at 64 worlds; Inductor's C++ wrapper runs them in C++, same
        # kernels (2.4 points less overhead at 64 worlds, benchmarks/RESULTS.md session 27).
        options = {"cpp_wrapper": True} if self.device.type == "cpu" else None
        compiled = (lambda fn: torch.compile(fn, dynamic=False, options=options)) if cfg.compile else (lambda fn: fn)
        self._step_outcome, self._observation_groups = compiled(step_outcome), compiled(current_observation_groups)
        self._frame_observation_groups = compiled(observation_groups)
        self._restart_worlds = compiled(restart_worlds)
        if cfg.randomize:
            self._randomize_startup()

    @property
    def termination_scale(self) -> float:
        """> 1 relaxes the termination thresholds (the termination curriculum)."""
        return self._termination_scale

    @termination_scale.setter
    def termination_scale(self, scale: float) -> None:
        # A tensor, so that a compiled step takes a new scale without recompiling.
        self._termination_scale = scale
        t = self.cfg.terminations
        thresholds = [scale * t.anchor_z_m, scale * t.anchor_gravity, scale * t.end_effector_z_m]
        self.termination_thresholds = torch.tensor(thresholds, dtype=torch.float32, device=self.device)

    def sampling_state(self) -> dict[str, torch.Tensor]:
        """What the env's later episodes depend on beyond its config and the policy: its generator
        and the adaptive-sampling counts (a run resumed from a checkpoint restores them)."""
        return {"generator": self.gen.get_state(), "failures": self.failures.clone(), "starts": self.starts.clone()}

    def load_sampling_state(self, state: dict[str, torch.Tensor]) -> None:
        self.gen.set_state(state["generator"].cpu())  # a generator state is a CPU byte tensor
        self.failures.copy_(state["failures"])
        self.starts.copy_(state["starts"])

    # ---- episode start -------------------------------------------------------------------------

    def _randomize_startup(self) -> None:
        r, dev, n = self.cfg.randomization, self.device, self.num_envs
        ids = torch.arange(n, device=dev)
        lo, hi = r.friction_range
        feet = foot_geom_ids(self.backend.model)
        self.backend.set_friction(ids, feet, lo + (hi - lo) * torch.rand(n, generator=self.gen, device=dev))
        com_half_width_m = [r.com_offset_x_m, r.com_offset_yz_m, r.com_offset_yz_m]
        com_offset_m = _scaled(torch.rand((n, 3), generator=self.gen, device=dev), com_half_width_m)
        self.backend.set_body_com(ids, self.torso_body_id, self.torso_com_nominal + com_offset_m)
        lo, hi = r.restitution_range
        if hi > 0:
            restitution = lo + (hi - lo) * torch.rand(n, generator=self.gen, device=dev)
            self.backend.set_contact_damping_ratio(ids, restitution_damping_ratio(restitution))

    # Episode starts work on (N,) masks over all worlds rather than index lists, so that a GPU step
    # never waits for the host to learn how many worlds ended.

    def _start_frame_draws(self) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(motion, phase bin, uniform offset in the bin) for every world: motion uniformly; bin by
        past failure rate (BeyondMimic's adaptive sampling) mixed with a uniform share."""
        n, dev, bins = self.num_envs, self.device, self.cfg.adaptive_bins
        motion = torch.randint(0, self.num_motions, (n,), generator=self.gen, device=dev)
        if self.cfg.adaptive_sampling:
            rate = self.failures / self.starts
            u = self.cfg.adaptive_uniform_ratio
            prob = (1 - u) * rate / rate.sum(-1, keepdim=True).clamp_min(1e-9) + u / bins
            prob = torch.where(rate.sum(-1, keepdim=True) > 0, prob, torch.full_like(prob, 1.0 / bins))
            b = torch.multinomial(prob[motion], 1, generator=self.gen).squeeze(-1)
        else:
            b = torch.randint(0, bins, (n,), generator=self.gen, device=dev)
        return motion, b, torch.rand(n, generator=self.gen, device=dev)

    def _start_noise_draws(self) -> tuple[torch.Tensor, ...]:
        """The uniform [0, 1) draws of `start_state`'s noise, delay and push timer (none without randomization)."""
        if not self.cfg.randomize:
            return ()
        n, j = self.num_envs, g1.NUM_JOINTS
        shapes = ((n, j), (n, 3), (n, 3), (n, j), (n,), (n,))
        return tuple(torch.rand(shape, generator=self.gen, device=self.device) for shape in shapes)

    def _bin(self) -> torch.Tensor:
        """(N,) adaptive-sampling bin of every world's current frame."""
        local = (self.frame - self.lib.start[self.motion_id]).float()
        bins = self.cfg.adaptive_bins
        return (local / self.lib.length[self.motion_id].float() * bins).long().clamp(max=bins - 1)

    def reset(self, env_ids: torch.Tensor | None = None) -> dict[str, torch.Tensor]:
        mask = torch.ones(self.num_envs, dtype=torch.bool, device=self.device)
        if env_ids is not None:
            mask = self._mask(env_ids)
        self._reset_worlds(mask)
        return self.observations()

    def _mask(self, env_ids: torch.Tensor) -> torch.Tensor:
        mask = torch.zeros(self.num_envs, dtype=torch.bool, device=self.device)
        mask[env_ids.to(self.device)] = True
        return mask

    def start_episodes(self, ids: torch.Tensor, motion: torch.Tensor, start: torch.Tensor, stop: torch.Tensor) -> dict:
        """Start the given worlds at frame `start` of `motion`, timing out at frame `stop` (local
        indices): the evaluation protocol's fixed clips. Returns the observations."""
        self.motion_id[ids] = motion
        self.frame[ids] = self.lib.start[motion] + start
        self.stop_frame[ids] = self.lib.start[motion] + torch.minimum(stop, self.lib.length[motion] - 1)
        self._init_worlds(self._mask(ids))
        return self.observations()

    def _reset_worlds(self, mask: torch.Tensor) -> None:
        start_frames(self, mask, *self._start_frame_draws())
        self._init_worlds(mask)

    def _init_worlds(self, mask: torch.Tensor) -> None:
        self.backend.set_state(mask, *start_state(self, mask, self._start_noise_draws()))

    def _pd_target(self, action: torch.Tensor) -> torch.Tensor:
        """q_tar = q0 + alpha * a (q0 shifted by the world's calibration error). With the action prior
        the policy's action is a correction around the reference joint positions instead."""
        base = self.lib.joint_pos[self.frame] if self.cfg.action_prior else self.q0
        return base + self.calibration + self.action_scale * action

    # ---- stepping ------------------------------------------------------------------------------

    def tracking_frame(self) -> mdp.TrackingFrame:
        return mdp.TrackingFrame(self.backend.state(), self.lib.at(self.frame), self.anchor, self.tracked, self.end_effectors)

    def _check_actions(self, actions: torch.Tensor) -> None:
        self._bad_actions |= ~torch.isfinite(actions).all()
        self._steps_since_check += 1
        if self._steps_since_check >= self.cfg.action_check_every:
            self._steps_since_check = 0
            if self._bad_actions.item():
                raise FloatingPointError("the policy produced a NaN or inf action; stopping (check the last update's losses)")

    def step(self, actions: torch.Tensor) -> tuple[dict[str, torch.Tensor], torch.Tensor, torch.Tensor, torch.Tensor, dict]:
        actions = actions.detach().to(self.device)
        self._check_actions(actions)
        self.prev_action = self.action
        self.action = actions.clone()
        prev_target = self.target
        self.target = self._pd_target(self.action)
        diverged = self.backend.step(self.target, prev_target, self.delay_substeps, self.cfg.decimation).to(self.device)
        f, reward, log, terminated, time_out, pushed = self._step_outcome(self, diverged, self.termination_thresholds)
        self.last_step_state = (f.robot, f.ref)
        done = terminated | time_out
        push_u = self._push_draws() if self.cfg.randomize else ()
        # Nothing ended and no push is due: the step's frame is still the current state.
        unchanged = self.skip_idle_restarts and not (done | pushed).any()
        if not unchanged:
            draws = (push_u, self._start_frame_draws(), self._start_noise_draws())
            self.backend.set_state(done | pushed, *self._restart_worlds(self, f, done, pushed, *draws))
        info = {"log": log}
        return self.observations(f if unchanged else None), reward, terminated, time_out, info

    def _push_draws(self) -> tuple[torch.Tensor, ...]:
        """The uniform [0, 1) draws of `restart_worlds`' pushes: linear (N, 3), angular (N, 3) twist and
        the next interval (N,)."""
        n, gen, dev = self.num_envs, self.gen, self.device
        return (
            torch.rand((n, 3), generator=gen, device=dev),
            torch.rand((n, 3), generator=gen, device=dev),
            torch.rand(n, generator=gen, device=dev),
        )

    # ---- observations --------------------------------------------------------------------------

    def observations(self, frame: mdp.TrackingFrame | None = None) -> dict[str, torch.Tensor]:
        """Actor and critic observations of the current state (`frame`, when given, is that state)."""
        noise_u = None
        if self.cfg.observation_noise:
            noise_u = torch.rand((self.num_envs, *self.noise_half_width.shape), generator=self.gen, device=self.device)
        if frame is None:
            actor, critic = self._observation_groups(self, noise_u)
        else:
            actor, critic = self._frame_observation_groups(self, frame, noise_u)
        obs = {"actor": actor, "critic": critic}
        if self.cfg.history_steps:
            obs["history"] = self.history.advance(proprio(obs["actor"]), self.episode_length_buf == 0)
        return obs


# The episode-start arithmetic, on uniform draws that `TrackingEnv` makes beforehand in a fixed
# order (so that the generator advances the same whether `EnvConfig.compile` fuses it or not).


def _scaled(u: torch.Tensor, half_width: list[float] | torch.Tensor) -> torch.Tensor:
    """Uniform [0, 1) draws mapped to [-half_width, half_width)."""
    return (u * 2.0 - 1.0) * torch.as_tensor(half_width, dtype=torch.float32, device=u.device)


def _push_interval_s(env: TrackingEnv, u: torch.Tensor) -> torch.Tensor:
    """Seconds to each world's next push, uniform over `push_interval_s`."""
    lo, hi = env.cfg.randomization.push_interval_s
    return lo + (hi - lo) * u


def start_frames(env: TrackingEnv, mask: torch.Tensor, motion: torch.Tensor, b: torch.Tensor, offset_u: torch.Tensor) -> None:
    """The masked worlds' new episode frames from `TrackingEnv._start_frame_draws`: phase bin `b` of
    `motion`, offset uniformly inside the bin."""
    bins, length = env.cfg.adaptive_bins, env.lib.length[motion]
    # The last frame cannot start an episode: it would time out at once.
    phase = (b.float() + offset_u) / bins
    offset = (phase * (length - 1).float()).long().clamp(max=length - 2)
    env.motion_id = torch.where(mask, motion, env.motion_id)
    env.frame = torch.where(mask, env.lib.start[motion] + offset, env.frame)
    env.stop_frame = torch.where(mask, env.lib.start[motion] + length - 1, env.stop_frame)
    env.starts.index_put_((motion, b), mask.float(), accumulate=True)


def start_state(env: TrackingEnv, mask: torch.Tensor, noise_u: tuple[torch.Tensor, ...]) -> tuple[torch.Tensor, torch.Tensor]:
    """Reference state initialization at each world's current frame, with the paper's initial noise
    (from `noise_u`, `TrackingEnv._start_noise_draws`): (qpos, qvel) of all worlds; the per-episode
    buffers of the masked worlds restart."""
    ref = env.lib.at(env.frame)
    r = env.cfg.randomization
    root_pos, root_quat = ref.body_pos_w[:, 0], ref.body_quat_w[:, 0]
    if env.terrain is not None:
        # The reference stands on z = 0 and the terrain rises from it: start on the terrain, not in it.
        near_floor = ref.body_pos_w[..., 2] < SPAWN_NEAR_FLOOR_M
        lift_m = torch.where(near_floor, env.terrain.under(ref.body_pos_w[..., :2]), 0.0).amax(dim=1)
        root_pos = root_pos + torch.nn.functional.pad(lift_m[:, None], (2, 0))
    joint_pos = ref.joint_pos
    lin_vel = ref.body_lin_vel_w[:, 0]
    ang_vel_w = ref.body_ang_vel_w[:, 0]
    col = mask[:, None]
    if env.cfg.randomize:
        joint_u, lin_u, ang_u, calibration_u, delay_u, push_u = noise_u
        joint_pos = joint_pos + _scaled(joint_u, [r.init_joint_pos_rad] * g1.NUM_JOINTS)
        lin_vel = lin_vel + _scaled(lin_u, [r.init_lin_vel_xy_m_s] * 2 + [r.init_lin_vel_z_m_s])
        ang_vel_w = ang_vel_w + _scaled(ang_u, [r.init_ang_vel_rp_rad_s] * 2 + [r.init_ang_vel_y_rad_s])
        env.calibration = torch.where(col, _scaled(calibration_u, [r.default_calibration_rad] * g1.NUM_JOINTS), env.calibration)
        lo, hi = r.action_delay_ms
        delay = torch.round((lo + (hi - lo) * delay_u) / (1000.0 * env.cfg.sim_dt_s)).int()
        env.delay_substeps = torch.where(mask, delay, env.delay_substeps)
        env.push_timer_s = torch.where(mask, _push_interval_s(env, push_u), env.push_timer_s)
    joint_pos = torch.clamp(joint_pos, env.joint_lower, env.joint_upper)
    qpos = torch.cat([root_pos, root_quat, joint_pos], dim=-1)
    # The free joint's angular velocity is in the body frame.
    qvel = torch.cat([lin_vel, quat_apply_inverse(root_quat, ang_vel_w), ref.joint_vel], dim=-1)
    env.episode_length_buf = torch.where(mask, 0, env.episode_length_buf)
    env.action = torch.where(col, 0.0, env.action)
    env.prev_action = torch.where(col, 0.0, env.prev_action)
    env.target = torch.where(col, env._pd_target(env.action), env.target)
    return qpos, qvel


def restart_worlds(
    env: TrackingEnv,
    f: mdp.TrackingFrame,
    done: torch.Tensor,
    pushed: torch.Tensor,
    push_u: tuple[torch.Tensor, ...],
    frame_draws: tuple[torch.Tensor, torch.Tensor, torch.Tensor],
    noise_u: tuple[torch.Tensor, ...],
) -> tuple[torch.Tensor, torch.Tensor]:
    """After a step: the ended worlds start new episodes, and worlds whose push timer ran out get a
    random twist added to their root velocity (every 1-3 s per world). (qpos, qvel) of all worlds."""
    qvel = f.robot.qvel
    if push_u:
        r = env.cfg.randomization
        lin_u, ang_u, interval_u = push_u
        twist = torch.cat(
            [
                _scaled(lin_u, [r.push_lin_vel_xy_m_s] * 2 + [r.push_lin_vel_z_m_s]),
                _scaled(ang_u, [r.push_ang_vel_rp_rad_s] * 2 + [r.push_ang_vel_y_rad_s]),
                torch.zeros(env.num_envs, qvel.shape[1] - 6, device=qvel.device),
            ],
            dim=-1,
        )
        qvel = qvel + twist * pushed[:, None]
        env.push_timer_s = torch.where(pushed, _push_interval_s(env, interval_u), env.push_timer_s)
    start_frames(env, done, *frame_draws)
    start_qpos, start_qvel = start_state(env, done, noise_u)
    col = done[:, None]
    return torch.where(col, start_qpos, f.robot.qpos), torch.where(col, start_qvel, qvel)


# The env's per-step tensor work after the physics. `EnvConfig.compile` hands torch.compile the functions
# `restart_worlds` (above), `step_outcome`, `current_observation_groups` and `observation_groups`
# (below); the random draws stay outside, where they advance the env's generator.


def step_terms(
    env: TrackingEnv, f: mdp.TrackingFrame
) -> tuple[torch.Tensor, dict[str, torch.Tensor], tuple[torch.Tensor, torch.Tensor, torch.Tensor], torch.Tensor]:
    """(reward (N,), the weighted reward terms, the three termination errors, the (N,) mask of worlds
    moving faster than any physical joint or fall: the physics blew up though MuJoCo did not flag it,
    seen on rough terrain with the actuator model at 25 k rad/s)."""
    weights = env.cfg.rewards
    values = {t.name: w * t.fn(env, f) for t in terms.REWARDS if (w := getattr(weights, t.weight))}
    # Rewards are per control step, scaled by its duration as in Isaac Lab / mjlab managers.
    reward = torch.nan_to_num(torch.stack(list(values.values())).sum(0) * env.cfg.control_dt_s)
    errors = (mdp.anchor_z_error_m(f), mdp.anchor_gravity_error(f), mdp.end_effector_z_error_m(f))
    too_fast = (f.robot.qvel.abs() > DIVERGED_SPEED).any(-1)
    return reward, values, errors, too_fast


def observation_groups(
    env: TrackingEnv, f: mdp.TrackingFrame, noise_u: torch.Tensor | None = None
) -> tuple[torch.Tensor, torch.Tensor]:
    """(actor, critic) observations of the frame, NaN as 0; the actor's with the uniform noise of the
    [0, 1) draws `noise_u` (none when None), the critic's without."""
    actor = terms.concatenate(terms.ACTOR, env, f)
    critic = torch.cat([actor, terms.concatenate(terms.CRITIC_EXTRA, env, f)], dim=-1)
    if noise_u is not None:
        actor = actor + _scaled(noise_u, env.noise_half_width)
    return torch.nan_to_num(actor), torch.nan_to_num(critic)


def terminated_by(errors: tuple[torch.Tensor, ...], thresholds: torch.Tensor) -> torch.Tensor:
    """(N,) any of `step_terms`' three tracking errors beyond its threshold in the (3,) `thresholds`."""
    anchor_z, anchor_gravity, end_effector_z = errors
    return (anchor_z > thresholds[0]) | (anchor_gravity > thresholds[1]) | (end_effector_z > thresholds[2])


def step_outcome(env: TrackingEnv, diverged: torch.Tensor, termination_thresholds: torch.Tensor) -> tuple:
    """After the physics of a step that diverged in the (N,) `diverged` worlds: advance the clocks,
    read the state, and return (its tracking frame, reward (N,), the reward terms' means over the
    worlds (the step's log), terminated (N,), timed out (N,), pushed (N,)). The state and reference
    rows are read inside, so that a compiled step reads them in its own graph; the failures of the
    adaptive sampling, the divergence count and the push timers are updated in place."""
    env.episode_length_buf += 1
    env.frame += 1
    f = env.tracking_frame()
    reward, values, errors, too_fast = step_terms(env, f)
    diverged = diverged | too_fast
    reward = torch.where(diverged, torch.zeros_like(reward), reward)
    terminated = terminated_by(errors, termination_thresholds) | diverged
    time_out = ((env.episode_length_buf >= env.cfg.max_episode_steps) | (env.frame >= env.stop_frame)) & ~terminated
    env.failures.index_put_((env.motion_id, env._bin()), terminated.float(), accumulate=True)
    env.nan_resets += diverged.sum()
    pushed = torch.zeros_like(terminated)
    if env.cfg.randomize:
        env.push_timer_s = env.push_timer_s - env.cfg.control_dt_s
        pushed = env.push_timer_s <= 0
    return f, reward, {f"/reward/{k}": v.mean() for k, v in values.items()}, terminated, time_out, pushed


def current_observation_groups(env: TrackingEnv, noise_u: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """`observation_groups` of the current state."""
    return observation_groups(env, env.tracking_frame(), noise_u)


def observation_dims() -> tuple[int, int]:
    return ACTOR_DIM, ACTOR_DIM + sum(d for _, d in CRITIC_EXTRA_TERMS)
