"""Render the reports of a chain run by tools/gpu_chain.py and publish them with their provenance.

The chain's packed parts (`--state`, what a GPU call brought back) are unpacked into a work folder,
the report stages run there on this machine (the project's videos are not linked in), and the
reports, the evaluation and training metrics, curves, stage logs, the params and the stages' wall
times are copied to `--dest` (e.g. reports/gpu/), each markdown report headed by where and when it
was measured. A report's numbers are regenerable only on a GPU, with the commands in dest/README.md.
A chain that stopped part-way publishes the done stages given in `--stages` (not rerun here, though
outputs of them stayed on the GPU machine), and the distillation report with the students that ran.

    python tools/publish_chain.py --state gpu_parts/ --dest reports/gpu --machine "NVIDIA H100 80GB HBM3" \
        --commit abc1234 --date 2026-12-22 --profile profiles/gpu_chain.yaml --variant three_shipped \
        --stages train_expert@walk ... (the chain's stages, as run)
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import yaml
from gpu_chain import log_file, resolve_stage, stage_env, stage_outs

ROOT = Path(__file__).resolve().parent.parent
# Each report stage and the chain stages it reads (a name ending in @: every item of that stage).
REPORT_NEEDS = {"experts_report": ["train_expert@"], "distill_report": ["distill@flow", "distill@mlp_unified"],
                "posttrain_report": ["posttrain"],
                "table1": ["evaluate@scratch", "evaluate@mlp_unified", "evaluate@flow", "evaluate_posttrain", "train_scratch"]}
# Students a partial chain's distillation report shows when not every student ran (its dvc stage needs all).
STUDENT_STAGES = {"flow": "distill@flow", "mlp_unified": "distill@mlp_unified"}
COPIED = ("reports/*.md", "reports/figures/*.png", "reports/metrics/*.json", "reports/metrics/*.parquet",
          "models/*/metrics.json", "models/*/curve.csv",
          "models/*/timing.json", "models/*/config.json", "models/experts/*/*.json", "models/experts/*/curve.csv",
          "models/experts/*/policy.onnx")  # small policies; the students' stay on the GPU machine (left_out.txt)
MAX_LOG_LINES = 400  # a stage log keeps its last lines (Warp prints a line per loaded module)


def header(machine: str, date: str, commit: str, stages: dict) -> str:
    walls = ", ".join(f"{s} {v['wall_s']:.0f} s" for s, v in stages.items())
    return (f"> **Measured on one {machine}, {date}, commit {commit}** (`tools/gpu_chain.py`; params: `params.yaml` in this\n"
            f"> folder). Not regenerable without a GPU: the commands are in `README.md` here. Stage wall times: {walls}.\n\n")


def left_out_over_calls(state: Path, chain: dict) -> list[str]:
    """What no call brought back: the files the records of every call in `state` (chain.call<N>.json,
    then the last call's chain.json) list as left out, but those the last parts hold or name as copies of
    the project's files. A call on a fresh machine lists only what it left out itself: the files an
    earlier call left out are not in its folder."""
    records = sorted(state.glob("chain.call*.json"), key=lambda p: int(re.sub(r"\D", "", p.name) or 0))
    by_path = {e.split(" (")[0]: e for r in [*records, state / "chain.json"] for e in json.loads(r.read_text())["left_out"]}
    came_back = {*chain["packed"], *chain["copied_from_the_project"]}
    return [e for path, e in by_path.items() if path not in came_back]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--state", type=Path, required=True)
    ap.add_argument("--dest", type=Path, required=True)
    ap.add_argument("--machine", required=True)
    ap.add_argument("--commit", required=True)
    ap.add_argument("--date", required=True)
    ap.add_argument("--profile", type=Path, required=True)
    ap.add_argument("--variant")
    ap.add_argument("--overlay", action="append", default=[], help="as tools/gpu_chain.py's")
    ap.add_argument("--stages", nargs="+", required=True, help="the chain's stages as run on the GPU")
    ap.add_argument("--without-policies", action="store_true", help="leave the experts' ONNX files out (a seed's run "
                    "of experts published already: 1 MB each)")
    ap.add_argument("--work", type=Path, default=ROOT / ".gpu_chain_report")
    ap.add_argument("--project", type=Path, default=ROOT, help="as tools/gpu_chain.py's")
    args = ap.parse_args()
    chain = json.loads((args.state / "chain.json").read_text())
    not_done = sorted(set(args.stages) - set(chain["done"]))
    if not_done:
        sys.exit(f"error: {args.state}: stages not done in the chain: {not_done}")
    left_out = left_out_over_calls(args.state, chain)
    if args.work.exists():
        shutil.rmtree(args.work)
    variant = (["--variant", args.variant] if args.variant else []) + [w for o in args.overlay for w in ("--overlay", o)]
    ran = lambda need: any(s == need or (need.endswith("@") and s.startswith(need)) for s in args.stages)  # noqa: E731
    reports = [r for r, needs in REPORT_NEEDS.items() if all(ran(n) for n in needs)]
    students = [name for name, stage in STUDENT_STAGES.items() if ran(stage)]
    partial_distill = "distill_report" not in reports and ran("train_expert@") and bool(students)
    missing = [r for r in REPORT_NEEDS if r not in reports and not (r == "distill_report" and partial_distill)]
    cmd = [sys.executable, str(ROOT / "tools" / "gpu_chain.py"), "--profile", str(args.profile), *variant,
           "--stages", *args.stages, *reports, "--minutes", "10", "--work", str(args.work), "--state", str(args.state),
           "--out", str(args.work / ".out"), "--keep-done", "--again", *reports, "--unlinked", "reports/videos",
           "--project", str(args.project)]
    if subprocess.run(cmd).returncode:
        sys.exit("error: a report stage failed (above)")
    if partial_distill:
        rc = subprocess.run([sys.executable, "-m", "pipeline.distill_report", "--students", *students], cwd=args.work,
                            env=stage_env()).returncode
        if rc:
            sys.exit("error: the distillation report failed (above)")
    if args.dest.exists():
        shutil.rmtree(args.dest)
    gpu_stages = {s: v for s, v in chain["done"].items() if s in args.stages}
    dvc = yaml.safe_load((args.project / "dvc.yaml").read_text())
    params = yaml.safe_load((args.work / "params.yaml").read_text())
    rendered = [*args.stages, *reports, *(["distill_report"] if partial_distill else [])]
    outs = [o for s in rendered for o in stage_outs(resolve_stage(dvc, params, s))]
    published = lambda rel: any(rel == o or rel.startswith(o + "/") for o in outs)  # noqa: E731
    patterns = [p for p in COPIED if not (args.without_policies and p.endswith(".onnx"))]
    copied = [p for pattern in patterns for p in sorted(args.work.glob(pattern)) if published(str(p.relative_to(args.work)))]
    if args.without_policies:
        onnx = sorted(args.work.glob("models/experts/*/policy.onnx"))
        left_out += [f"{p.relative_to(args.work)} (--without-policies)" for p in onnx]
    copied += [args.work / "params.yaml", args.work / "done.json"]
    copied += [p for s in rendered if (p := log_file(args.work, s)).exists()]
    for src in copied:
        rel = src.relative_to(args.work)
        dst = args.dest / (rel.relative_to("reports") if rel.parts[0] == "reports" else rel)  # the reports' links hold
        dst.parent.mkdir(parents=True, exist_ok=True)
        if src.suffix == ".md":
            dst.write_text(header(args.machine, args.date, args.commit, gpu_stages) + src.read_text())
        elif src.suffix == ".log":
            dst.write_text("\n".join(src.read_text(errors="replace").splitlines()[-MAX_LOG_LINES:]) + "\n")
        else:
            shutil.copyfile(src, dst)
    stage_list = " ".join(args.stages)
    (args.dest / "README.md").write_text(
        f"# The chain on one GPU: {args.machine}, {args.date}, commit {args.commit}\n\n"
        f"Stages run on the GPU, in this order, with their wall times (`done.json`):\n\n"
        + "".join(f"- `{s}`: {v['wall_s']:.0f} s\n" for s, v in gpu_stages.items())
        + (f"\nStages of the chain not finished on the GPU (not published): {', '.join(chain['pending'])}.\n"
           if chain["pending"] else "")
        + f"\nFiles the GPU calls did not bring back (too large for the device tool, or DAgger data): "
        f"{len(left_out)}, listed in `left_out.txt`; the students' checkpoints and ONNX files are among them.\n\n"
        f"Not regenerable without a GPU. To regenerate, on a GPU machine with the wheels of ../shared/device/README.md:\n\n"
        f"```bash\npython tools/gpu_chain.py --profile {args.profile} {' '.join(variant)} --stages {stage_list} \\\n"
        f"    --minutes 8.4 --work /tmp/chain --out \"$OUT\"      # repeated until chain.json lists nothing pending\n"
        f"python tools/publish_chain.py --state <the parts> --dest {args.dest} --machine ... --commit ... --date ... \\\n"
        f"    --profile {args.profile} {' '.join(variant)}{' --without-policies' if args.without_policies else ''} "
        f"--stages {stage_list}\n```\n\n"
        f"The report stages ({', '.join(reports)}) ran on the CPU here from the metrics the GPU calls brought back"
        + (f"; the distillation report shows only {', '.join(students)}, the students that ran" if partial_distill else "")
        + (f"; not rendered, since a stage they read did not run: {', '.join(missing)}" if missing else "") + ".\n")
    (args.dest / "left_out.txt").write_text("\n".join(left_out) + "\n")
    provenance = {"machine": args.machine, "date": args.date, "commit": args.commit}
    (args.dest / "provenance.json").write_text(json.dumps(provenance, indent=1) + "\n")
    print(f"{args.dest}: {sum(1 for _ in args.dest.rglob('*') if _.is_file())} files")


if __name__ == "__main__":
    main()
