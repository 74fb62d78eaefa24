"""Distillation report: experts, the MSE MLP baseline and the flow policy on the same clips and seeds."""

from __future__ import annotations

from omx_lib.report.common import header, success_cell

METRICS = ("success_rate", "mpjpe_mm", "dvel_mm_per_frame", "dacc_mm_per_frame2", "episodes")


def _row(motion: str, policy: str, m: dict) -> str:
    return (
        f"| {motion} | {policy} | {success_cell(m['success_rate'], m['episodes'])} | {m['mpjpe_mm']:.1f} "
        f"| {m['dvel_mm_per_frame']:.2f} | {m['dacc_mm_per_frame2']:.2f} | {m['episodes']} |"
    )


def distill_markdown(experts: dict[str, dict], students: dict[str, dict], curves: dict[str, list[dict]], synthetic: bool) -> str:
    """`experts`: motion -> expert metrics.json; `students`: name -> distill metrics.json; `curves`: name -> curve rows."""
    rates = [e["success_rate"] for e in experts.values()]
    rates += [m["success_rate"] for r in students.values() for m in r["motions"].values()]
    lines = header("Distillation: experts -> one policy", synthetic, rates)
    weak = next(iter(students.values()), {}).get("experts_below_min_success") or {}
    if weak:
        listed = ", ".join(f"{m} ({s:.0%})" for m, s in weak.items())
        lines += [f"**Distilled from experts below the minimum success** (`dagger.min_expert_success`): {listed}.", ""]
    lines += [
        "Students learn from every expert by DAgger (Alg. 1: the student acts, each visited state is labelled",
        "by its motion's expert). `flow`: the flow-matching policy (Transformer state encoder, 5 Euler steps);",
        "`mlp_unified`: the MSE MLP of Table 1 with the flow policy's parameter count. All rows: every 10 s",
        "clip of the motion, the same noise and base randomization as the experts' evaluation (the experts'",
        "rollouts per clip are `expert.eval_rollouts`, the students' `dagger.eval_rollouts`: see the episodes).",
        "",
        "| motion | policy | success (95 % interval) | MPJPE (mm) | Δvel (mm/frame) | Δacc (mm/frame²) | episodes |",
        "|---|---|---|---|---|---|---|",
    ]
    for motion, expert in experts.items():
        lines.append(_row(motion, "expert", expert))
        for name, record in students.items():
            lines.append(_row(motion, name, record["motions"][motion]))
    lines += ["", "## Training", ""]
    lines += ["| policy | parameters | rounds | rows per round | final loss | student-expert action RMSE |"]
    lines += ["|---|---|---|---|---|---|"]
    for name, record in students.items():
        last = curves[name][-1] if curves[name] else {}
        rows, loss, rmse = int(last.get("rows", 0)), last.get("loss", float("nan")), last.get("student_expert_rmse", float("nan"))
        lines.append(f"| {name} | {record['parameters']:,} | {record['rounds']} | {rows:,} | {loss:.4f} | {rmse:.3f} |")
    lines += ["", "Per-round curves: `models/<policy>/curve.csv`; figure: `reports/figures/distill_curves.png`."]
    return "\n".join(lines) + "\n"


def distill_figure(curves: dict[str, list[dict]], path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from omx_lib.io import write_atomic

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.2))
    for name, rows in curves.items():
        rounds = [r["round"] for r in rows]
        axes[0].plot(rounds, [r["student_expert_rmse"] for r in rows], marker="o", label=name)
        axes[1].plot(rounds, [r["mean_episode_steps"] for r in rows], marker="o", label=name)
    axes[0].set(xlabel="DAgger round", ylabel="student-expert action RMSE")
    axes[1].set(xlabel="DAgger round", ylabel="mean episode length in rollouts (steps)")
    axes[0].legend()
    fig.tight_layout()
    write_atomic(path, lambda p: fig.savefig(p, format="png", dpi=120))
    plt.close(fig)
