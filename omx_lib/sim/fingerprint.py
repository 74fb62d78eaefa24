"""What a policy trained in the env depends on, recorded beside a shipped policy and checked later.

Three parts: a digest of the env's source files (and the G1 model file), a digest of the config
fields that change what the env computes (not where: backend, device, world count, threads), and
a probe: a short fixed rollout on the CPU whose per-step reward and observation means are stored
as numbers. A refactor that changes the code but no number keeps the probe, so a shipped expert
stays valid; a change of physics, observations, rewards or randomization moves it.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Sequence
from dataclasses import asdict, replace
from pathlib import Path

import torch

from omx_lib.io import digest
from omx_lib.motion.canonical import Motion
from omx_lib.robot.model import g1_xml_path
from omx_lib.sim.config import EnvConfig

# Where and how often the env runs (and its random draws), not what it computes.
PLACEMENT_FIELDS = ("num_envs", "backend", "device", "nthread", "action_check_every", "seed", "compile")
ENV_SOURCES = ("sim", "robot")  # folders of omx_lib the env's behaviour lives in
PROBE_STEPS = 20
PROBE_WORLDS = 4
PROBE_RTOL = 1e-4


def code_digest() -> str:
    root = Path(__file__).resolve().parent.parent
    h = hashlib.sha256()
    for folder in ENV_SOURCES:
        for path in sorted((root / folder).glob("*.py")):
            h.update(path.name.encode())
            h.update(path.read_bytes())
    h.update(g1_xml_path().read_bytes())
    return h.hexdigest()[:16]


def resume_key(config: dict, files: Sequence[Path] = ()) -> str:
    """What a training checkpoint must match to be resumed: its run's config, the bytes of `files`
    (motions, teachers) and the env's code. A checkpoint trained under other env code learned another
    env: the stage, rerun by DVC for that code, starts over rather than resume it."""
    return digest(config | {"env_code": code_digest()}, files)


def config_digest(cfg: EnvConfig) -> str:
    return digest({k: v for k, v in asdict(cfg).items() if k not in PLACEMENT_FIELDS})


@torch.inference_mode()
def probe(cfg: EnvConfig, motion: Motion) -> list[float]:
    """Per step of a fixed open-loop rollout (randomization and noise as configured, seed 0, CPU
    physics): mean reward, mean actor observation, mean critic observation."""
    from omx_lib.sim.env import TrackingEnv

    env = TrackingEnv(replace(cfg, num_envs=PROBE_WORLDS, backend="batch", device="cpu", nthread=1, seed=0), [motion])
    obs = env.reset()
    joints = torch.arange(29, dtype=torch.float32)
    values: list[float] = []
    for t in range(PROBE_STEPS):
        action = 0.5 * torch.sin(0.3 * t + joints).expand(PROBE_WORLDS, -1)
        obs, reward, *_ = env.step(action)
        values += [float(reward.mean()), float(obs["actor"].mean()), float(obs["critic"].mean())]
    return values


def env_fingerprint(cfg: EnvConfig, motion: Motion) -> dict:
    return {"code": code_digest(), "config": config_digest(cfg), "probe": probe(cfg, motion)}


def fingerprint_changes(recorded: dict, current: dict) -> list[str]:
    """What differs between a recorded fingerprint and the current one (empty: the same env).
    A changed code digest alone is no change: the probe decides whether behaviour moved."""
    changes = []
    if recorded.get("config") != current["config"]:
        changes.append("env config differs")
    old, new = recorded.get("probe") or [], current["probe"]
    same = len(old) == len(new) and all(
        math.isclose(a, b, rel_tol=PROBE_RTOL, abs_tol=PROBE_RTOL) for a, b in zip(old, new, strict=True)
    )
    if not same:
        where = "code" if recorded.get("code") != current["code"] else "machine"
        changes.append(f"env behaviour differs (probe rollout moved; {where} changed)")
    return changes
