"""The tracking environment: rewards at their maximum along the reference, terminations at their
thresholds, the observation layout, randomization ranges, divergence handling."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import torch

from omx_lib.motion.bvh import human_from_clip
from omx_lib.motion.retarget import RetargetConfig, retarget_human
from omx_lib.motion.synthetic import generate
from omx_lib.robot import g1
from omx_lib.sim import mdp
from omx_lib.sim.backends import RobotState
from omx_lib.sim.config import EnvConfig
from omx_lib.sim.env import CRITIC_EXTRA_TERMS, TrackingEnv, observation_dims, step_terms, terminated_by
from omx_lib.sim.obs_layout import ACTOR_TERMS
from omx_lib.sim.tmath import quat_apply_inverse, quat_from_rotvec, quat_mul

QUIET = EnvConfig(num_envs=4, randomize=False, observation_noise=False, adaptive_sampling=False)


def terminated(env: TrackingEnv, f: mdp.TrackingFrame) -> torch.Tensor:
    return terminated_by(step_terms(env, f)[2], env.termination_thresholds)


@pytest.fixture(scope="module")
def walk():
    motion, _ = retarget_human(human_from_clip(generate("walk"), "walk"), RetargetConfig(progress=False))
    return motion


def _teleport_to_reference(env: TrackingEnv) -> None:
    ref = env.lib.at(env.frame)
    root_quat = ref.body_quat_w[:, 0]
    qpos = torch.cat([ref.body_pos_w[:, 0], root_quat, ref.joint_pos], dim=-1)
    qvel = torch.cat([ref.body_lin_vel_w[:, 0], quat_apply_inverse(root_quat, ref.body_ang_vel_w[:, 0]), ref.joint_vel], dim=-1)
    env.backend.set_state(torch.ones(env.num_envs, dtype=torch.bool), qpos, qvel)


def test_teleported_robot_gets_maximal_tracking_rewards_and_no_termination(walk):
    env = TrackingEnv(QUIET, [walk])
    env.reset()
    w = env.cfg.rewards
    for _ in range(20):
        env.frame += 1
        _teleport_to_reference(env)
        f = env.tracking_frame()
        _, terms, _, _ = step_terms(env, f)
        assert torch.allclose(terms["anchor_pos"], torch.tensor(w.anchor_pos_weight), atol=1e-5)
        assert torch.allclose(terms["anchor_ori"], torch.tensor(w.anchor_ori_weight), atol=1e-4)
        assert torch.allclose(terms["body_pos"], torch.tensor(w.body_pos_weight), atol=1e-5)
        assert torch.allclose(terms["body_ori"], torch.tensor(w.body_ori_weight), atol=1e-4)
        # Reference velocities are finite differences of positions, the robot's come from qvel:
        # they agree to the discretization error.
        assert (terms["body_lin_vel"] > 0.98 * w.body_lin_vel_weight).all()
        assert (terms["body_ang_vel"] > 0.98 * w.body_ang_vel_weight).all()
        assert not terminated(env, f).any()


def _frame_from_reference(env: TrackingEnv) -> mdp.TrackingFrame:
    ref = env.lib.at(env.frame)
    n = env.num_envs
    robot = RobotState(
        qpos=torch.cat([ref.body_pos_w[:, 0], ref.body_quat_w[:, 0], ref.joint_pos], -1),
        qvel=torch.zeros(n, 35),
        body_pos_w=ref.body_pos_w.clone(),
        body_quat_w=ref.body_quat_w.clone(),
        body_lin_vel_w=ref.body_lin_vel_w.clone(),
        body_ang_vel_w=ref.body_ang_vel_w.clone(),
        contact_force_n=torch.zeros(n, len(g1.BODY_NAMES)),
        joint_torque_nm=torch.zeros(n, 29),
    )
    return mdp.TrackingFrame(robot, ref, env.anchor, env.tracked, env.end_effectors)


@pytest.mark.parametrize("offset_m", [0.24, 0.26])
def test_anchor_height_termination_threshold(walk, offset_m):
    env = TrackingEnv(QUIET, [walk])
    env.reset()
    f = _frame_from_reference(env)
    f.robot.body_pos_w[:, :, 2] -= offset_m  # the whole robot sinks: only the anchor z test sees it
    fired = terminated(env, f)
    assert fired.all() if offset_m > 0.25 else not fired.any()


@pytest.mark.parametrize("tilt_rad", [0.6, 0.7])
def test_anchor_gravity_termination_threshold(walk, tilt_rad):
    env = TrackingEnv(QUIET, [walk])
    env.reset()
    f = _frame_from_reference(env)
    tilt = quat_from_rotvec(torch.tensor([tilt_rad, 0.0, 0.0])).expand(env.num_envs, -1)
    f.robot.body_quat_w[:, env.anchor] = quat_mul(tilt, f.ref.body_quat_w[:, env.anchor])
    err = mdp.anchor_gravity_error(f)
    # For an upright reference torso a roll by theta changes g_z by 1 - cos(theta).
    ref_gz = quat_apply_inverse(f.ref.body_quat_w[:, env.anchor], torch.tensor([0.0, 0.0, -1.0]).expand(env.num_envs, 3))[:, 2]
    assert torch.all((err > 0.8) == terminated(env, f))
    assert err.max() < 2.0 and ref_gz.abs().min() > 0.9
    big = quat_from_rotvec(torch.tensor([2.0, 0.0, 0.0])).expand(env.num_envs, -1)
    f.robot.body_quat_w[:, env.anchor] = quat_mul(big, f.ref.body_quat_w[:, env.anchor])
    assert terminated(env, f).all()  # 1 - cos(2) = 1.42 > 0.8


@pytest.mark.parametrize(
    ("body", "offset_m"), [("left_ankle_roll_link", 0.24), ("left_ankle_roll_link", 0.26), ("right_wrist_yaw_link", 0.26)]
)
def test_end_effector_termination_threshold(walk, body, offset_m):
    env = TrackingEnv(QUIET, [walk])
    env.reset()
    f = _frame_from_reference(env)
    f.robot.body_pos_w[:, g1.BODY_NAMES.index(body), 2] += offset_m
    fired = terminated(env, f)
    assert fired.all() if offset_m > 0.25 else not fired.any()


def test_observation_layout_matches_the_documented_table(walk):
    env = TrackingEnv(QUIET, [walk])
    obs = env.reset()
    action = torch.linspace(-0.5, 0.5, 29).expand(env.num_envs, -1)
    obs, *_ = env.step(action)
    actor_dim, critic_dim = observation_dims()
    assert obs["actor"].shape == (env.num_envs, actor_dim) == (env.num_envs, 160)
    assert obs["critic"].shape == (env.num_envs, critic_dim) == (env.num_envs, 160 + 14 * 9)
    offsets = dict(zip([n for n, _ in ACTOR_TERMS], np.cumsum([0] + [d for _, d in ACTOR_TERMS]), strict=False))
    ref = env.lib.at(env.frame)
    state = env.backend.state()

    def term(name: str) -> torch.Tensor:
        start = int(offsets[name])
        return obs["actor"][:, start : start + dict(ACTOR_TERMS)[name]]

    assert torch.allclose(term("ref_joint_pos"), ref.joint_pos)
    assert torch.allclose(term("ref_joint_vel"), ref.joint_vel)
    assert torch.allclose(term("joint_pos_rel"), state.qpos[:, 7:] - env.q0, atol=1e-6)
    assert torch.allclose(term("joint_vel"), state.qvel[:, 6:], atol=1e-5)
    assert torch.allclose(term("last_action"), action)
    assert torch.allclose(obs["critic"][:, :160], obs["actor"])  # noise off: the same terms
    assert sum(d for _, d in CRITIC_EXTRA_TERMS) == 126


def test_observation_noise_is_uniform_within_the_paper_bounds(walk):
    cfg = replace(QUIET, num_envs=64, observation_noise=True)
    env = TrackingEnv(cfg, [walk])
    env.reset()
    noisy = env.observations()["actor"]
    env.cfg = replace(cfg, observation_noise=False)
    clean = env.observations()["actor"]
    start = int(sum(d for n, d in ACTOR_TERMS[: [n for n, _ in ACTOR_TERMS].index("joint_pos_rel")]))
    diff = (noisy - clean)[:, start : start + 29]
    assert diff.abs().max() <= 0.01 + 1e-6 and diff.abs().max() > 0.008
    assert torch.equal(noisy[:, :58], clean[:, :58])  # the reference command is not noised


def test_randomization_samples_stay_in_the_paper_ranges(walk):
    cfg = EnvConfig(num_envs=256, seed=3)
    env = TrackingEnv(cfg, [walk])
    env.reset()
    r = cfg.randomization
    friction = env.backend._friction[:, :, 0]
    assert friction.min() >= 0.3 and friction.max() <= 1.2 and friction.std() > 0.1
    com = env.backend._ipos[:, env.torso_body_id] - env.torso_com_nominal.numpy()
    assert np.abs(com[:, 0]).max() <= r.com_offset_x_m + 1e-9 and np.abs(com[:, 1:]).max() <= r.com_offset_yz_m + 1e-9
    assert set(env.delay_substeps.tolist()) == {0, 1, 2, 3}  # 0-15 ms at 5 ms substeps
    assert env.calibration.abs().max() <= r.default_calibration_rad
    joint_noise = env.backend.state().qpos[:, 7:] - env.lib.at(env.frame).joint_pos
    inside = (env.backend.state().qpos[:, 7:] > env.joint_lower + 1e-4) & (
        env.backend.state().qpos[:, 7:] < env.joint_upper - 1e-4
    )
    assert joint_noise[inside].abs().max() <= r.init_joint_pos_rad + 1e-5
    assert (env.push_timer_s >= 1.0).all() and (env.push_timer_s <= 3.0).all()


def test_diverged_world_is_reset_and_counted_and_nan_action_stops(walk):
    env = TrackingEnv(QUIET, [walk])
    env.reset()
    env.step(torch.zeros(env.num_envs, 29))
    state = env.backend.state()
    qvel = state.qvel.clone()
    qvel[1, 6:] = 1e9  # joint speeds the integrator cannot survive: MuJoCo flags and resets world 1
    env.backend.set_state(torch.ones(env.num_envs, dtype=torch.bool), state.qpos, qvel)
    obs, reward, terminated, _, _ = env.step(torch.zeros(env.num_envs, 29))
    assert terminated[1] and not terminated[[0, 2, 3]].any()
    assert env.nan_resets == 1
    assert torch.isfinite(obs["actor"]).all() and torch.isfinite(env.backend.state().qvel).all()
    assert torch.isfinite(reward).all()
    # Finite but blown up (a world flying off at 2 km/s): reset and counted too.
    state = env.backend.state()
    qvel = state.qvel.clone()
    qvel[2, :3] = 2000.0
    env.backend.set_state(torch.ones(env.num_envs, dtype=torch.bool), state.qpos, qvel)
    _, _, terminated, _, _ = env.step(torch.zeros(env.num_envs, 29))
    assert terminated[2] and not terminated[[0, 1, 3]].any() and env.nan_resets == 2
    bad = torch.zeros(env.num_envs, 29)
    bad[0, 0] = float("nan")
    with pytest.raises(FloatingPointError, match="NaN"):
        env.step(bad)


def test_action_delay_holds_the_previous_target(walk):
    env = TrackingEnv(QUIET, [walk])
    env.reset()
    b = env.backend
    start = b.state()
    old = env.q0.expand(env.num_envs, -1)
    new = old + 0.3
    b.step(new, old, torch.tensor([4, 4, 0, 0], dtype=torch.int32), 4)
    held = b.state().qpos[:, 7:]
    b.set_state(torch.ones(env.num_envs, dtype=torch.bool), start.qpos, start.qvel)
    b.step(old, old, torch.zeros(4, dtype=torch.int32), 4)
    assert torch.allclose(held[:2], b.state().qpos[:2, 7:], atol=1e-6)  # fully delayed: only the old target acted
    assert not torch.allclose(held[2:], b.state().qpos[2:, 7:], atol=1e-3)


def test_same_seed_same_trajectory_on_the_cpu_backend(walk):
    """Randomization, noise and resets all draw from the env's seeded generator."""

    def run(seed: int) -> torch.Tensor:
        env = TrackingEnv(EnvConfig(num_envs=8, seed=seed), [walk])
        obs = env.reset()
        out = []
        for i in range(30):
            obs, *_ = env.step(0.2 * torch.sin(torch.arange(29) + 0.3 * i).expand(8, -1))
            out.append(obs["actor"])
        return torch.stack(out)

    first, again, other = run(7), run(7), run(8)
    assert torch.equal(first, again)
    assert not torch.allclose(first, other)


@pytest.mark.parametrize("backend", ["batch", "warp"])
def test_compiled_terms_give_the_eager_env_s_trajectory(walk, backend):
    """EnvConfig.compile fuses the reward, termination and observation terms and the episode-start and
    push arithmetic: same resets, same observations and rewards up to float rounding, the same generator
    draws (the draws themselves stay eager). On both backends: the compiled graphs read the Warp
    backend's state through its own (Warp-allocated) buffers, on Warp's CPU device here."""

    def run(compile: bool, tightened_scale: float = 0.7) -> tuple[torch.Tensor, ...]:
        # Pushes every 0.1-0.3 s, so that the 40 steps (0.8 s) have some (the default waits 1-3 s).
        often = replace(EnvConfig().randomization, push_interval_s=(0.1, 0.3))
        cfg = EnvConfig(num_envs=8, seed=3, compile=compile, randomization=often, backend=backend, device="cpu")
        env = TrackingEnv(cfg, [walk])
        obs = env.reset()
        out = []
        for i in range(40):
            if i == 20:  # the curriculum moves the thresholds mid-run: a compiled step must not keep the old ones
                env.termination_scale = tightened_scale
            obs, reward, terminated, time_out, _ = env.step(0.4 * torch.sin(torch.arange(29) + 0.3 * i).expand(8, -1))
            out.append((obs["actor"], obs["critic"], reward, terminated, time_out, env.push_timer_s, env.frame))
        return *(torch.stack(x) for x in zip(*out, strict=True)), env.failures, env.gen.get_state()

    eager, compiled = run(False), run(True)
    assert eager[3].any()  # the trajectory has terminations (and so resets) to agree on
    assert not torch.equal(eager[3], run(False, tightened_scale=1.0)[3])  # and the tighter scale moved them
    # and pushes: a push restarts its world's timer, as does an episode start
    assert (eager[5].diff(dim=0) > 0).sum() >= (eager[3] | eager[4]).sum() + 10
    # Warp keeps the state in float32: a one-ulp difference of the compiled start arithmetic (~1e-7 in a
    # restarted world's qpos, measured) reaches the velocity observations at up to ~5e-5 within the 40 steps.
    atol = 1e-4 if backend == "warp" else 1e-5
    for e, c in zip(eager[:3] + eager[5:6], compiled[:3] + compiled[5:6], strict=True):
        torch.testing.assert_close(c, e, rtol=1e-5, atol=atol)
    assert all(torch.equal(e, c) for e, c in zip(eager[3:5] + eager[6:], compiled[3:5] + compiled[6:], strict=True))


@pytest.mark.parametrize(("backend", "compile"), [("batch", False), ("warp", False), ("warp", True)])
def test_the_gpu_step_restarting_empty_masks_leaves_the_worlds_as_the_cpu_step_does(walk, backend, compile):
    """On a GPU the step does not look whether anything ended: every step restarts its masked worlds,
    most steps none (`skip_idle_restarts` off). Forced on the CPU, it must leave the same states,
    observations and rewards as the step that skips the restart, while no world ends (with neither
    randomization nor observation noise, the restart's unused draws feed nothing else). Warp is the
    GPU backend, run on its CPU device here."""

    def run(skip_idle_restarts: bool) -> list[torch.Tensor]:
        env = TrackingEnv(replace(QUIET, seed=3, compile=compile, backend=backend, device="cpu"), [walk])
        env.skip_idle_restarts = skip_idle_restarts
        env.termination_scale = 10.0  # no world ends within the 25 steps
        obs, out = env.reset(), []
        for i in range(25):
            obs, reward, terminated, time_out, _ = env.step(0.4 * torch.sin(torch.arange(29) + 0.3 * i).expand(4, -1))
            assert not (terminated | time_out).any()
            state = env.backend.state()
            out += [obs["actor"], obs["critic"], reward, state.qpos, state.qvel]
        return out

    skipping, restarting = run(True), run(False)
    for s, r in zip(skipping, restarting, strict=True):
        torch.testing.assert_close(r, s, rtol=1e-6, atol=1e-6)


def test_termination_scale_relaxes_every_threshold(walk):
    from omx_lib.train.expert import ExpertStageConfig, termination_scale

    env = TrackingEnv(QUIET, [walk])
    env.reset()
    f = _frame_from_reference(env)
    f.robot.body_pos_w[:, :, 2] -= 0.30
    assert terminated(env, f).all()
    env.termination_scale = 1.5  # 0.375 m: the paper's relaxed (aggressive-column) anchor threshold
    assert not terminated(env, f).any()
    f.robot.body_pos_w[:, :, 2] -= 0.10
    assert terminated(env, f).all()
    cfg = ExpertStageConfig(termination_curriculum_iterations=100, termination_curriculum_start_scale=1.5)
    assert [termination_scale(cfg, i) for i in (0, 50, 100, 200)] == [1.5, 1.25, 1.0, 1.0]
    assert termination_scale(ExpertStageConfig(), 0) == 1.0


@pytest.mark.parametrize("action_prior", [False, True])
def test_pd_target_is_the_papers_q0_plus_alpha_a_unless_the_action_prior_is_on(walk, action_prior):
    env = TrackingEnv(replace(QUIET, action_prior=action_prior), [walk])
    env.reset()
    a = 0.5 * torch.sin(torch.arange(29.0)).expand(env.num_envs, -1)
    base = env.lib.joint_pos[env.frame] if action_prior else torch.tensor(g1.DEFAULT_JOINT_POS, dtype=torch.float32)
    env.step(a)
    # step() advanced the frame after computing the target from the frame the action was taken at.
    if action_prior:
        base = env.lib.joint_pos[env.frame - 1]
    assert torch.allclose(env.target, base + torch.tensor(g1.ACTION_SCALE, dtype=torch.float32) * a, atol=1e-6)


def test_the_expert_stage_default_is_the_papers_pd_target():
    import yaml

    from omx_lib.train.expert import ExpertStageConfig
    from tests.conftest import REPO

    assert ExpertStageConfig().action_prior is False
    assert yaml.safe_load((REPO / "params.yaml").read_text())["expert"]["action_prior"] is False


def test_foot_friction_is_randomized_per_world_on_the_soles_only(walk):
    from omx_lib.robot.model import FOOT_FRICTION, foot_geom_ids

    env = TrackingEnv(EnvConfig(num_envs=16, seed=3), [walk])
    friction = env.backend._friction[:, :, 0]
    feet = foot_geom_ids(env.backend.model)
    assert len(feet) == 14
    lo, hi = env.cfg.randomization.friction_range
    sole = friction[:, feet]
    assert (sole >= lo).all() and (sole <= hi).all() and np.ptp(sole[:, 0]) > 0.3  # drawn per world
    assert (sole == sole[:, :1]).all()  # one value for all of a world's soles
    others = np.setdiff1d(np.arange(friction.shape[1]), feet)
    assert np.allclose(friction[:, others], env.backend.model.geom_friction[others, 0])
    assert env.backend.model.geom_friction[feet[0], 0] == FOOT_FRICTION


def test_on_rough_terrain_an_episode_starts_on_the_terrain_not_inside_it():
    """The reference's soles are on z = 0 and the terrain rises 0-2 cm from it: the robot starts
    lifted onto the highest terrain under its bodies near the floor (over the same start as on a
    flat floor, the initial noise included), at least the height of the cells under its ankles."""
    from omx_lib.sim.config import AGGRESSIVE_RANDOMIZATION, RandomizationConfig, TerrainConfig
    from omx_lib.sim.env import rough_terrain_heights_m

    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    r = replace(RandomizationConfig(), terrain=AGGRESSIVE_RANDOMIZATION.terrain)
    rough = EnvConfig(num_envs=16, observation_noise=False, seed=3, randomization=r)
    flat = replace(rough, randomization=replace(r, terrain=TerrainConfig()))
    states = []
    for cfg in (rough, flat):
        env = TrackingEnv(cfg, [motion])
        env.reset()
        states.append(env.backend.state())
    lift = (states[0].qpos[:, 2] - states[1].qpos[:, 2]).numpy()
    assert np.allclose(states[0].qpos[:, 3:], states[1].qpos[:, 3:])  # the same start otherwise
    feet = [g1.BODY_NAMES.index(b) for b in g1.FOOT_BODIES]
    cell = np.round((states[1].body_pos_w[:, feet, :2].numpy() + r.terrain.size_m / 2) / r.terrain.cell_m).astype(int)
    under_ankles = rough_terrain_heights_m(rough)[cell[..., 1], cell[..., 0]].max(axis=1)  # row: y, column: x
    assert (lift >= under_ankles - 1e-6).all() and (lift > 0.005).any()
