"""Stage bench_log: the default measured input, **synthetic** logs -> data/measured/.

The G1 model generates them (omx_lib/sysid/benchlog.py) with the effects in params `bench_log.effects`,
which the nominal model does not declare: a hoisted bench log of one joint group and, when the expert
of `bench_log.tracking.motion` exists, an on-ground (floating-base) log of that expert tracking its
motion. File names and metadata say synthetic. Real logs with the same MCAP schema drop in beside them.
"""

from __future__ import annotations

import json
from dataclasses import fields
from pathlib import Path

from omx_lib.errors import InputError
from omx_lib.layout import EXPERTS_DIR
from omx_lib.motion.canonical import load_canonical
from omx_lib.policy.loaders import load_expert
from omx_lib.robot import g1
from omx_lib.sim.config import EnvConfig
from omx_lib.sysid.benchlog import BenchConfig, TrackingLogConfig, generate_bench_log, generate_tracking_log
from omx_lib.sysid.mcap_log import write_log
from omx_lib.sysid.plant import JOINT_GROUPS, Effects
from pipeline.common import PARAMS_FILE, load_params, main_guard, section, typed_config

OUT_DIR = Path("data/measured")


def effects_from_params(values: dict) -> Effects:
    known = {f.name for f in fields(Effects)}
    unknown = sorted(set(values) - known)
    if unknown:
        raise InputError(PARAMS_FILE, f"bench_log.effects: unknown effects {unknown} (known: {sorted(known)})")
    for name, per_joint in values.items():
        if name == "delay_samples":
            continue
        bad = sorted(set(per_joint or {}) - set(g1.JOINT_NAMES))
        if bad:
            raise InputError(PARAMS_FILE, f"bench_log.effects.{name}: unknown joints {bad}")
    return Effects(**{k: (v if k == "delay_samples" else dict(v or {})) for k, v in values.items()})


def main() -> None:
    values = dict(section(load_params(), "bench_log"))
    effects = effects_from_params(values.pop("effects", {}) or {})
    tracking: TrackingLogConfig | None = None
    if values.get("tracking"):
        tracking = typed_config(TrackingLogConfig, values.pop("tracking"), "bench_log.tracking")
    values.pop("tracking", None)
    cfg: BenchConfig = typed_config(BenchConfig, values, "bench_log")
    if cfg.group not in JOINT_GROUPS:
        raise InputError(PARAMS_FILE, f"bench_log.group: '{cfg.group}' is not one of {sorted(JOINT_GROUPS)}")
    log = generate_bench_log(cfg, effects)
    path = OUT_DIR / f"bench_synthetic_{cfg.group}.mcap"
    write_log(path, log)
    print(f"wrote {path}: {log.num_samples} samples at {cfg.rate_hz:.0f} Hz (synthetic)")
    if tracking is not None:
        write_tracking_log(tracking, effects)


def write_tracking_log(cfg: TrackingLogConfig, effects: Effects) -> None:
    folder = EXPERTS_DIR / cfg.motion
    if not (folder / "checkpoint.pt").exists():
        print(f"no expert for '{cfg.motion}' in {folder}: no on-ground log")
        return
    expert = load_expert(folder)
    env = json.loads((folder / "config.json").read_text())["env"]
    motion = load_canonical(Path("data/retargeted") / f"{cfg.motion}.npz")
    env_cfg = EnvConfig(action_prior=env["action_prior"])
    log = generate_tracking_log(lambda obs: expert(obs["actor"]), motion, env_cfg, cfg, effects)
    path = OUT_DIR / f"tracking_synthetic_{cfg.motion}.mcap"
    write_log(path, log)
    print(f"wrote {path}: {log.num_samples} samples at {log.control_rate_hz:.0f} Hz, floating base (synthetic)")


if __name__ == "__main__":
    main_guard(main)
