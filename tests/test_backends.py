"""Both physics backends run the same environment and give the same trajectory."""

from dataclasses import replace

import pytest
import torch

from omx_lib.motion.bvh import human_from_clip
from omx_lib.motion.retarget import RetargetConfig, retarget_human
from omx_lib.motion.synthetic import generate
from omx_lib.sim.config import AGGRESSIVE_RANDOMIZATION, EnvConfig, RandomizationConfig
from omx_lib.sim.env import TrackingEnv, step_terms
from omx_lib.sim.terrain import TerrainConfig

COMPARED_TERMS = ("anchor_pos", "anchor_ori", "body_pos", "body_ori", "body_lin_vel", "body_ang_vel", "joint_limit")


def _rollout(cfg: EnvConfig, motion, steps: int, env_out: list | None = None) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    env = TrackingEnv(cfg, [motion])
    if env_out is not None:
        env_out.append(env)
    ids = torch.arange(cfg.num_envs)
    env.start_episodes(ids, ids * 0, ids * 0, ids * 0 + motion.num_frames - 1)
    positions, rewards, contact_n = [], [], []
    for i in range(steps):
        action = 0.3 * torch.sin(torch.arange(29) * 0.7 + 0.4 * i).expand(cfg.num_envs, -1)
        _, _, terminated, time_out, _ = env.step(action)
        assert not (terminated | time_out).any()
        positions.append(env.backend.state().body_pos_w.cpu())
        contact_n.append(env.backend.state().contact_force_n.sum(-1).cpu())
        _, terms, _, _ = step_terms(env, env.tracking_frame())
        rewards.append(torch.stack([terms[k].cpu() for k in COMPARED_TERMS]))
    return torch.stack(positions), torch.stack(rewards), torch.stack(contact_n)


@pytest.mark.parametrize("actuator_model", [False, True])
def test_batch_and_warp_backends_agree_for_a_fixed_action_sequence(actuator_model):
    """Also with the paper's actuator model evaluated every substep: the torch model between the CPU
    backend's substeps, its Warp kernel inside the Warp backend's step."""
    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    cfg = EnvConfig(
        num_envs=2, randomize=False, observation_noise=False, adaptive_sampling=False, seed=1, actuator_model=actuator_model
    )
    envs: list[TrackingEnv] = []
    batch_pos, batch_rew, batch_contact_n = _rollout(cfg, motion, 15, envs)
    warp_pos, warp_rew, warp_contact_n = _rollout(replace(cfg, backend="warp", device="cpu"), motion, 15, envs)
    if actuator_model:
        batch_actuator, warp_actuator = (env.actuator for env in envs)
        assert batch_actuator.substeps == warp_actuator.substeps == 15 * cfg.decimation
        assert torch.equal(batch_actuator.clipped_substeps, warp_actuator.clipped_substeps)
    # Warp runs in float32, MuJoCo in float64: 0.3 s of contact-rich motion stays within a millimetre.
    assert (batch_pos - warp_pos).norm(dim=-1).max() < 1e-3
    assert torch.allclose(batch_rew, warp_rew, atol=1e-4)
    assert (batch_pos[-1] - batch_pos[0]).norm(dim=-1).max() > 0.01  # the robot did move
    # Both report the contact forces of the last substep's constraint solve; after the first steps
    # from the reset the feet carry the robot.
    assert (batch_contact_n[5:] > 150.0).all()
    assert torch.allclose(batch_contact_n, warp_contact_n, rtol=0.01)


def test_batch_and_warp_backends_agree_on_the_rough_terrain():
    """The height field (noise and 1 cm steps) under the feet, with all randomization drawn alike.

    The backends detect height-field contacts differently (MuJoCo: its prism collider; Warp: CCD per
    prism), so contact points differ, and a small difference early on grows on the rough floor. Measured
    (mjlab's collision settings, 0.2 s, seeds 1-3, the robot spawned on the terrain): 3.4, 2.9, 1.7 mm
    apart. Replacing the terrain by a flat floor moves the bodies by 16.1, 19.6, 29.8 mm: each backend
    must stay closer to the other than to that, and the median gap under 5 mm (0.0003 mm on the plane).
    Spawned inside the terrain (the reference's soles on z = 0, the terrain 0-2 cm above it) they ended
    5.2, 13.5, 18.0 mm apart."""
    motion, _ = retarget_human(human_from_clip(generate("squat"), "squat"), RetargetConfig(progress=False))
    r = replace(RandomizationConfig(), terrain=AGGRESSIVE_RANDOMIZATION.terrain, action_delay_ms=(0.0, 0.0))
    gaps = []
    for seed in (1, 2, 3):
        cfg = EnvConfig(num_envs=2, observation_noise=False, adaptive_sampling=False, seed=seed, randomization=r)
        batch_pos, _, batch_contact_n = _rollout(cfg, motion, 10)
        warp_pos, _, warp_contact_n = _rollout(replace(cfg, backend="warp", device="cpu"), motion, 10)
        flat_pos, _, _ = _rollout(replace(cfg, randomization=replace(r, terrain=TerrainConfig())), motion, 10)
        gap = float((batch_pos - warp_pos).norm(dim=-1).max())
        assert gap < float((batch_pos - flat_pos).norm(dim=-1).max())
        # The floor carries the robot (~340 N) in both.
        assert (batch_contact_n[5:].mean(0) > 250.0).all() and (warp_contact_n[5:].mean(0) > 250.0).all()
        assert torch.allclose(batch_contact_n[5:].sum(0), warp_contact_n[5:].sum(0), rtol=0.3)
        gaps.append(gap)
    assert sorted(gaps)[1] < 5e-3
