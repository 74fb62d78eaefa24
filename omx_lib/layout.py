"""Where the pipeline keeps its results: the paths that several stages share (one place, so that a
report stage can find a model without importing the stage that trains it)."""

from __future__ import annotations

from pathlib import Path

EXPERTS_DIR = Path("models/experts")
# GPU-trained experts committed with their provenance (the default run's `expert.source: shipped`).
SHIPPED_EXPERTS_DIR = Path("models/shipped_experts")
STUDENT_DIRS: dict[str, Path] = {"flow": Path("models/flow"), "mlp_unified": Path("models/mlp_unified")}
# The from-scratch multi-motion PPO baseline (one policy over every training motion).
SCRATCH_DIR = Path("models/scratch")
# The post-trained residual over the frozen flow student.
RESIDUAL_DIR = Path("models/residual")
# Per-policy evaluation on the test sets: <policy>.parquet (one row per episode) and <policy>.json.
EVAL_DIR = Path("reports/metrics")
# The evaluated policies (the evaluate@ stage keys) -> the paper's row labels, in Table 1's row order.
TABLE1_METHODS: dict[str, str] = {
    "scratch": "From-scratch RL",
    "mlp_unified": "Specialist→Unified MLP",
    "flow": "OmniXtreme (pretrain only)",
    "flow_posttrain": "OmniXtreme (pretrain + post-train)",
}
VIDEOS_DIR = Path("reports/videos")
# The scaling experiments' runs (Q2 scalability, Q3 capacity): <experiment>/<point>/<method>-seed<k>/.
EXPERIMENTS_DIR = Path("models/experiments")
