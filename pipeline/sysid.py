"""Stage sysid: data/measured/*.mcap -> models/actuator/identified.yaml and reports/sysid.md.

Hoisted (fixed-base) logs: actuator and dynamics residuals, open-loop replay. Floating-base logs:
the actuator residual (the contact forces that the dynamics residual would need are not measured)
and windowed replays from the measured state. Each log's replay error is reported with the nominal
and with the identified model. The joints studied are params `sysid.joints`, else a bench log's
excited group, else (on-ground logs) both legs.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np
import yaml

from omx_lib.digest import file_sha256
from omx_lib.errors import InputError
from omx_lib.io import loaded_code, write_text
from omx_lib.report.sysid import proposal_figure, residual_figure, sysid_markdown
from omx_lib.robot import g1
from omx_lib.sim.actuator import ActuatorParams
from omx_lib.sysid.identify import Proposal, effects_from_fits, identify, propose, rejection_summary
from omx_lib.sysid.mcap_log import JointLog, read_log
from omx_lib.sysid.plant import JOINT_GROUPS, Effects
from omx_lib.sysid.replay import replay_fixed_base, replay_windows
from omx_lib.sysid.sparse import position_lookup
from pipeline.common import PARAMS_FILE, load_params, main_guard, section, typed_config

IN_DIR = Path("data/measured")
OUT = Path("models/actuator/identified.yaml")
REPORT = Path("reports/sysid.md")


@dataclass(frozen=True)
class SysidStageConfig:
    joints: tuple[str, ...] = ()  # empty: a bench log's excited group, or both legs of an on-ground log
    train_share: float = 0.7  # the first share of each log fits, the rest is the held-out test
    top_k: int = 3  # candidates tried per group of residual columns per round, best first
    max_effects: int = 100  # a safety cap: the loop runs until no candidate passes (sysid.md says if it was hit)
    min_relative_drop: float = 0.01  # an accepted effect lowers its columns' held-out RMSE by at least this share
    max_relative_ci_width: float = 1.0  # a parameter's 95 % interval, in torque, against the effect's torque
    # A longer log is fitted and scored on windows of fit_window_s spread evenly over it, this many samples in all.
    max_fit_samples: int = 30000
    fit_window_s: float = 10.0
    seed: int = 0
    # A log whose /joint_commands channel carries no kp/kd: "refuse" it, or model it with the G1's
    # built-in gains ("nominal", stated in the outputs).
    gains_if_missing: str = "refuse"


def main() -> None:
    values = section(load_params(), "sysid")
    cfg: SysidStageConfig = typed_config(SysidStageConfig, values | {"joints": tuple(values.get("joints") or ())}, "sysid")
    params = ActuatorParams.g1_nominal()
    reports, records = [], []
    if cfg.gains_if_missing not in ("refuse", "nominal"):
        raise InputError(PARAMS_FILE, f"sysid.gains_if_missing must be 'refuse' or 'nominal', not {cfg.gains_if_missing!r}")
    bounds = {
        "train_share": 0 < cfg.train_share < 1, "top_k": cfg.top_k >= 1, "max_effects": cfg.max_effects >= 1,
        "min_relative_drop": 0 <= cfg.min_relative_drop < 1, "max_relative_ci_width": cfg.max_relative_ci_width > 0,
        "fit_window_s": cfg.fit_window_s > 0, "max_fit_samples": cfg.max_fit_samples >= 1000,
    }  # fmt: skip
    for name, ok in bounds.items():
        if not ok:
            raise InputError(PARAMS_FILE, f"sysid.{name} = {getattr(cfg, name)!r} is out of range")
    logs = sorted(IN_DIR.glob("*.mcap"))
    if not logs:
        raise InputError(IN_DIR, "no *.mcap logs to identify from")
    for path in logs:
        report, record = study_log(path, cfg, params)
        reports.append(report)
        records.append(record)
    text = yaml.safe_dump({"code": loaded_code()["digest"], "nominal": "paper actuator table", "logs": records}, sort_keys=False)
    write_text(OUT, text)
    write_text(REPORT, sysid_markdown(reports))


def study_log(path: Path, cfg: SysidStageConfig, params: ActuatorParams) -> tuple[tuple, dict]:
    """Identify one log: its report entry (for sysid.md) and its identified.yaml record; writes its residual figure."""
    log = read_log(path)
    gains = "the log's"
    if log.kp.size == 0 or log.kd.size == 0:
        if cfg.gains_if_missing == "refuse":
            fix = "sysid.gains_if_missing: nominal models it with the G1's built-in gains"
            raise InputError(path, f"/joint_commands carries no kp/kd, so the PD the robot ran is unknown ({fix})")
        log = replace(log, kp=g1.KP.astype(np.float32), kd=g1.KD.astype(np.float32))
        gains = "the G1's built-in (the log has none)"
    if log.gain_change_t_s.size:
        gains += f", changed {log.gain_change_t_s.size}x during it (/joint_gains: {_times(log.gain_change_t_s)})"
    if log.base_mode not in ("fixed", "floating"):
        raise InputError(path, f"base_mode '{log.base_mode}' is neither 'fixed' (hoisted) nor 'floating'")
    if log.base_mode == "floating" and (log.base_pose is None or log.imu_angular_velocity is None):
        raise InputError(path, "a floating-base log needs /base_pose and /imu for the windowed replays")
    joints = list(cfg.joints)
    if not joints and "bench" in log.metadata:
        joints = list(JOINT_GROUPS[json.loads(log.metadata["bench"])["group"]])
    if not joints and "tracking" in log.metadata:
        joints = list(JOINT_GROUPS["left_leg"] + JOINT_GROUPS["right_leg"])
    if not joints:
        raise InputError(PARAMS_FILE, f"sysid.joints: name the joints to study in {path.name}")
    window = max(1, round(cfg.fit_window_s * log.control_rate_hz))
    total = log.num_samples
    log, segments = log.excerpt(cfg.max_fit_samples, window)  # the whole log's arrays are let go here
    res = identify(
        log, joints, params, train_share=cfg.train_share, top_k=cfg.top_k, max_effects=cfg.max_effects, seed=cfg.seed,
        min_relative_drop=cfg.min_relative_drop, max_relative_ci_width=cfg.max_relative_ci_width,
        segment_starts=segments,
    )  # fmt: skip
    proposals = propose(res, params, cfg.min_relative_drop, cfg.max_relative_ci_width, seed=cfg.seed)
    synthetic = log.metadata.get("synthetic") == "true"
    replay = replay_errors(log, joints, params, res, segments)
    facts = {"control_rate_hz": log.control_rate_hz, "gains": gains, "truncated": log.truncated}
    facts["dropped_samples"] = log.dropped_samples
    facts["excerpt"] = (
        f"{segments.size} windows of {cfg.fit_window_s:g} s spread over the log "
        f"({100 * log.num_samples / total:.1f} % of its {total} samples)"
        if log.num_samples < total
        else ""
    )
    residual_figure(res, log.t_s, REPORT.parent / "figures" / f"sysid_{path.stem}.png")
    proposal_figure(res, proposals, REPORT.parent / "figures" / f"sysid_{path.stem}_proposed.png")
    record = {
        "log": str(path),
        "sha256": file_sha256(path),
        "synthetic": synthetic,
        **facts,
        "accepted_effects": [
            asdict(f) | {"ci95": {k: list(v) for k, v in f.ci95.items()}, "drop_ci95": list(f.drop_ci95)} for f in res.accepted
        ],
        "rounds": len(res.ranking),
        "cap_hit": res.cap_hit,
        "rejected": rejection_summary(res.rejected),
        "proposed_effects": [proposal_record(p) for p in proposals],
        "heldout_rmse_nm": {"nominal": res.heldout_rmse_nominal, "identified": res.heldout_rmse_final},
        "unexplained": res.unexplained,
        "replay_rmse": replay,
    }
    print(f"{path.name}: accepted {[(f.effect, f.joint) for f in res.accepted]}")
    return (path.name, synthetic, res, proposals, replay, facts), record


def _times(t_s: np.ndarray, shown: int = 5) -> str:
    more = f" and {t_s.size - shown} more" if t_s.size > shown else ""
    return ", ".join(f"{t:.3f} s" for t in t_s[:shown]) + more


def proposal_record(p: Proposal) -> dict:
    """A proposed new effect for identified.yaml (reported; part of the simulated actuator only with
    posttrain.actuator: identified_with_proposed, and only as a lookup in the joint angle)."""
    f = p.fit
    return {
        "joint": p.joint,
        "formula": p.formula,
        "terms": f.params,
        "ci95": {k: list(v) for k, v in f.ci95.items()},
        "heldout_rmse_nm": [f.heldout_rmse_before, f.heldout_rmse_after],
        "drop_ci95": list(f.drop_ci95),
        "position_lookup": position_lookup(f.params),  # what posttrain.actuator: identified_with_proposed adds
    }


def replay_errors(
    log: JointLog, joints: list[str], params: ActuatorParams, res, segments: np.ndarray
) -> dict[str, dict[str, float]]:
    """RMS position (mrad) and velocity (rad/s) replay error over `joints`: nominal vs identified model
    (and, for a synthetic log, the plant it was generated with); a fixed-base replay restarts from the
    measured state at each of `segments`."""
    cols = [log.joint_names.index(j) for j in joints]
    out: dict[str, dict[str, float]] = {"position_mrad": {}, "velocity_rad_s": {}}
    models = {"nominal": None, "identified": effects_from_fits(res.accepted)}
    if "injected_effects" in log.metadata:  # a synthetic log: the true plant's replay is the floor
        models["injected"] = Effects(**json.loads(log.metadata["injected_effects"]))
    for model, effects in models.items():
        fixed = log.base_mode == "fixed"
        r = replay_fixed_base(log, params, effects, segments) if fixed else replay_windows(log, params, effects)
        out["position_mrad"][model] = float(1000 * np.sqrt(np.mean(r.position_rad[:, cols] ** 2)))
        out["velocity_rad_s"][model] = float(np.sqrt(np.mean(r.velocity_rad_s[:, cols] ** 2)))
    return out


if __name__ == "__main__":
    main_guard(main)
