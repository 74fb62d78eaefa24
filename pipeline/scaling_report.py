"""Stage scaling_report: reports/metrics/{scalability,capacity}/<point>.json -> reports/scaling.md,
reports/figures/scalability.png and reports/figures/capacity.png."""

from __future__ import annotations

import json
from pathlib import Path

from omx_lib.io import write_text
from omx_lib.layout import EVAL_DIR
from omx_lib.report.scaling import scaling_figure, scaling_markdown
from pipeline.common import experts_are_synthetic, load_params, main_guard, section

REPORT = Path("reports/scaling.md")
FIGURES = Path("reports/figures")


def _points(experiment: str, names: list) -> list[dict]:
    return [json.loads((EVAL_DIR / experiment / f"{name}.json").read_text()) for name in names]


def main() -> None:
    params = load_params()
    scalability = sorted(_points("scalability", section(params, "scalability")["library_sizes"]), key=lambda p: len(p["library"]))
    capacity = _points("capacity", list(section(params, "capacity")["sizes"]))
    capacity.sort(key=lambda p: p["over_seeds"][next(iter(p["over_seeds"]))]["parameters"]["mean"])
    write_text(REPORT, scaling_markdown(scalability, capacity, experts_are_synthetic(params)))
    scaling_figure(scalability, lambda p, _: len(p["library"]), "library size (motions)", FIGURES / "scalability.png")
    scaling_figure(
        capacity, lambda p, m: p["over_seeds"][m]["parameters"]["mean"], "parameters", FIGURES / "capacity.png", log_x=True
    )
    print(f"wrote {REPORT}")


if __name__ == "__main__":
    main_guard(main)
