"""Stage train_scratch: the from-scratch multi-motion RL baseline -> models/scratch/.

One PPO tracking policy over every motion of `expert_motions` at once (the motion and its phase
sampled per episode, adaptively, as BeyondMimic's multi-motion tracking), with the experts' own
observations, rewards and PPO. Params `scratch`: the `expert` knobs, with the budget `env_steps`
(0: the sum of the experts' env steps, read from their metrics.json) instead of `iterations`.
Writes checkpoint.pt and timing.json (an interrupted stage resumes), policy.onnx, curve.csv,
config.json and metrics.json (the budget beside the experts'); the evaluate@scratch stage evaluates it.
"""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path

import torch

from omx_lib.errors import InputError
from omx_lib.io import write_csv, write_json
from omx_lib.layout import SCRATCH_DIR
from omx_lib.motion.canonical import load_canonical
from omx_lib.policy.export import export_actor_onnx
from omx_lib.policy.metadata import EXPERT_INPUTS, policy_metadata
from omx_lib.train.expert import ScratchStageConfig, experts_env_steps, train
from pipeline.common import PARAMS_FILE, load_params, main_guard, section, training_motions, typed_config


def main() -> None:
    params = load_params()
    values = section(params, "scratch")
    for key in ("iterations", "source", "init"):
        if key in values:
            raise InputError(PARAMS_FILE, f"scratch.{key}: the from-scratch baseline always trains afresh, for scratch.env_steps")
    cfg: ScratchStageConfig = typed_config(ScratchStageConfig, values, "scratch")
    if cfg.env_steps < 0:
        raise InputError(PARAMS_FILE, f"scratch.env_steps must be >= 0 (0: the experts' sum), not {cfg.env_steps}")
    motions = training_motions(params)
    if not motions:
        raise InputError(PARAMS_FILE, "expert_motions is empty: the from-scratch baseline trains on them")
    experts_steps = experts_env_steps(motions)
    cfg = cfg.with_budget(cfg.env_steps or experts_steps)
    torch.set_num_threads(cfg.torch_threads)
    motion_files = [Path("data/retargeted") / f"{m}.npz" for m in motions]
    SCRATCH_DIR.mkdir(parents=True, exist_ok=True)
    trained = train(cfg, "scratch", [load_canonical(f) for f in motion_files], motion_files, SCRATCH_DIR)
    meta = policy_metadata("scratch", trained.env_cfg, EXPERT_INPUTS, {"scratch": asdict(cfg)})
    export_actor_onnx(trained.runner, SCRATCH_DIR / "policy.onnx", meta)
    write_csv(SCRATCH_DIR / "curve.csv", trained.curve)
    ppo = cfg.ppo_config()
    config = {"stage": asdict(cfg), "env": asdict(trained.env_cfg), "ppo": asdict(ppo), "motions": motions}
    write_json(SCRATCH_DIR / "config.json", config)
    iterations = trained.runner.current_learning_iteration
    record = {"motions": motions, "iterations": iterations, "env_steps": iterations * cfg.num_envs * ppo.num_steps_per_env}
    write_json(SCRATCH_DIR / "metrics.json", record | {"experts_env_steps": experts_steps})
    print(f"scratch: {iterations} iterations over {motions} ({record['env_steps']} env steps; the experts': {experts_steps})")


if __name__ == "__main__":
    main_guard(main)
