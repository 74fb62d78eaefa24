"""Flow-policy inference: ONNX Runtime latency at batch 1 on one CPU thread (the whole 5-step Euler
sampler in one graph), and batch throughput in torch on a GPU when there is one.

    .venv/bin/python benchmarks/bench_flow.py --preset paper --runs 500
    python3 benchmarks/bench_flow.py --preset paper --gpu-batch 4096 --gpu-train-batch 4096   # on the GPU machine
    ... --skip-onnx --gpu-train-batch 4096 --gpu-loop-rows 262144   # also distillation's training loop
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from benchmarks.bench_dagger_parquet import synthetic_rows
from omx_lib.policy.flow import PAPER_FLOW, FlowPolicy, FlowPolicyConfig, FlowSampler, parameter_count
from omx_lib.sim.obs_layout import COMMAND_DIM, HISTORY_STEPS, PROPRIO_DIM
from omx_lib.train import dagger, dagger_data


def _latency_ms(sess, feed: dict, runs: int) -> np.ndarray:
    for _ in range(20):
        sess.run(None, feed)
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        sess.run(None, feed)
        times.append(time.perf_counter() - t0)
    return np.array(times) * 1e3


def onnx_latency(policy: FlowPolicy, runs: int) -> dict:
    """fp32 graph and its int8 dynamic quantization (weights int8, activations quantized on the fly):
    at batch 1 the sampler reads every weight five times, so memory traffic bounds the latency."""
    import onnxruntime as ort
    from onnxruntime.quantization import QuantType, quantize_dynamic

    from omx_lib.policy.export import export_student_onnx

    rng = np.random.default_rng(0)
    feed = {
        "proprio": rng.standard_normal((1, PROPRIO_DIM), dtype=np.float32),
        "command": rng.standard_normal((1, COMMAND_DIM), dtype=np.float32),
        "history": rng.standard_normal((1, HISTORY_STEPS, PROPRIO_DIM), dtype=np.float32),
        "noise": rng.standard_normal((1, 29), dtype=np.float32),
    }
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    opts.inter_op_num_threads = 1
    out, actions = {}, {}
    with tempfile.TemporaryDirectory() as tmp:
        fp32, int8 = Path(tmp) / "flow.onnx", Path(tmp) / "flow_int8.onnx"
        export_student_onnx(FlowSampler(policy), fp32, with_noise=True)
        quantize_dynamic(str(fp32), str(int8), weight_type=QuantType.QInt8)
        for name, path in (("fp32", fp32), ("int8", int8)):
            sess = ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])
            ms = _latency_ms(sess, feed, runs)
            actions[name] = sess.run(None, feed)[0]
            out[f"onnx_{name}_cpu1_batch1_median_ms"] = round(float(np.median(ms)), 3)
            out[f"onnx_{name}_cpu1_batch1_p99_ms"] = round(float(np.percentile(ms, 99)), 3)
    out["int8_max_action_diff"] = round(float(np.abs(actions["fp32"] - actions["int8"]).max()), 5)
    return out


@torch.inference_mode()
def gpu_throughput(policy: FlowPolicy, batch: int, runs: int) -> dict:
    dev = torch.device("cuda")
    policy = policy.to(dev)
    x = (torch.randn(batch, PROPRIO_DIM, device=dev), torch.randn(batch, COMMAND_DIM, device=dev))
    h = torch.randn(batch, HISTORY_STEPS, PROPRIO_DIM, device=dev)
    out = {}
    for dtype in (torch.float32, torch.bfloat16):
        with torch.autocast("cuda", dtype=dtype, enabled=dtype != torch.float32):
            for _ in range(5):
                policy.act(*x, h)
            torch.cuda.synchronize()
            t0 = time.perf_counter()
            for _ in range(runs):
                policy.act(*x, h)
            torch.cuda.synchronize()
        s = (time.perf_counter() - t0) / runs
        out[f"gpu_batch{batch}_{str(dtype).split('.')[-1]}_ms"] = round(s * 1e3, 3)
        out[f"gpu_batch{batch}_{str(dtype).split('.')[-1]}_actions_s"] = round(batch / s)
    return out


def gpu_training(policy: FlowPolicy, batch: int, runs: int) -> dict:
    """Distillation's training step (flow loss, backward, Adam) at float32 matmul precision "highest"
    (float32) and "high" (TF32 on tensor cores; `dagger.matmul_precision`), and under bfloat16 autocast
    (float32 weights and optimizer), in the same process."""
    dev = torch.device("cuda")
    policy = policy.to(dev).train()
    optimizer = torch.optim.Adam(policy.parameters(), lr=3e-4)
    x = (torch.randn(batch, PROPRIO_DIM, device=dev), torch.randn(batch, COMMAND_DIM, device=dev))
    h, target = torch.randn(batch, HISTORY_STEPS, PROPRIO_DIM, device=dev), torch.randn(batch, 29, device=dev)
    out = {}
    for precision, autocast in (("highest", False), ("high", False), ("high", True)):
        torch.set_float32_matmul_precision(precision)
        for i in range(5 + runs):
            if i == 5:
                torch.cuda.synchronize()
                t0 = time.perf_counter()
            optimizer.zero_grad()
            with torch.autocast("cuda", dtype=torch.bfloat16, enabled=autocast):
                loss = policy.loss(*x, h, target)
            loss.backward()
            optimizer.step()
        torch.cuda.synchronize()
        s = (time.perf_counter() - t0) / runs
        out[f"gpu_train_batch{batch}_{'bf16_autocast' if autocast else precision}_ms"] = round(s * 1e3, 2)
    torch.set_float32_matmul_precision("highest")
    return out


def gpu_training_loop(policy: FlowPolicy, rows: int, batch: int) -> dict:
    """One epoch of distillation's own training loop (`train_on_rounds`: Parquet stream, history
    rebuild, copies to the GPU, steps; TF32) over `rows` synthetic rows of the DAgger schema, with the
    batches prefetched by a thread (the loop's code) and, as the baseline, assembled between steps."""
    dev = torch.device("cuda")
    policy = policy.to(dev)
    optimizer = torch.optim.Adam(policy.parameters(), lr=3e-4)
    cfg = dagger.DaggerConfig(epochs=1, batch_size=batch)
    torch.set_float32_matmul_precision("high")
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        dagger_data.write_round(Path(tmp), 0, ["synthetic"], np.zeros(rows, int), synthetic_rows(rows, dagger_data))
        for name, prefetch in (
            ("warmup", dagger_data.prefetch),
            ("between_steps", lambda b: b),
            ("prefetched", dagger_data.prefetch),
        ):
            dagger.prefetch = prefetch
            torch.cuda.synchronize()
            t0 = time.perf_counter()
            dagger.train_on_rounds(policy, optimizer, Path(tmp), [0], cfg, seed=0)
            torch.cuda.synchronize()
            if name != "warmup":
                out[f"gpu_loop_rows{rows}_batch{batch}_{name}_ms_per_step"] = round(
                    (time.perf_counter() - t0) / (rows / batch) * 1e3, 2
                )
    dagger.prefetch = dagger_data.prefetch
    torch.set_float32_matmul_precision("highest")
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", choices=["paper", "small"], default="paper")
    ap.add_argument("--runs", type=int, default=500)
    ap.add_argument("--gpu-batch", type=int, default=0, help="also measure torch throughput at this batch on cuda")
    ap.add_argument("--gpu-train-batch", type=int, default=0, help="also time training steps at this batch on cuda")
    ap.add_argument("--gpu-loop-rows", type=int, default=0, help="also time the distillation loop over this many rows")
    ap.add_argument("--skip-onnx", action="store_true")
    args = ap.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(0)
    cfg = PAPER_FLOW if args.preset == "paper" else FlowPolicyConfig()
    policy = FlowPolicy(cfg).eval()
    gpu = torch.cuda.get_device_name(0) if torch.cuda.is_available() else "none"
    print(f"# {platform.node()}, {os.cpu_count()} cores, GPU {gpu}, {time.strftime('%Y-%m-%d %H:%M')}")
    result = {"preset": args.preset, "parameters": parameter_count(policy), "euler_steps": cfg.euler_steps}
    if not args.skip_onnx:
        result |= onnx_latency(policy, args.runs)
    if args.gpu_batch:
        result |= gpu_throughput(policy, args.gpu_batch, 50)
    if args.gpu_train_batch:
        result |= gpu_training(policy, args.gpu_train_batch, 20)
    if args.gpu_loop_rows:
        result |= gpu_training_loop(policy, args.gpu_loop_rows, args.gpu_train_batch or 4096)
    print(json.dumps(result), flush=True)


if __name__ == "__main__":
    main()
