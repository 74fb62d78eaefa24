"""Stage sysid: data/measured/*.mcap -> models/actuator/identified.yaml and reports/sysid.md.

Hoisted logs only (base_mode fixed): floating-base logs need windowed replays, not built yet, and
are refused with a clear message. The joints studied are the log's excited group (from the bench
metadata) or params `sysid.joints` for real logs.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
from dataclasses import asdict
from pathlib import Path

import yaml

from omx_lib.errors import InputError
from omx_lib.io import write_text
from omx_lib.report.sysid import residual_figure, sysid_markdown
from omx_lib.sim.actuator import ActuatorParams
from omx_lib.sysid.benchlog import JOINT_GROUPS
from omx_lib.sysid.identify import identify
from omx_lib.sysid.mcap_log import read_log
from pipeline.common import PARAMS_FILE, load_params, main_guard, section

IN_DIR = Path("data/measured")
OUT = Path("models/actuator/identified.yaml")
REPORT = Path("reports/sysid.md")


def _commit() -> str:
    proc = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True)
    return proc.stdout.strip() if proc.returncode == 0 else "unknown"


def main() -> None:
    cfg = section(load_params(), "sysid")
    logs = sorted(IN_DIR.glob("*.mcap"))
    if not logs:
        raise InputError(IN_DIR, "no *.mcap logs to identify from")
    params = ActuatorParams.g1_nominal()
    reports, records = [], []
    for path in logs:
        log = read_log(path)
        if log.base_mode != "fixed":
            raise InputError(path, f"base_mode '{log.base_mode}': only hoisted (fixed-base) logs are identified so far")
        joints = cfg.get("joints") or []
        if not joints and "bench" in log.metadata:
            joints = list(JOINT_GROUPS[json.loads(log.metadata["bench"])["group"]])
        if not joints:
            raise InputError(PARAMS_FILE, f"sysid.joints: name the joints to study in {path.name}")
        res = identify(
            log, joints, params, train_share=float(cfg.get("train_share", 0.7)), top_k=int(cfg.get("top_k", 3)),
            max_effects=int(cfg.get("max_effects", 6)), seed=int(cfg.get("seed", 0)),
        )  # fmt: skip
        synthetic = log.metadata.get("synthetic") == "true"
        reports.append((path.name, synthetic, res))
        residual_figure(res, log.t_s, REPORT.parent / "figures" / f"sysid_{path.stem}.png")
        records.append(
            {
                "log": str(path),
                "sha256": hashlib.sha256(path.read_bytes()).hexdigest(),
                "synthetic": synthetic,
                "truncated": log.truncated,
                "control_rate_hz": log.control_rate_hz,
                "accepted_effects": [
                    asdict(f) | {"ci95": {k: list(v) for k, v in f.ci95.items()}, "drop_ci95": list(f.drop_ci95)}
                    for f in res.accepted
                ],
                "heldout_rmse_nm": {"nominal": res.heldout_rmse_nominal, "identified": res.heldout_rmse_final},
                "unexplained": res.unexplained,
            }
        )
        print(f"{path.name}: accepted {[(f.effect, f.joint) for f in res.accepted]}")
    text = yaml.safe_dump({"commit": _commit(), "nominal": "paper actuator table", "logs": records}, sort_keys=False)
    write_text(OUT, text)
    write_text(REPORT, sysid_markdown(reports))


if __name__ == "__main__":
    main_guard(main)
