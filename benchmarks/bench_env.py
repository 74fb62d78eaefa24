"""Environment throughput against raw physics, side by side in one run (control steps/s).

    .venv/bin/python benchmarks/bench_env.py --backend batch --envs 64 256 --steps 200
    python3 benchmarks/bench_env.py --backend warp --device cuda:0 --envs 4096 --steps 500   # on the GPU
    ... --configs moderate posttrain   # also the post-training env: actuator model + aggressive column (terrain)
    ... --configs posttrain posttrain_torch_actuator   # the Warp actuator kernel against the torch model
    ... --compile   # each config also with torch.compile'd env terms (EnvConfig.compile), same run

'raw' steps the backend alone with constant PD targets (decimation 4 substeps per control step);
'env' runs TrackingEnv.step with an actor MLP [512, 256, 128] choosing the actions (observations,
rewards, terminations, resets, randomization and pushes included). Two overheads:
'overhead' = 1 - env / raw, against physics of a robot that holds constant targets (it falls and
lies still, which is cheaper to simulate than tracking); 'overhead_own_physics' = the share of the
env step spent outside `backend.step`, i.e. against the physics of the same steps;
'overhead_own_physics_without_policy' the same with the actor's forward pass left out of the step.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time

import torch

from omx_lib.motion.canonical import load_canonical
from omx_lib.sim.config import AGGRESSIVE_RANDOMIZATION, EnvConfig
from omx_lib.sim.env import TrackingEnv, observation_dims

# The experts' env, and the post-training env (actuator model every substep, rough terrain, delays);
# `posttrain_torch_actuator` is the latter with the actuator model run as torch code between the
# substeps (the Warp backend's path for a torque model that is not an `ActuatorModel`): the baseline
# of the actuator kernel.
POSTTRAIN = {"actuator_model": True, "randomization": AGGRESSIVE_RANDOMIZATION}
CONFIGS = {"moderate": {}, "posttrain": POSTTRAIN, "posttrain_torch_actuator": POSTTRAIN}
WARMUP_STEPS = 100


def _sync(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize(device)


def bench(cfg: EnvConfig, motion, steps: int, torch_actuator: bool = False) -> dict:
    env = TrackingEnv(cfg, [motion])
    if torch_actuator:
        model = env.actuator
        env.backend.torque_model = lambda target, q, qdot: model(target, q, qdot)
    obs = env.reset()
    actor_dim, _ = observation_dims()
    layers, width = [], actor_dim
    for h in (512, 256, 128):
        layers += [torch.nn.Linear(width, h), torch.nn.ELU()]
        width = h
    policy = torch.nn.Sequential(*layers, torch.nn.Linear(width, 29)).to(env.device)
    b = env.backend
    target = env.target.clone()
    delay = torch.zeros(cfg.num_envs, dtype=torch.int32, device=env.device)
    with torch.inference_mode():
        # Warm-up (kernel compilation, graph capture): long enough for pushes and resets to have run, as
        # the compiled episode-start function compiles at the first step with one.
        for _ in range(WARMUP_STEPS):
            b.step(target, target, delay, cfg.decimation)
            obs, *_ = env.step(policy(obs["actor"]))
        _sync(env.device)
        t0 = time.perf_counter()
        for _ in range(steps):
            b.step(target, target, delay, cfg.decimation)
        _sync(env.device)
        raw = steps * cfg.num_envs / (time.perf_counter() - t0)
        env.reset()
        t0 = time.perf_counter()
        for _ in range(steps):
            obs, *_ = env.step(policy(obs["actor"]))
        _sync(env.device)
        full = steps * cfg.num_envs / (time.perf_counter() - t0)
        # A second pass times backend.step alone; its syncs would stall the first pass's GPU queue.
        physics_s = [0.0]
        step = b.step

        def timed_step(*args):
            t = time.perf_counter()
            out = step(*args)
            _sync(env.device)
            physics_s[0] += time.perf_counter() - t
            return out

        b.step = timed_step
        policy_s = 0.0
        t0 = time.perf_counter()
        for _ in range(steps):
            t = time.perf_counter()
            actions = policy(obs["actor"])
            _sync(env.device)
            policy_s += time.perf_counter() - t
            obs, *_ = env.step(actions)
        _sync(env.device)
        total_s = time.perf_counter() - t0
        b.step = step
    return {
        "envs": cfg.num_envs,
        "raw_control_steps_s": round(raw),
        "env_control_steps_s": round(full),
        "overhead": round(1 - full / raw, 3),
        "overhead_own_physics": round(1 - physics_s[0] / total_s, 3),
        # The env alone: the actor MLP's forward pass is the policy's cost, not the env's.
        "overhead_own_physics_without_policy": round(1 - physics_s[0] / (total_s - policy_s), 3),
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--backend", default="batch")
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--envs", type=int, nargs="+", default=[64, 256])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--threads", type=int, default=1, help="torch threads (the physics has its own)")
    ap.add_argument("--motion", default="data/retargeted/walk.npz", help="canonical motion (run dvc repro first)")
    ap.add_argument("--configs", nargs="+", default=["moderate"], choices=list(CONFIGS))
    ap.add_argument("--compile", action="store_true", help="then every config again with EnvConfig.compile")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    motion = load_canonical(args.motion)
    gpu = torch.cuda.get_device_name(0) if torch.cuda.is_available() else "none"
    print(f"# {platform.node()}, {os.cpu_count()} cores, GPU {gpu}, {time.strftime('%Y-%m-%d %H:%M')}, backend {args.backend}")
    # Every eager run first: a compile that fails on this machine (no C++ compiler, no Triton) loses no baseline.
    for compiled in (False, True) if args.compile else (False,):
        for n in args.envs:
            for name in args.configs:
                cfg = EnvConfig(num_envs=n, backend=args.backend, device=args.device, compile=compiled, **CONFIGS[name])
                result = bench(cfg, motion, args.steps, torch_actuator=name == "posttrain_torch_actuator")
                print(json.dumps({"config": name, "compile": compiled} | result), flush=True)


if __name__ == "__main__":
    main()
