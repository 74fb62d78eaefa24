"""Post-training: the zero-initialized residual starts from the base policy; aggressive settings."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
import torch

from omx_lib.errors import InputError
from omx_lib.motion.bvh import human_from_clip
from omx_lib.motion.retarget import RetargetConfig, retarget_human
from omx_lib.motion.synthetic import generate
from omx_lib.policy.flow import FlowPolicy, FlowPolicyConfig
from omx_lib.sim.config import AGGRESSIVE_RANDOMIZATION, RELAXED_TERMINATIONS, EnvConfig, RandomizationConfig
from omx_lib.sim.env import TrackingEnv, restitution_damping_ratio
from omx_lib.sim.terrain import TerrainConfig, terrain_heights_m
from omx_lib.train.posttrain import ResidualEnv, make_residual_runner
from omx_lib.train.ppo import PpoConfig


@pytest.fixture(scope="module")
def squat():
    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    return motion


def test_zero_initialized_residual_leaves_the_base_action_unchanged(squat):
    torch.manual_seed(0)
    cfg = EnvConfig(num_envs=4, history_steps=15, action_prior=True, actuator_model=True)
    base = FlowPolicy(FlowPolicyConfig(embed_dim=32, head_mlp=(32,), token_mlp=(32, 32)))
    env = ResidualEnv(TrackingEnv(cfg, [squat]), base)
    runner, vec = make_residual_runner(env, PpoConfig(hidden_dims=(1024, 512, 256, 128, 64), num_steps_per_env=4))
    policy = runner.get_inference_policy()
    obs = vec.get_observations()
    assert obs["actor"].shape == (4, 183) and obs["critic"].shape == (4, 286 + 29)
    for _ in range(3):
        residual = policy(obs)
        assert torch.equal(residual, torch.zeros_like(residual))
        base_action = env.base_action.clone()
        obs, *_ = vec.step(residual)
        assert torch.equal(env.env.action, base_action)  # the env executed exactly the base action
    assert not torch.equal(env.base_action, torch.zeros_like(env.base_action))


def test_base_policy_sees_its_own_previous_action_not_the_total(squat):
    torch.manual_seed(0)
    cfg = EnvConfig(num_envs=2, history_steps=15, randomize=False, observation_noise=False)
    base = FlowPolicy(FlowPolicyConfig(embed_dim=32, head_mlp=(32,), token_mlp=(32, 32)))
    env = ResidualEnv(TrackingEnv(cfg, [squat]), base)
    env.reset()
    first_base = env.base_action.clone()
    residual = torch.full((2, 29), 0.3)
    obs, *_ = env.step(residual)
    last_action = slice(131, 160)
    assert torch.allclose(obs["actor"][:, 61:90], first_base + residual)  # the residual sees the total
    # The base's proprioception (in its history's newest entry) holds its own previous action.
    assert torch.allclose(env.base_history.buffer[:, -1, 61:90], first_base)
    assert torch.allclose(env.env.observations()["actor"][:, last_action], first_base + residual)


def test_aggressive_column_and_relaxed_terminations_are_the_papers():
    r, m = AGGRESSIVE_RANDOMIZATION, RandomizationConfig()
    assert r.action_delay_ms == (5.0, 10.0) and r.restitution_range == (0.0, 0.5)
    assert r.init_joint_pos_rad == 0.15
    assert (r.init_lin_vel_xy_m_s, r.init_lin_vel_z_m_s) == (0.75, 0.3)
    assert (r.init_ang_vel_rp_rad_s, r.init_ang_vel_y_rad_s) == (0.78, 1.17)
    assert (r.push_lin_vel_xy_m_s, r.com_offset_x_m, r.friction_range) == (
        m.push_lin_vel_xy_m_s,
        m.com_offset_x_m,
        m.friction_range,
    )
    assert (r.terrain.surface_noise_m, r.terrain.step_height_m) == (0.01, 0.01) and m.terrain.flat
    t = RELAXED_TERMINATIONS
    assert (t.anchor_z_m, t.anchor_gravity, t.end_effector_z_m) == (0.375, 1.2, 0.375)


def test_terrain_noise_is_uniform_and_steps_are_one_height():
    noise = terrain_heights_m(TerrainConfig(surface_noise_m=0.01), seed=0)
    assert noise.min() >= 0 and noise.max() <= 0.01
    assert noise.mean() == pytest.approx(0.005, abs=2e-4) and noise.std() == pytest.approx(0.01 / 12**0.5, rel=0.02)
    steps = terrain_heights_m(TerrainConfig(step_height_m=0.01), seed=0)
    assert set(np.unique(steps)) == {0.0, 0.01}  # overlapping patches do not stack
    assert 0.05 < (steps > 0).mean() < 0.6
    # Edges of 1 cm exist between neighbouring cells (what the feet must step over).
    assert (np.abs(np.diff(steps, axis=1)) == 0.01).sum() > 100
    assert not np.array_equal(steps, terrain_heights_m(TerrainConfig(step_height_m=0.01), seed=1))


def test_aggressive_env_floor_is_the_seeded_terrain(squat):
    cfg = EnvConfig(num_envs=2, randomization=AGGRESSIVE_RANDOMIZATION, seed=3)
    model = TrackingEnv(cfg, [squat]).backend.model
    assert model.geom_type[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")] == mujoco.mjtGeom.mjGEOM_HFIELD
    heights = terrain_heights_m(AGGRESSIVE_RANDOMIZATION.terrain, seed=3)
    cell, half = AGGRESSIVE_RANDOMIZATION.terrain.cell_m, AGGRESSIVE_RANDOMIZATION.terrain.size_m / 2
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    rng = np.random.default_rng(0)
    for i, j in rng.integers(30, len(heights) - 30, size=(20, 2)):  # away from the robot at the origin
        x, y = -half + j * cell, -half + i * cell
        if abs(x) < 1 and abs(y) < 1:
            continue
        geom = np.zeros(1, np.int32)
        dist = mujoco.mj_ray(model, data, np.array([x, y, 0.5]), np.array([0.0, 0.0, -1.0]), None, 1, -1, geom)
        assert 0.5 - dist == pytest.approx(heights[i, j], abs=1e-6)
    flat = TrackingEnv(EnvConfig(num_envs=2, randomize=False, randomization=AGGRESSIVE_RANDOMIZATION), [squat])
    assert flat.backend.model.nhfield == 0  # randomization off: the plane


@pytest.mark.parametrize("restitution", [0.1, 0.3, 0.5])
def test_restitution_maps_to_the_damping_ratio_of_that_bounce(restitution):
    zeta = float(restitution_damping_ratio(torch.tensor(restitution)))
    assert math.exp(-zeta * math.pi / math.sqrt(1 - zeta**2)) == pytest.approx(restitution, rel=1e-4)
    assert float(restitution_damping_ratio(torch.tensor(0.0))) == 1.0


def test_aggressive_env_draws_delays_and_contact_damping_in_range(squat):
    cfg = EnvConfig(num_envs=64, randomization=AGGRESSIVE_RANDOMIZATION)
    env = TrackingEnv(cfg, [squat])
    env.reset()
    assert env.delay_substeps.min() >= 1 and env.delay_substeps.max() <= 2  # 5-10 ms at 5 ms substeps
    damping = torch.from_numpy(env.backend._solref[:, 0, 1].copy())
    assert damping.min() >= float(restitution_damping_ratio(torch.tensor(0.5))) - 1e-6 and damping.max() <= 1.0
    assert damping.std() > 0.05


def test_exported_flow_plus_residual_acts_as_the_residual_env(squat, tmp_path):
    """The one-graph export of base + residual gives the total action the env executes."""
    import onnxruntime as ort

    from omx_lib.policy.export import FlowWithResidual, export_residual_onnx
    from omx_lib.policy.flow import FlowSampler
    from omx_lib.sim.obs_layout import command, proprio

    torch.manual_seed(0)
    cfg = EnvConfig(num_envs=3, history_steps=15, randomize=False, observation_noise=False)
    base = FlowPolicy(FlowPolicyConfig(embed_dim=32, head_mlp=(32,), token_mlp=(32, 32)))
    env = ResidualEnv(TrackingEnv(cfg, [squat]), base)
    runner, vec = make_residual_runner(env, PpoConfig(hidden_dims=(64, 32), num_steps_per_env=4))
    actor = runner.alg.actor
    torch.nn.init.normal_(actor.mlp[-1].weight, std=0.1)  # a residual that is not zero
    obs = vec.get_observations()
    actor_obs = env.env.observations()["actor"]
    noise = torch.randn(3, 29)
    with torch.no_grad():
        base_proprio = proprio(actor_obs.index_copy(-1, env._last_action_index, env.prev_base_action))
        expected_base = base.sample(
            base_proprio, command(actor_obs), env.base_history.buffer.clone(), noise, base.cfg.euler_steps
        )
    module = FlowWithResidual(FlowSampler(base), actor.as_onnx(verbose=False))
    path = tmp_path / "policy.onnx"
    export_residual_onnx(module, path, {})
    session = ort.InferenceSession(str(path))
    feeds = {
        "base_proprio": base_proprio, "proprio": proprio(actor_obs), "command": command(actor_obs),
        "history": env.base_history.buffer, "noise": noise,
    }  # fmt: skip
    total, base_action = session.run(None, {k: v.numpy() for k, v in feeds.items()})
    residual = runner.get_inference_policy()(obs)
    assert np.allclose(base_action, expected_base.numpy(), atol=1e-4)
    # The residual env builds the residual's input from the same parts.
    assert torch.allclose(obs["actor"], torch.cat([proprio(actor_obs), command(actor_obs), env.base_action], -1))
    with torch.no_grad():
        direct = expected_base + actor.as_onnx(verbose=False)(
            torch.cat([proprio(actor_obs), command(actor_obs), expected_base], -1)
        )
    assert np.allclose(total, direct.numpy(), atol=1e-4) and residual.abs().max() > 1e-3


def _ablation_run(name: str, seed: int, success: float, adr: bool = True) -> tuple[str, dict, dict, str]:
    cell = {"success_rate": success, "mpjpe_mm": 40.0 + 10 * success, "dvel_mm_per_frame": 1.0, "dacc_mm_per_frame2": 1.0}
    cell |= {"torque_clipped_share": 0.01, "knee_braking_share": 0.02, "episodes": 20}
    metrics = {"aggressive": {"base": cell | {"success_rate": 0.1 * seed}, "posttrained": cell}}
    return name, {"mc": True, "adr": adr, "ps": False, "actuator": "nominal", "seed": seed}, metrics, "abc1234"


def test_ablation_rows_are_variants_with_mean_and_spread_over_their_seeds():
    from omx_lib.report.ablation import ablation_markdown

    runs = [_ablation_run("pt-mc-adr-seed0", 0, 0.5), _ablation_run("pt-mc-adr-seed1", 1, 0.7)]
    runs.append(_ablation_run("pt-mc-adr-seed2", 2, 0.9))
    table = ablation_markdown(runs, synthetic=True)
    # success 50/70/90 %: mean 70.0, sample std 20.0; MPJPE 45/47/49 mm; base 0/10/20 %.
    assert "| pt-mc-adr (MC+ADR) | abc1234 | 0, 1, 2 | 70.0 ± 20.0 | 47.0 ± 2.0 | 1.00 ± 0.00 |" in table
    assert "| None (base only) | abc1234 | 0, 1, 2 | 10.0 ± 10.0 |" in table
    assert table.count("| pt-mc-adr") == 1 and "| 20 |" in table
    with pytest.raises(InputError, match=r"pt-mc-adr-seed1\.json: params differ"):
        ablation_markdown([runs[0], _ablation_run("pt-mc-adr-seed1", 1, 0.7, adr=False)], synthetic=True)


def test_an_ablation_variant_of_another_base_policy_follows_its_own_base_row():
    """One base per actuator when every variant trained on it (the CPU's DVC experiments); a variant whose
    base differs (another GPU session's flow student) gets its own None row and the table says why."""
    from omx_lib.report.ablation import ablation_markdown

    # (the helper's base MPJPE follows the run's success: equal successes, equal bases)
    shared = ablation_markdown([_ablation_run("pt-mc-adr-seed0", 0, 0.5), _ablation_run("pt-mc-seed0", 0, 0.5, adr=False)], True)
    assert shared.count("| None (base only)") == 1 and "Not every variant" not in shared
    other_base = _ablation_run("pt-mc-seed1", 1, 0.5, adr=False)  # seed 1: base success 10 % instead of 0
    table = ablation_markdown([_ablation_run("pt-mc-adr-seed0", 0, 0.5), other_base], True)
    rows = [line for line in table.splitlines() if line.startswith("| None") or line.startswith("| pt-")]
    names = ["| None (base only)", "| pt-mc-adr (MC+ADR)", "| None (base only)", "| pt-mc (MC)"]
    assert [r.split(" | ")[0] for r in rows] == names
    assert "| 1 | 10.0 |" in rows[2] and "Not every variant post-trained the same base policy" in table


def _residual_runner(squat: object, seed: int):
    torch.manual_seed(seed)
    cfg = EnvConfig(num_envs=2, history_steps=15)
    base = FlowPolicy(FlowPolicyConfig(embed_dim=32, head_mlp=(32,), token_mlp=(32, 32)))
    return make_residual_runner(ResidualEnv(TrackingEnv(cfg, [squat]), base), PpoConfig(hidden_dims=(32,), num_steps_per_env=4))


def _actor_weights(runner) -> list[torch.Tensor]:
    return [p.detach().clone() for p in runner.alg.actor.parameters()]


def test_residual_training_resumes_from_its_checkpoint_and_a_stale_one_starts_over(squat, tmp_path, capsys):
    from omx_lib.io import read_torch
    from omx_lib.train.posttrain import train_residual

    runner, vec = _residual_runner(squat, 0)
    curve = train_residual(runner, vec, 3, 0.0, 8, tmp_path, "fp-a", checkpoint_every=2)
    saved = read_torch(tmp_path / "checkpoint.pt", "cpu")
    assert saved["iter"] == 3 and [r["iteration"] for r in curve] == [3]
    trained = _actor_weights(runner)
    # A fresh process (other seed, so other initial weights) picks up where the first stopped.
    runner, vec = _residual_runner(squat, 1)
    train_residual(runner, vec, 3, 0.0, 8, tmp_path, "fp-a", checkpoint_every=2)
    assert "resuming at iteration 3" in capsys.readouterr().out and runner.current_learning_iteration == 3
    assert all(torch.equal(a, b) for a, b in zip(_actor_weights(runner), trained, strict=True))
    curve = train_residual(runner, vec, 5, 0.0, 8, tmp_path, "fp-a", checkpoint_every=2)
    assert [r["iteration"] for r in curve] == [3, 5] and read_torch(tmp_path / "checkpoint.pt", "cpu")["iter"] == 5
    # Another fingerprint (another config or base policy): the checkpoint is ignored.
    capsys.readouterr()
    runner, vec = _residual_runner(squat, 0)
    curve = train_residual(runner, vec, 2, 0.0, 8, tmp_path, "fp-b", checkpoint_every=2)
    assert "resuming" not in capsys.readouterr().out and [r["iteration"] for r in curve] == [2]


def test_residual_time_budget_counts_every_run_resumed(squat, tmp_path, capsys):
    import json

    from omx_lib.train.posttrain import train_residual

    runner, vec = _residual_runner(squat, 0)
    train_residual(runner, vec, 2, 0.0, 8, tmp_path, "fp", checkpoint_every=1)
    timing = json.loads((tmp_path / "timing.json").read_text())
    assert timing["train_wall_s"] > 0
    (tmp_path / "timing.json").write_text(json.dumps({"train_wall_s": 61.0}))  # as if a minute was spent before
    runner, vec = _residual_runner(squat, 0)
    curve = train_residual(runner, vec, 10, 1.0, 8, tmp_path, "fp", checkpoint_every=1)
    assert "not training again" in capsys.readouterr().out and runner.current_learning_iteration == 2
    assert [r["iteration"] for r in curve] == [2]
