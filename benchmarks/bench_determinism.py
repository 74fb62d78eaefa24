"""Does the env give the same numbers twice? Two identical rollouts per mode, compared bit for bit, and each
mode's speed: MuJoCo Warp's default (float atomics, whose summation order varies between runs on a GPU),
its `opt.deterministic` (stable contact order, canonical constraint rows, order-invariant atomics), and that
with PyTorch's deterministic algorithms too.

    python3 benchmarks/bench_determinism.py --device cuda:0 --envs 30 4096 --steps 300 --out "$OUT/det.jsonl"  # GPU
    .venv/bin/python benchmarks/bench_determinism.py --device cpu --envs 4 --steps 20 --out /tmp/det.jsonl  # Warp's CPU

Each rollout builds a fresh env (seed 0, the experts' randomization and observation noise), resets it and
steps it open loop with the same actions (a sine per joint, as the env fingerprint's probe does, so the
robot falls: contacts change every step); episodes that end restart, drawn from the seeded generator.
Reported per mode: whether the two rollouts' joint states and rewards are the same bits at every step,
the first step where they differ and the largest difference at the end, and control steps/s (the second
rollout's, its graphs captured by then). A mode that fails (Warp 1.19's deterministic reduction sizes its
workspace by worlds x constraint rows and refused 4096 worlds on an H100) is a row with its error, and the other
rows still run. Each row is appended to `--out` as soon as it is measured: a device call stopped at its limit, or
output cut to its tail, keeps the rows measured so far.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

os.environ.setdefault("CUBLAS_WORKSPACE_CONFIG", ":4096:8")  # before CUDA starts: cuBLAS's deterministic mode

import torch

from omx_lib.motion.canonical import load_canonical
from omx_lib.sim.config import EnvConfig
from omx_lib.sim.env import TrackingEnv

MODES = ("default", "physics_deterministic", "physics_and_torch_deterministic")


def rollout(cfg: EnvConfig, motion, steps: int, mode: str) -> tuple[list[torch.Tensor], list[torch.Tensor], float]:
    """Per step: every world's qpos and qvel, and its reward (on the host); control steps/s."""
    from mujoco_warp import DeterminismType

    torch.use_deterministic_algorithms(mode == "physics_and_torch_deterministic", warn_only=True)
    env = TrackingEnv(cfg, [motion])
    env.backend.m.opt.deterministic = int(DeterminismType.ALL if mode != "default" else DeterminismType.NONE)
    joints = torch.arange(29, dtype=torch.float32, device=env.device)
    states, rewards = [], []
    with torch.inference_mode():
        env.reset()
        if env.device.type == "cuda":
            torch.cuda.synchronize(env.device)
        t0 = time.perf_counter()
        for t in range(steps):
            action = 0.5 * torch.sin(0.3 * t + joints).expand(cfg.num_envs, -1)
            _, reward, *_ = env.step(action)
            state = env.backend.state()
            states.append(torch.cat([state.qpos, state.qvel], dim=1).cpu())
            rewards.append(reward.cpu())
        wall_s = time.perf_counter() - t0
    return states, rewards, steps * cfg.num_envs / wall_s


def compare(a: list[torch.Tensor], b: list[torch.Tensor]) -> tuple[int | None, float]:
    """The first step whose tensors differ in any bit (None: none), and the largest difference at the last step."""
    first = next((t for t, (x, y) in enumerate(zip(a, b, strict=True)) if not torch.equal(x, y)), None)
    return first, float((a[-1] - b[-1]).abs().max())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--device", default="cuda:0")
    ap.add_argument("--envs", type=int, nargs="+", default=[30, 4096])
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--motion", default="data/retargeted/walk.npz", help="canonical motion (run dvc repro first)")
    ap.add_argument("--modes", nargs="+", default=list(MODES), choices=MODES)
    ap.add_argument("--out", type=Path, required=True, help="the rows, one JSON line each")
    args = ap.parse_args()
    torch.set_num_threads(1)
    motion = load_canonical(args.motion)
    gpu = torch.cuda.get_device_name(0) if torch.cuda.is_available() else "none"
    header = f"# {platform.node()}, {os.cpu_count()} cores, GPU {gpu}, {time.strftime('%Y-%m-%d %H:%M')}, warp on {args.device}"
    print(header, flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(header + "\n")
    for n in args.envs:
        cfg = EnvConfig(num_envs=n, backend="warp", device=args.device, seed=0)
        for mode in args.modes:
            row = {"envs": n, "mode": mode, "steps": args.steps}
            try:
                states_a, rewards_a, _ = rollout(cfg, motion, args.steps, mode)
                states_b, rewards_b, steps_s = rollout(cfg, motion, args.steps, mode)
            except (RuntimeError, ValueError) as e:  # the mode's limits, reported beside the modes that ran
                row["error"] = f"{type(e).__name__}: {e}"
            else:
                state_step, state_diff = compare(states_a, states_b)
                reward_step, reward_diff = compare(rewards_a, rewards_b)
                row |= {
                    "same_bits": state_step is None and reward_step is None,
                    "first_differing_step": {"state": state_step, "reward": reward_step},
                    "last_step_max_abs_diff": {"state": state_diff, "reward": reward_diff},
                    "control_steps_s": round(steps_s),
                }
            line = json.dumps(row)
            print(line, flush=True)
            with args.out.open("a") as f:
                f.write(line + "\n")


if __name__ == "__main__":
    main()
