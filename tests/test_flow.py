"""Flow-matching policy: multimodal targets, the Euler sampler against an analytic flow, ONNX export."""

from __future__ import annotations

import numpy as np
import torch

from omx_lib.policy.flow import FlowPolicy, FlowPolicyConfig, FlowSampler, euler_sample, parameter_count
from omx_lib.policy.mlp import MlpPolicy, MlpPolicyConfig, matched_hidden

TOY = FlowPolicyConfig(
    proprio_dim=1, command_dim=1, history_steps=1, action_dim=2, token_mlp=(32, 32), transformer_layers=1,
    transformer_heads=2, embed_dim=32, head_mlp=(128, 128), euler_steps=10,
)  # fmt: skip
MODE = 0.8


def _toy_batch(n: int, gen: torch.Generator) -> tuple[torch.Tensor, torch.Tensor]:
    """Condition c ~ U(-1, 1); target (c, +-MODE) with a fair coin: two modes per condition."""
    c = torch.rand(n, 1, generator=gen) * 2 - 1
    sign = torch.where(torch.rand(n, 1, generator=gen) < 0.5, -1.0, 1.0)
    return c, torch.cat([c, sign * MODE], dim=-1)


def _fit(model: torch.nn.Module, steps: int) -> None:
    gen = torch.Generator().manual_seed(0)
    opt = torch.optim.Adam(model.parameters(), lr=2e-3)
    for _ in range(steps):
        c, y = _toy_batch(256, gen)
        loss = model.loss(c, c, c[:, None], y)
        opt.zero_grad()
        loss.backward()
        opt.step()


def _wasserstein_1d(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.mean(np.abs(np.sort(a) - np.sort(b))))


def test_flow_policy_covers_both_modes_where_the_mse_mlp_averages():
    torch.manual_seed(0)
    flow = FlowPolicy(TOY)
    mlp = MlpPolicy(MlpPolicyConfig(proprio_dim=1, command_dim=1, history_steps=1, action_dim=2, hidden=(128, 128)))
    _fit(flow, 1500)
    _fit(mlp, 1500)
    gen = torch.Generator().manual_seed(1)
    c, y = _toy_batch(2000, gen)
    with torch.no_grad():
        flow_y = flow.act(c, c, c[:, None])
        mlp_y = mlp.act(c, c, c[:, None])
    # Distance of the second (bimodal) coordinate's distribution to the target's.
    w_flow = _wasserstein_1d(flow_y[:, 1].numpy(), y[:, 1].numpy())
    w_mlp = _wasserstein_1d(mlp_y[:, 1].numpy(), y[:, 1].numpy())
    assert w_mlp > 0.6  # it predicts the mean, 0, for every condition: 0.8 away from both modes
    assert w_flow < 0.2
    # Both modes are populated, and the conditional coordinate follows c.
    assert (flow_y[:, 1] > 0.4).float().mean() > 0.3 and (flow_y[:, 1] < -0.4).float().mean() > 0.3
    assert (flow_y[:, 0] - c[:, 0]).abs().mean() < 0.1


def _gaussian_velocity(mu: float, sigma: float):
    """Exact marginal velocity field of a_t = (1 - t) a + t eps for a ~ N(mu, sigma^2), eps ~ N(0, 1)."""

    def v(x: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        t = t[:, None].double()
        var = (1 - t) ** 2 * sigma**2 + t**2
        return (t - (1 - t) * sigma**2) / var * (x - (1 - t) * mu) - mu

    return v


def test_euler_sampler_converges_to_the_analytic_flow_of_a_gaussian_target():
    mu, sigma = 0.7, 0.3
    x1 = torch.randn(4000, 3, generator=torch.Generator().manual_seed(0), dtype=torch.float64)
    exact = mu + sigma * x1  # the ODE maps noise x1 to mu + sigma x1
    errors = [float((euler_sample(_gaussian_velocity(mu, sigma), x1, d) - exact).abs().max()) for d in (5, 50, 500)]
    assert errors[2] < 1e-2
    # First order: 10x the steps, about a tenth of the error.
    assert 0.05 * errors[0] < errors[1] < 0.15 * errors[0] and 0.05 * errors[1] < errors[2] < 0.15 * errors[1]
    a5 = euler_sample(_gaussian_velocity(mu, sigma), x1, 5)
    assert abs(float(a5.mean()) - mu) < 0.02


def test_sample_integrates_the_learned_velocity_from_noise_in_d_steps():
    torch.manual_seed(0)
    policy = FlowPolicy(TOY).eval()
    c = torch.rand(8, 1)
    noise = torch.randn(8, 2)
    with torch.no_grad():
        s = policy.encoder(c, c, c[:, None])
        a = noise.clone()
        for k in range(4):
            t = torch.full((8,), 1 - k / 4)
            a = a - policy.velocity(s, a, t) / 4
        assert torch.allclose(policy.sample(c, c, c[:, None], noise, steps=4), a, atol=1e-6)


def test_flow_sampler_onnx_graph_matches_torch(tmp_path):
    import onnxruntime as ort

    from omx_lib.policy.export import export_student_onnx

    torch.manual_seed(0)
    policy = FlowPolicy(FlowPolicyConfig(embed_dim=64, head_mlp=(64,), transformer_layers=1, euler_steps=5)).eval()
    path = tmp_path / "flow.onnx"
    export_student_onnx(FlowSampler(policy), path, with_noise=True)
    sess = ort.InferenceSession(str(path))
    inputs = {
        "proprio": torch.randn(3, 90),
        "command": torch.randn(3, 64),
        "history": torch.randn(3, 15, 90),
        "noise": torch.randn(3, 29),
    }
    out = sess.run(["action"], {k: v.numpy() for k, v in inputs.items()})[0]
    with torch.no_grad():
        ref = policy.sample(*inputs.values(), steps=5).numpy()
    assert np.abs(out - ref).max() < 1e-4


def test_matched_mlp_has_the_flow_policys_parameter_count():
    flow = FlowPolicy(FlowPolicyConfig())
    cfg = MlpPolicyConfig()
    hidden = matched_hidden(cfg, parameter_count(flow), depth=3)
    n = parameter_count(MlpPolicy(MlpPolicyConfig(hidden=hidden)))
    assert abs(n - parameter_count(flow)) / parameter_count(flow) < 0.02


def test_export_leaves_the_callers_module_as_it_was(tmp_path):
    # The export traces a CPU copy: a trainer's module (on a GPU, in training mode) is still used after it.
    from omx_lib.policy.export import export_student_onnx

    policy = FlowPolicy(FlowPolicyConfig(embed_dim=64, head_mlp=(64,), transformer_layers=1, euler_steps=2)).train()
    params_before = {name: (p, p.detach().clone()) for name, p in policy.named_parameters()}
    export_student_onnx(FlowSampler(policy), tmp_path / "flow.onnx", with_noise=True)
    assert policy.training
    for name, p in policy.named_parameters():
        assert p is params_before[name][0] and torch.equal(p, params_before[name][1])
