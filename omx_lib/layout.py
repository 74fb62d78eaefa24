"""Where the pipeline keeps its results: the paths that several stages share (one place, so that a
report stage can find a model without importing the stage that trains it)."""

from __future__ import annotations

from pathlib import Path

EXPERTS_DIR = Path("models/experts")
# GPU-trained experts committed with their provenance (the default run's `expert.source: shipped`).
SHIPPED_EXPERTS_DIR = Path("models/shipped_experts")
STUDENT_DIRS: dict[str, Path] = {"flow": Path("models/flow"), "mlp_unified": Path("models/mlp_unified")}
